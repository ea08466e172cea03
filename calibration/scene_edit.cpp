#include "calibration/scene_edit.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "calibration/device_file_writer.hpp"
#include "common/input/parameter_dictionary.hpp"
#include "sph/scene/float_device.hpp"

namespace wec::calibration {

namespace {

using input::InputError;

void apply_edit(toml::table& root, const std::string& edit) {
  input::apply_edit(root, edit, input::MissingTables::create, fmt::format("scene edit '{}'", edit),
                    "the scene");
}

}  // namespace

std::string edited_scene_text(const std::string& scene_file,
                              const std::vector<std::string>& edits) {
  std::ifstream in(scene_file);
  if (!in) throw InputError(fmt::format("{}: cannot open scene file", scene_file));
  std::stringstream ss;
  ss << in.rdbuf();
  toml::table root;
  try {
    // each float's device file written in: the derived scene, written elsewhere, needs no path
    root = toml::parse(sph::with_device_files_inline(ss.str(), scene_file), scene_file);
  } catch (const toml::parse_error& e) {
    throw InputError(fmt::format("{}:{}:{}: {}", scene_file, e.source().begin.line,
                                 e.source().begin.column, e.description()));
  }
  std::string header = fmt::format("# Derived from {} with the scene edits:\n", scene_file);
  for (const auto& e : edits) {
    apply_edit(root, e);
    header += "#   " + e + "\n";
  }
  std::ostringstream out;
  out << header << toml::toml_formatter(root) << "\n";
  return out.str();
}

toml::table scene_of_run(const std::string& stored_text) {
  const input::StoredText stored = input::split_stored_text(stored_text);
  toml::table root;
  try {
    root = toml::parse(stored.text);
  } catch (const toml::parse_error& e) {
    throw InputError(fmt::format("stored scene:{}:{}: {}", e.source().begin.line,
                                 e.source().begin.column, e.description()));
  }
  for (const auto& edit : stored.edits) apply_edit(root, edit);
  return root;
}

void write_if_changed(const std::string& file, const std::string& text) {
  std::ifstream in(file);
  if (in) {
    std::stringstream ss;
    ss << in.rdbuf();
    if (ss.str() == text) return;
  }
  write_text_file(file, text);
}

}  // namespace wec::calibration
