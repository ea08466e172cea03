#include "sph/io/checkpoint.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <filesystem>

#include "sph/io/hdf5_handle.hpp"

namespace wec::sph::io {

namespace {
constexpr const char* kMagic = "wecsph-checkpoint-1";

// Data and directory entry on stable storage, so the rename cannot outlive its contents.
void sync_path(const std::string& path, bool directory) {
  int fd = ::open(path.c_str(), directory ? (O_RDONLY | O_DIRECTORY) : O_RDONLY);
  if (fd < 0) throw IoError(path + ": cannot open to sync");
  const int status = ::fsync(fd);
  ::close(fd);
  if (status != 0 && !directory) throw IoError(path + ": fsync failed");
}
}  // namespace

void write_checkpoint(const std::string& dir, const Checkpoint& cp) {
  h5::QuietErrors quiet;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw IoError(dir + ": cannot create the checkpoint directory: " + ec.message());
  const std::string path = (std::filesystem::path(dir) / "checkpoint.h5").string();
  const std::string tmp = path + ".tmp";
  {
    h5::Handle file = h5::check(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT),
                                tmp + ": cannot create");
    h5::Handle root = h5::open_group(file, "/", tmp);
    h5::write_attribute(root, "format", std::string(kMagic));
    h5::write_attribute(root, "time", cp.time);
    h5::write_attribute(root, "step", cp.step);
    h5::Handle reals = h5::create_group(file, "reals");
    for (const auto& [name, values] : cp.reals) {
      h5::write_array(reals, name, values.data(), values.size());
    }
    h5::Handle integers = h5::create_group(file, "integers");
    for (const auto& [name, values] : cp.integers) {
      h5::write_array(integers, name, values.data(), values.size());
    }
    h5::check_status(H5Fflush(file, H5F_SCOPE_GLOBAL), tmp + ": cannot flush");
  }
  sync_path(tmp, false);
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw IoError(path + ": cannot rename the checkpoint into place: " + ec.message());
  sync_path(dir, true);
}

Checkpoint read_checkpoint(const std::string& dir) {
  h5::QuietErrors quiet;
  const std::string path = (std::filesystem::path(dir) / "checkpoint.h5").string();
  if (!std::filesystem::exists(path)) throw IoError(path + ": no checkpoint to resume from");
  h5::Handle file = h5::check(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT),
                              path + ": cannot open the checkpoint");
  h5::Handle root = h5::open_group(file, "/", path);
  if (h5::read_string_attribute(root, "format", path) != kMagic) {
    throw IoError(path + ": not a wecsph checkpoint (format attribute differs)");
  }
  Checkpoint cp;
  cp.time = h5::read_double_attribute(root, "time", path);
  cp.step = h5::read_integer_attribute(root, "step", path);
  h5::Handle reals = h5::open_group(file, "reals", path);
  for (const std::string& name : h5::datasets_below(reals, path)) {
    cp.reals[name] = h5::read_doubles(reals, name, path + ": /reals");
  }
  h5::Handle integers = h5::open_group(file, "integers", path);
  for (const std::string& name : h5::datasets_below(integers, path)) {
    cp.integers[name] = h5::read_integers(integers, name, path + ": /integers");
  }
  return cp;
}

}  // namespace wec::sph::io
