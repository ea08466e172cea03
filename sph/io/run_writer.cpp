#include "sph/io/run_writer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "sph/io/hdf5_handle.hpp"
#include "sph/io/xdmf_writer.hpp"

namespace wec::sph::io {

namespace {
constexpr hsize_t kSeriesChunk = 4096;        // rows per HDF5 chunk of a series
constexpr std::size_t kAutoFlushRows = 4096;  // buffered rows that trigger a flush
constexpr long long kFormatVersion = 1;       // root attribute format_version (docs/OUTPUT.md)

std::string snapshot_name(std::size_t index) {
  return fmt::format("{:06d}", index);
}

void check_channel_names(const std::string& file, const std::vector<Channel>& channels) {
  std::set<std::string> seen;
  for (const Channel& c : channels) {
    if (c.name.empty() || c.name == "time" || c.name.find('/') != std::string::npos ||
        c.name.find('.') == 0) {
      throw IoError(file + ": invalid series channel name '" + c.name +
                    "' (empty, 'time', '/' or a leading '.')");
    }
    if (!seen.insert(c.name).second) {
      throw IoError(file + ": series channel '" + c.name + "' given twice");
    }
  }
}

// Opens or creates with file locking off, so a reader (plot_run.py, calibration) can look at a
// run while it is being written; one writer per directory is the caller's responsibility.
h5::Handle file_access() {
  h5::Handle fapl = h5::check(H5Pcreate(H5P_FILE_ACCESS), "HDF5 file access list");
#if H5_VERSION_GE(1, 10, 7)
  h5::check_status(H5Pset_file_locking(fapl, false, true), "HDF5 file locking");
#endif
  return fapl;
}
}  // namespace

struct RunWriter::State {
  std::string dir, h5_path, xmf_path;
  int dim = 2;
  std::vector<Channel> channels;
  h5::Handle file, series, snapshots_group, time_ds;
  std::vector<h5::Handle> channel_ds;
  std::vector<double> time_buffer;
  std::vector<std::vector<double>> channel_buffers;
  std::size_t rows_on_disk = 0;
  std::vector<XdmfSnapshot> snapshots;
  std::size_t next_snapshot = 0;

  void write_buffers() {
    if (time_buffer.empty()) return;
    const hsize_t count = time_buffer.size();
    h5::append_series(time_ds, time_buffer.data(), count, h5_path + ": /series/time");
    for (std::size_t c = 0; c < channels.size(); ++c) {
      h5::append_series(channel_ds[c], channel_buffers[c].data(), count,
                        h5_path + ": /series/" + channels[c].name);
      channel_buffers[c].clear();
    }
    time_buffer.clear();
    rows_on_disk += count;
  }

  void flush_file() {
    h5::check_status(H5Fflush(file, H5F_SCOPE_GLOBAL), h5_path + ": cannot flush");
  }

  void write_xmf() {
    write_xdmf(xmf_path, std::filesystem::path(h5_path).filename().string(), snapshots);
  }
};

RunWriter::RunWriter(std::unique_ptr<State> state) : state_(std::move(state)) {}
RunWriter::RunWriter(RunWriter&&) noexcept = default;
RunWriter& RunWriter::operator=(RunWriter&& other) noexcept {
  if (this != &other) {
    if (state_) {
      try {
        flush();
      } catch (...) {
      }
    }
    state_ = std::move(other.state_);
  }
  return *this;
}

RunWriter::~RunWriter() {
  if (!state_) return;
  try {
    flush();
  } catch (...) {  // a destructor must not throw; flush() explicitly to see errors
  }
}

RunWriter RunWriter::create(const std::string& dir, const RunInfo& info,
                            const std::vector<Channel>& channels) {
  h5::QuietErrors quiet;
  auto s = std::make_unique<State>();
  s->dir = dir;
  s->h5_path = (std::filesystem::path(dir) / "run.h5").string();
  s->xmf_path = (std::filesystem::path(dir) / "run.xmf").string();
  if (info.dim != 2 && info.dim != 3) {
    throw IoError(s->h5_path + ": dim must be 2 or 3, not " + std::to_string(info.dim));
  }
  check_channel_names(s->h5_path, channels);
  s->dim = info.dim;
  s->channels = channels;

  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw IoError(dir + ": cannot create the output directory: " + ec.message());
  // A new run must not be resumable from an older run's checkpoint in the same directory.
  std::filesystem::remove(std::filesystem::path(dir) / "checkpoint.h5", ec);

  // The new file is made under a temporary name and renamed to run.h5 once its first flush is
  // done: a run killed while HDF5 writes the superblock and the empty series (or while it
  // truncates an older run.h5) would otherwise leave a run.h5 that no reader can open.
  const std::string part = s->h5_path + ".part";
  std::filesystem::remove(part, ec);
  h5::Handle fapl = file_access();
  s->file = h5::check(H5Fcreate(part.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl),
                      s->h5_path + ": cannot create");
  h5::Handle root = h5::open_group(s->file, "/", s->h5_path);
  h5::write_attribute(root, "scene", info.scene_text);
  h5::write_attribute(root, "version", info.version);
  h5::write_attribute(root, "dim", static_cast<long long>(info.dim));
  h5::write_attribute(root, "dp", info.dp);
  h5::write_attribute(root, "h", info.h);
  h5::write_attribute(root, "c0", info.c0);
  h5::write_attribute(root, "rho0", info.rho0);
  h5::write_attribute(root, "format_version", kFormatVersion);

  // series: time first, then channels in the given order (creation order is tracked)
  s->series = h5::create_group(s->file, "series", true);
  s->time_ds = h5::create_series(s->series, "time", kSeriesChunk);
  h5::write_attribute(s->time_ds, "units", std::string("s"));
  for (const Channel& c : channels) {
    h5::Handle ds = h5::create_series(s->series, c.name, kSeriesChunk);
    h5::write_attribute(ds, "units", c.units);
    s->channel_ds.push_back(std::move(ds));
  }
  s->channel_buffers.resize(channels.size());
  s->snapshots_group = h5::create_group(s->file, "snapshots", true);
  s->flush_file();
  std::filesystem::rename(part, s->h5_path, ec);  // atomic: the old run.h5 or the new one
  if (ec) throw IoError(s->h5_path + ": cannot rename " + part + ": " + ec.message());
  s->write_xmf();
  return RunWriter(std::move(s));
}

RunWriter RunWriter::resume(const std::string& dir, double checkpoint_time) {
  h5::QuietErrors quiet;
  auto s = std::make_unique<State>();
  s->dir = dir;
  s->h5_path = (std::filesystem::path(dir) / "run.h5").string();
  s->xmf_path = (std::filesystem::path(dir) / "run.xmf").string();
  if (!std::filesystem::exists(s->h5_path)) {
    throw IoError(s->h5_path + ": cannot resume: the file does not exist");
  }
  h5::Handle fapl = file_access();
  s->file = h5::check(H5Fopen(s->h5_path.c_str(), H5F_ACC_RDWR, fapl),
                      s->h5_path + ": cannot open to resume");
  h5::Handle root = h5::open_group(s->file, "/", s->h5_path);
  s->dim = static_cast<int>(h5::read_integer_attribute(root, "dim", s->h5_path));

  // series: keep the rows up to the checkpoint time, in every channel
  s->series = h5::open_group(s->file, "series", s->h5_path);
  s->time_ds = h5::check(H5Dopen2(s->series, "time", H5P_DEFAULT),
                         s->h5_path + ": cannot open /series/time");
  const std::vector<double> time = h5::read_doubles(s->series, "time", s->h5_path);
  std::size_t keep = std::upper_bound(time.begin(), time.end(), checkpoint_time) - time.begin();
  for (const std::string& name : h5::children(s->series, s->h5_path)) {
    if (name == "time") continue;
    h5::Handle ds = h5::check(H5Dopen2(s->series, name.c_str(), H5P_DEFAULT),
                              s->h5_path + ": cannot open /series/" + name);
    s->channels.push_back({name, h5::read_string_attribute(ds, "units", s->h5_path)});
    // a run killed inside a flush may leave channels of unequal length: keep the common part
    keep = std::min<std::size_t>(keep, h5::shape(s->series, name, s->h5_path).at(0));
    s->channel_ds.push_back(std::move(ds));
  }
  h5::resize_series(s->time_ds, keep, s->h5_path + ": /series/time");
  for (std::size_t c = 0; c < s->channels.size(); ++c) {
    h5::resize_series(s->channel_ds[c], keep, s->h5_path + ": /series/" + s->channels[c].name);
  }
  s->rows_on_disk = keep;
  s->channel_buffers.resize(s->channels.size());

  // snapshots: drop those after the checkpoint, keep the others for run.xmf
  s->snapshots_group = h5::open_group(s->file, "snapshots", s->h5_path);
  for (const std::string& name : h5::children(s->snapshots_group, s->h5_path)) {
    h5::Handle group = h5::open_group(s->snapshots_group, name, s->h5_path);
    const double t = h5::read_double_attribute(group, "time", s->h5_path + ": /snapshots/" + name);
    if (t > checkpoint_time) {
      group.reset();
      h5::check_status(H5Ldelete(s->snapshots_group, name.c_str(), H5P_DEFAULT),
                       s->h5_path + ": cannot drop /snapshots/" + name);
      continue;
    }
    const std::vector<hsize_t> dims = h5::shape(group, "density", s->h5_path);
    s->snapshots.push_back({"/snapshots/" + name, t, static_cast<std::size_t>(dims.at(0)), s->dim,
                            h5::exists(group, "spacing"), h5::exists(group, "id")});
    s->next_snapshot = std::max<std::size_t>(s->next_snapshot, std::stoul(name) + 1);
  }
  std::sort(s->snapshots.begin(), s->snapshots.end(),
            [](const XdmfSnapshot& a, const XdmfSnapshot& b) { return a.group < b.group; });
  s->flush_file();
  s->write_xmf();
  return RunWriter(std::move(s));
}

void RunWriter::append(double time, std::span<const double> values) {
  State& s = *state_;
  if (values.size() != s.channels.size()) {
    throw IoError(fmt::format("{}: append got {} values for {} channels", s.h5_path, values.size(),
                              s.channels.size()));
  }
  s.time_buffer.push_back(time);
  for (std::size_t c = 0; c < values.size(); ++c) s.channel_buffers[c].push_back(values[c]);
  if (s.time_buffer.size() >= kAutoFlushRows) flush();
}

void RunWriter::write_snapshot(const SnapshotView& v) {
  h5::QuietErrors quiet;
  State& s = *state_;
  if (v.dim != s.dim) {
    throw IoError(
        fmt::format("{}: snapshot has dim {}, the run has dim {}", s.h5_path, v.dim, s.dim));
  }
  if (v.n > 0 && (!v.position || !v.velocity || !v.density || !v.pressure || !v.kind)) {
    throw IoError(s.h5_path + ": snapshot is missing a field (null pointer)");
  }
  const std::string name = snapshot_name(s.next_snapshot);
  const std::string where = s.h5_path + ": /snapshots/" + name;
  {
    h5::Handle group = h5::create_group(s.snapshots_group, name);
    h5::write_attribute(group, "time", v.time);
    const std::size_t dim = static_cast<std::size_t>(v.dim);
    h5::write_array(group, "position", v.position, v.n, dim);
    h5::write_array(group, "velocity", v.velocity, v.n, dim);
    h5::write_array(group, "density", v.density, v.n);
    h5::write_array(group, "pressure", v.pressure, v.n);
    h5::write_array(group, "kind", v.kind, v.n);
    if (v.spacing) h5::write_array(group, "spacing", v.spacing, v.n);
    if (v.id) h5::write_array(group, "id", v.id, v.n);
  }
  ++s.next_snapshot;
  s.snapshots.push_back(
      {"/snapshots/" + name, v.time, v.n, v.dim, v.spacing != nullptr, v.id != nullptr});
  flush();
  s.write_xmf();
}

void RunWriter::set_attribute(const std::string& name, double value) {
  h5::QuietErrors quiet;
  h5::Handle root = h5::open_group(state_->file, "/", state_->h5_path);
  h5::write_attribute(root, name, value);
  state_->flush_file();
}

void RunWriter::set_attribute(const std::string& name, const std::string& value) {
  h5::QuietErrors quiet;
  h5::Handle root = h5::open_group(state_->file, "/", state_->h5_path);
  h5::write_attribute(root, name, value);
  state_->flush_file();
}

std::string stored_scene_text(const std::string& dir) {
  h5::QuietErrors quiet;
  const std::string path = (std::filesystem::path(dir) / "run.h5").string();
  if (!std::filesystem::exists(path)) throw IoError(path + ": no run file to resume");
  h5::Handle fapl = file_access();  // no file locking, as the writer (shared file systems)
  h5::Handle file = h5::check(H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl), path + ": cannot open");
  h5::Handle root = h5::open_group(file, "/", path);
  if (H5Aexists(root, "scene") <= 0) throw IoError(path + ": no scene attribute");
  return h5::read_string_attribute(root, "scene", path);
}

std::string RunWriter::string_attribute(const std::string& name) const {
  h5::QuietErrors quiet;
  h5::Handle root = h5::open_group(state_->file, "/", state_->h5_path);
  if (H5Aexists(root, name.c_str()) <= 0) return {};
  return h5::read_string_attribute(root, name, state_->h5_path);
}

void RunWriter::flush() {
  h5::QuietErrors quiet;
  state_->write_buffers();
  state_->flush_file();
}

const std::vector<Channel>& RunWriter::channels() const {
  return state_->channels;
}
std::size_t RunWriter::rows() const {
  return state_->rows_on_disk + state_->time_buffer.size();
}
std::size_t RunWriter::snapshots() const {
  return state_->snapshots.size();
}
const std::string& RunWriter::directory() const {
  return state_->dir;
}

}  // namespace wec::sph::io
