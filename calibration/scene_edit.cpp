#include "calibration/scene_edit.hpp"

#include <charconv>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "calibration/device_file_writer.hpp"
#include "sph/input/parameter_dictionary.hpp"

namespace wec::calibration {

namespace {

using input::InputError;

std::vector<std::string> split_path(const std::string& key, const std::string& edit) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const auto dot = key.find('.', start);
    parts.push_back(key.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (parts.back().empty()) throw InputError(fmt::format("scene edit '{}': malformed key", edit));
    if (dot == std::string::npos) return parts;
    start = dot + 1;
  }
}

// A table holding the value as "v".
toml::table parse_value(const std::string& value) {
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + value);
  } catch (const toml::parse_error&) {
    parsed = toml::table{};
    parsed.insert("v", value);  // a bare word is a string
  }
  return parsed;
}

// The element of an array of tables with name == part, or at index part.
toml::table* element(toml::array& arr, const std::string& part, const std::string& walked,
                     const std::string& edit) {
  std::size_t index = 0;
  const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), index);
  if (ec == std::errc{} && end == part.data() + part.size()) {
    if (index >= arr.size() || !arr.get(index)->is_table())
      throw InputError(
          fmt::format("scene edit '{}': {} has no table at index {}", edit, walked, index));
    return arr.get(index)->as_table();
  }
  std::vector<std::string> names;
  for (auto& n : arr)
    if (auto* t = n.as_table())
      if (auto nm = (*t)["name"].value<std::string>()) {
        if (*nm == part) return t;
        names.push_back(*nm);
      }
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  throw InputError(fmt::format("scene edit '{}': {} has no element named '{}' (names: {})", edit,
                               walked, part, list.empty() ? "none" : list));
}

void apply_edit(toml::table& root, const std::string& edit) {
  const auto eq = edit.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError(fmt::format("scene edit '{}': expected KEY=VALUE or KEY+=VALUE", edit));
  const bool append = edit[eq - 1] == '+';
  const std::string key = edit.substr(0, append ? eq - 1 : eq);
  const std::vector<std::string> parts = split_path(key, edit);
  toml::table* table = &root;
  std::string walked;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    const std::string& part = parts[i];
    toml::node* next = table->get(part);
    walked += (walked.empty() ? "" : ".") + part;
    if (!next) {  // a missing table is made (the scene reader rejects keys it does not know)
      table = table->insert_or_assign(part, toml::table{}).first->second.as_table();
      continue;
    }
    if (auto* t = next->as_table()) {
      table = t;
    } else if (auto* a = next->as_array()) {
      ++i;
      if (i + 1 >= parts.size())
        throw InputError(
            fmt::format("scene edit '{}': {} is an array: name an element", edit, walked));
      table = element(*a, parts[i], walked, edit);
      walked += "." + parts[i];
    } else {
      throw InputError(fmt::format("scene edit '{}': '{}' is not a table", edit, walked));
    }
  }
  toml::table parsed = parse_value(edit.substr(eq + 1));
  toml::node& value = *parsed.get("v");
  if (append) {
    toml::array* arr = (*table)[parts.back()].as_array();
    if (!arr)
      throw InputError(
          fmt::format("scene edit '{}': '{}' is not an array to append to", edit, key));
    arr->push_back(std::move(value));
  } else {
    table->insert_or_assign(parts.back(), std::move(value));
  }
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
    root = toml::parse(ss.str(), scene_file);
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
  toml::table root;
  try {
    root = toml::parse(stored_text);
  } catch (const toml::parse_error& e) {
    throw InputError(fmt::format("stored scene:{}:{}: {}", e.source().begin.line,
                                 e.source().begin.column, e.description()));
  }
  const std::string mark = "# --set ";
  std::istringstream lines(stored_text);
  for (std::string line; std::getline(lines, line);)
    if (line.rfind(mark, 0) == 0) apply_edit(root, line.substr(mark.size()));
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
