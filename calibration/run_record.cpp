#include "calibration/run_record.hpp"

#include <filesystem>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "calibration/calibration_error.hpp"
#include "calibration/scene_edit.hpp"
#include "common/input/parameter_dictionary.hpp"
#include "sph/io/hdf5_handle.hpp"

namespace wec::calibration {

namespace h5 = wec::sph::io::h5;

const std::vector<double>& RunRecord::channel(const std::string& name) const {
  const auto it = series.find(name);
  if (it != series.end()) return it->second;
  std::string have;
  for (const auto& [k, v] : series) have += (have.empty() ? "" : ", ") + k;
  throw CalibrationError(
      fmt::format("{}: no series '{}' (it has: {})", file, name, have.empty() ? "none" : have));
}

std::vector<double> RunRecord::sum(const std::vector<std::string>& names) const {
  std::vector<double> out(time.size(), 0.0);
  for (const auto& n : names) {
    const auto& c = channel(n);
    for (std::size_t i = 0; i < out.size(); ++i) out[i] += c[i];
  }
  return out;
}

bool RunRecord::finished() const {
  if (std::isnan(wall_seconds)) return false;
  return !(end_time < target_end_time * (1.0 - 1e-9));  // NaN on either side: the summary decides
}

namespace {

// The end time of the scene a run ran: the stored text with its `# --set` edits applied (a
// `wec run --set time.end=...` changes it), NaN when the text does not parse or has no end.
double scene_end(const std::string& scene) {
  try {
    return scene_of_run(scene)["time"]["end"].value<double>().value_or(std::nan(""));
  } catch (const input::InputError&) {
    return std::nan("");
  }
}

}  // namespace

RunRecord read_run_record(const std::string& path) {
  namespace fs = std::filesystem;
  RunRecord r;
  r.file = fs::path(path).extension() == ".h5" ? path : (fs::path(path) / "run.h5").string();
  if (!fs::is_regular_file(r.file))
    throw CalibrationError(fmt::format("{}: no such SPH run file", r.file));
  try {
    h5::QuietErrors quiet;
    h5::Handle file =
        h5::check(H5Fopen(r.file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), r.file + ": cannot open");
    h5::Handle root = h5::open_group(file, "/", r.file);
    r.scene = h5::read_string_attribute(root, "scene", r.file);
    r.version = h5::read_string_attribute(root, "version", r.file);
    r.dim = static_cast<int>(h5::read_integer_attribute(root, "dim", r.file));
    r.dp = h5::read_double_attribute(root, "dp", r.file);
    r.h = h5::read_double_attribute(root, "h", r.file);
    r.c0 = h5::read_double_attribute(root, "c0", r.file);
    r.rho0 = h5::read_double_attribute(root, "rho0", r.file);
    for (auto [name, value] :
         {std::pair{"wall_seconds", &r.wall_seconds}, std::pair{"threads", &r.threads},
          std::pair{"particle_steps_per_second", &r.particle_steps_per_second},
          std::pair{"end_time", &r.end_time}, std::pair{"target_end_time", &r.target_end_time}})
      if (H5Aexists(root, name) > 0) *value = h5::read_double_attribute(root, name, r.file);
    if (std::isnan(r.target_end_time)) r.target_end_time = scene_end(r.scene);
    if (h5::exists(root, "snapshots")) {
      h5::Handle snaps = h5::open_group(file, "snapshots", r.file);
      if (h5::exists(snaps, "000000")) {
        h5::Handle first = h5::open_group(snaps, "000000", r.file);
        if (h5::exists(first, "kind")) {
          h5::Handle kind = h5::check(H5Dopen2(first, "kind", H5P_DEFAULT), r.file + ": kind");
          h5::Handle space = h5::check(H5Dget_space(kind), r.file + ": kind");
          hsize_t n = 0;
          if (H5Sget_simple_extent_ndims(space) == 1) H5Sget_simple_extent_dims(space, &n, nullptr);
          r.initial_particles = static_cast<std::size_t>(n);
        }
      }
    }
    h5::Handle series = h5::open_group(file, "series", r.file);
    r.time = h5::read_doubles(series, "time", r.file);
    for (const auto& name : h5::children(series, r.file)) {
      if (name == "time") continue;
      auto values = h5::read_doubles(series, name, r.file);
      if (values.size() != r.time.size())
        throw CalibrationError(fmt::format("{}: series '{}' has {} values, time has {}", r.file,
                                           name, values.size(), r.time.size()));
      h5::Handle ds = h5::check(H5Dopen2(series, name.c_str(), H5P_DEFAULT),
                                r.file + ": series '" + name + "'");
      r.units[name] = h5::read_string_attribute(ds, "units", r.file);
      r.series[name] = std::move(values);
    }
  } catch (const wec::sph::io::IoError& e) {
    throw CalibrationError(fmt::format("reading SPH run: {}", e.what()));
  }
  return r;
}

}  // namespace wec::calibration
