#include "calibration/device_file_writer.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "calibration/calibration_error.hpp"

namespace wec::calibration {

namespace {

toml::array array_of(const std::vector<double>& v) {
  toml::array a;
  for (double x : v) a.push_back(x);
  return a;
}

}  // namespace

std::string device_file_text(const std::string& base_device_text, const HydrodynamicTable& t,
                             const std::map<std::string, std::string>& provenance,
                             const std::vector<std::string>& header) {
  toml::table root;
  try {
    root =
        toml::parse(std::string_view(base_device_text), std::string_view("starting device file"));
  } catch (const toml::parse_error& e) {
    throw CalibrationError(fmt::format(
        "device file writer: the starting device file is not TOML: {}", e.description()));
  }
  if (!root["device"].is_table())
    throw CalibrationError("device file writer: the starting device file has no [device] table");
  const std::size_t n = t.omega.size();
  for (const auto* col :
       {&t.added_inertia, &t.radiation_damping, &t.excitation_amplitude, &t.excitation_phase})
    if (col->size() != n)
      throw CalibrationError(fmt::format(
          "device file writer: a column has {} values, the omega table has {}", col->size(), n));

  // hydrodynamics, replaced as a whole
  toml::table hydro;
  hydro.insert("omega", array_of(t.omega));
  hydro.insert("added_inertia", array_of(t.added_inertia));
  hydro.insert("added_inertia_inf", t.added_inertia_inf);
  hydro.insert("radiation_damping", array_of(t.radiation_damping));
  hydro.insert("excitation_amplitude", array_of(t.excitation_amplitude));
  hydro.insert("excitation_phase", array_of(t.excitation_phase));
  hydro.insert("quadratic_damping", t.quadratic_damping);
  if (t.added_stiffness != 0.0) hydro.insert("added_stiffness", t.added_stiffness);
  root.insert_or_assign("hydrodynamics", std::move(hydro));

  // provenance: the starting file's entries, then the calibration's (which win)
  toml::table prov;
  if (const toml::table* old = root["provenance"].as_table())
    for (const auto& [k, v] : *old)
      if (v.is_string()) prov.insert(k, v);
  for (const auto& [k, v] : provenance) prov.insert_or_assign(k, v);
  root.insert_or_assign("provenance", std::move(prov));

  std::ostringstream out;
  for (const auto& line : header) out << "# " << line << "\n";
  out << "\n" << toml::toml_formatter(root) << "\n";
  return out.str();
}

void write_text_file(const std::string& file, const std::string& text) {
  namespace fs = std::filesystem;
  const fs::path path(file);
  if (path.has_parent_path()) fs::create_directories(path.parent_path());
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp);
    out << text;
    if (!out) throw CalibrationError(fmt::format("cannot write '{}'", tmp.string()));
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec)
    throw CalibrationError(
        fmt::format("cannot rename '{}' to '{}': {}", tmp.string(), file, ec.message()));
}

}  // namespace wec::calibration
