#pragma once
// Everything a solver needs to continue a run bit-for-bit, as named flat arrays, in
// DIR/checkpoint.h5. Written to a temporary file, synced and renamed over the old one, so a
// checkpoint on disk is always complete: either the previous one or the new one.
#include <map>
#include <string>
#include <vector>

#include "sph/io/io_error.hpp"

namespace wec::sph::io {

// Array names may hold '/' ("body/tank/angle"): they become HDF5 groups on the way.
struct Checkpoint {
  double time = 0;
  long long step = 0;
  std::map<std::string, std::vector<double>> reals;
  std::map<std::string, std::vector<long long>> integers;
};

// DIR/checkpoint.h5, atomically (DIR/checkpoint.h5.tmp + fsync + rename). Creates DIR.
void write_checkpoint(const std::string& dir, const Checkpoint& checkpoint);
// Throws IoError when DIR/checkpoint.h5 is absent, unreadable or not a checkpoint.
Checkpoint read_checkpoint(const std::string& dir);

}  // namespace wec::sph::io
