#pragma once
// Writes one SPH run to DIR/run.h5 (+ DIR/run.xmf for ParaView), following the output contract
// documented in docs/OUTPUT.md: root attributes, /series (probe channels, appended in chunks to
// extendable datasets) and /snapshots/NNNNNN (particle fields).
//
// Crash safety: append() only buffers in memory; the HDF5 file is touched only inside flush() and
// write_snapshot(), each of which ends with H5Fflush. A run killed between those calls therefore
// leaves run.h5 exactly as it was after the last flush, readable without repair. A new run.h5 is
// written as run.h5.part and renamed once its first flush is done, so a run killed while starting
// leaves either no run.h5 (or the previous run's, intact) or a readable one.
#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "sph/io/io_error.hpp"

namespace wec::sph::io {

// Provenance and the scales a reader needs to interpret the fields (SI units).
struct RunInfo {
  std::string scene_text, version;
  int dim = 2;
  double dp = 0, h = 0, c0 = 0, rho0 = 0;
};

// One probe series: its dataset name under /series and its units (e.g. "m", "Pa", "J").
struct Channel {
  std::string name, units;
};

// Borrowed particle fields of one snapshot; vectors are interleaved (x0 y0 [z0] x1 ...).
struct SnapshotView {
  double time = 0;
  int dim = 2;
  std::size_t n = 0;
  const double* position = nullptr;  // n*dim
  const double* velocity = nullptr;  // n*dim
  const double* density = nullptr;   // n
  const double* pressure = nullptr;  // n
  const int* kind = nullptr;         // n (0 fluid, 1 boundary, ...)
  const double* spacing = nullptr;   // n, each particle's spacing dp (m); optional
  const long long* id = nullptr;     // n, each particle's id (Particles::id); optional
};

// The scene text a run stored (DIR/run.h5 `scene`), read without changing the file; throws
// IoError when there is no run.h5 or no scene in it.
std::string stored_scene_text(const std::string& dir);

class RunWriter {
 public:
  // A new run: creates DIR (and parents), replaces any run.h5/run.xmf there.
  static RunWriter create(const std::string& dir, const RunInfo& info,
                          const std::vector<Channel>& channels);
  // Continues DIR/run.h5 from a checkpoint at `checkpoint_time`: series rows and snapshots with
  // time > checkpoint_time are dropped (rows at exactly that time are kept), and later appends
  // continue after what is left. Call flush() before write_checkpoint() so that run.h5 holds
  // every row up to the checkpoint.
  static RunWriter resume(const std::string& dir, double checkpoint_time);

  RunWriter(RunWriter&&) noexcept;
  RunWriter& operator=(RunWriter&&) noexcept;
  ~RunWriter();  // flushes and closes; errors there are swallowed (call flush() to see them)

  // One row: values[i] belongs to channels()[i]. Buffered until flush().
  void append(double time, std::span<const double> values);
  // Writes /snapshots/NNNNNN, rewrites run.xmf, then flushes (series included).
  void write_snapshot(const SnapshotView& snapshot);
  // Root attributes (summary results); an existing attribute of that name is replaced.
  void set_attribute(const std::string& name, double value);
  void set_attribute(const std::string& name, const std::string& value);
  // A root string attribute ("" when absent), e.g. the version of a resumed run's first sitting.
  std::string string_attribute(const std::string& name) const;
  // Buffered rows to disk and H5Fflush: from here on a killed run still leaves a readable file.
  void flush();

  const std::vector<Channel>& channels() const;
  std::size_t rows() const;       // series rows in the file plus buffered ones
  std::size_t snapshots() const;  // snapshots in the file
  const std::string& directory() const;

 private:
  struct State;
  explicit RunWriter(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

}  // namespace wec::sph::io
