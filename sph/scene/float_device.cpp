#include "sph/scene/float_device.hpp"

#include <array>
#include <filesystem>
#include <sstream>
#include <vector>

#include <fmt/format.h>
#include <toml++/toml.h>

namespace wec::sph {

using input::Section;

namespace {

namespace fs = std::filesystem;

// A device file named by a scene: relative to the scene file's folder.
std::string device_file(const std::string& name, const std::string& scene_file) {
  const fs::path p(name);
  return p.is_absolute() ? name : (fs::path(scene_file).parent_path() / p).string();
}

// The body keys that would repeat a number of the float's device, and the device's key for it.
constexpr std::array<std::array<const char*, 2>, 8> kDeviceOwned{{
    {"radius", "radius"},
    {"cylinder_height", "cylinder_height"},
    {"sphere_centre", "sphere_centre"},
    {"arm_hinge", "hinge"},
    {"mass", "mass"},
    {"cog", "cog"},
    {"inertia", "inertia_cog"},
    {"inertia_diagonal", "inertia_cog"},
}};

}  // namespace

geometry::DeviceGeometry float_device(const Section& body, int dim) {
  const bool has_device = body.has("device");
  const std::string name = body.string("name", "float");
  for (const auto& [key, device_key] : kDeviceOwned) {
    if (!body.has(key)) continue;
    if (has_device)
      body.fail(key, fmt::format("the float's {} is its device's '{}': give it there (e.g. --set "
                                 "bodies.{}.device.{}=...), not here too",
                                 key, device_key, name, device_key));
    body.fail(key, fmt::format("a float takes its geometry and mass from a device: give device = "
                               "\"FILE\" (a device file, e.g. wavestar_1to10.linear-theory.toml) "
                               "or a [bodies.device] table with the device file's keys, where "
                               "this number is '{}'",
                               device_key));
  }
  if (!has_device)
    body.fail("device",
              "a float needs its device: device = \"FILE\" (a device file, relative to the scene) "
              "or a [bodies.device] table with the keys of a device file's [device] table");
  geometry::DeviceGeometry g;
  if (body.has_table("device")) {
    g = geometry::DeviceGeometry::from_section(body.section("device"));
  } else {
    const std::string file = device_file(body.string("device"), body.input_name());
    if (!fs::is_regular_file(file))
      body.fail("device", fmt::format("cannot open the device file '{}'", file));
    // the device file's own messages locate its keys there
    g = geometry::DeviceGeometry::from_section(
        input::Dictionary::from_file(file)->root().section("device"));
  }
  if (g.is_2d() != (dim == 2))
    body.fail("device", fmt::format("a {}D scene needs a {}D device (shape = \"{}\")", dim, dim,
                                    dim == 2 ? "cylinder-section-2d" : "hemisphere-cylinder"));
  return g;
}

std::optional<geometry::DeviceGeometry> device_of(const Section& body, int dim) {
  if (body.string("shape") != "float") return std::nullopt;
  return float_device(body, dim);
}

Eigen::Vector3d device_point(const Section& s, const std::string& key, int dim,
                             const std::optional<geometry::DeviceGeometry>& device,
                             Eigen::Vector3d geometry::DeviceGeometry::*owned,
                             const std::string& device_key) {
  if (!device) {
    const auto v = s.numbers(key, static_cast<std::size_t>(dim));
    return dim == 2 ? Eigen::Vector3d(v[0], 0.0, v[1]) : Eigen::Vector3d(v[0], v[1], v[2]);
  }
  if (s.has(key))
    s.fail(key, fmt::format("the float's device gives this point (its '{}'): remove it here",
                            device_key));
  return (*device).*owned;
}

namespace {

// A value of a device's [device] table as TOML text: numbers in their shortest exact form.
std::string toml_text(const toml::node& n) {
  if (const auto* f = n.as_floating_point()) {
    std::string s = fmt::format("{}", f->get());
    if (s.find_first_of(".eEni") == std::string::npos) s += ".0";
    return s;
  }
  if (const auto* a = n.as_array()) {
    std::string s = "[";
    for (std::size_t i = 0; i < a->size(); ++i) s += (i ? ", " : "") + toml_text(*a->get(i));
    return s + "]";
  }
  std::ostringstream out;
  n.visit([&](const auto& v) { out << v; });
  return out.str();
}

// FILE's [device] table as one inline table, or "" when it does not read as a device.
std::string inline_device(const std::string& file) {
  try {
    geometry::DeviceGeometry::from_section(
        input::Dictionary::from_file(file)->root().section("device"));
    const toml::table root = toml::parse_file(file);
    std::string s = "{ ";
    bool first = true;
    for (const auto& [key, value] : *root["device"].as_table()) {
      s += (first ? "" : ", ") + std::string(key.str()) + " = " + toml_text(value);
      first = false;
    }
    return s + " }";
  } catch (const input::InputError&) {
  } catch (const toml::parse_error&) {
  }
  return "";
}

}  // namespace

std::string with_device_files_inline(const std::string& text, const std::string& file) {
  toml::table root;
  try {
    root = toml::parse(std::string_view(text), std::string_view(file));
  } catch (const toml::parse_error&) {
    return text;  // the reader reports it
  }
  struct Replacement {
    std::size_t line, begin_column, end_column;  // 1-based, end exclusive
    std::string value, note;
  };
  std::vector<Replacement> todo;
  if (const auto* bodies = root["bodies"].as_array())
    for (const auto& b : *bodies) {
      const auto* t = b.as_table();
      const toml::node* d = t ? t->get("device") : nullptr;
      if (!d || !d->is_string() || (*t)["shape"].value_or(std::string()) != "float") continue;
      const auto& src = d->source();
      if (src.begin.line == 0 || src.begin.line != src.end.line) continue;
      const std::string path = device_file(d->as_string()->get(), file);
      std::string value = inline_device(path);
      if (value.empty()) continue;
      todo.push_back({src.begin.line, src.begin.column, src.end.column, std::move(value),
                      "device file " + d->as_string()->get()});
    }
  if (todo.empty()) return text;
  // rewrite line by line; a replaced value keeps its line, its comment gets the file's name
  std::string out;
  std::size_t line = 1, at = 0, next = 0;
  while (at <= text.size()) {
    const std::size_t end = text.find('\n', at);
    const std::size_t stop = end == std::string::npos ? text.size() : end;
    std::string l = text.substr(at, stop - at);
    if (next < todo.size() && todo[next].line == line) {
      const Replacement& r = todo[next++];
      // columns count characters: the line's bytes up to the value are ASCII in every case file,
      // and a line with other bytes before the value is left as it is
      bool ascii = true;
      for (std::size_t i = 0; i + 1 < r.end_column && i < l.size(); ++i)
        ascii = ascii && static_cast<unsigned char>(l[i]) < 0x80;
      if (ascii && r.end_column - 1 <= l.size()) {
        const bool commented = l.find('#', r.end_column - 1) != std::string::npos;
        l = l.substr(0, r.begin_column - 1) + r.value + l.substr(r.end_column - 1) +
            (commented ? " (" + r.note + ")" : "  # " + r.note);
      }
    }
    out += l;
    if (end == std::string::npos) break;
    out += '\n';
    at = end + 1;
    ++line;
  }
  return out;
}

}  // namespace wec::sph
