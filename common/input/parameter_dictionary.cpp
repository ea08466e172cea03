#include "common/input/parameter_dictionary.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>
#include <string_view>

#include <fmt/format.h>

namespace wec::input {

namespace {
// Control characters of a quoted value (a newline, a carriage return) written as escapes (\n,
// \r, \xNN), so that a message stays one line on a terminal and in a log.
std::string one_line(const std::string& message) {
  std::string out;
  out.reserve(message.size());
  for (const char c : message) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\n')
      out += "\\n";
    else if (c == '\r')
      out += "\\r";
    else if (u < 0x20 || u == 0x7f)
      out += fmt::format("\\x{:02x}", u);
    else
      out += c;
  }
  return out;
}
}  // namespace

bool Range::contains(double v) const {
  if (!std::isfinite(v)) return false;
  if (min_open ? !(v > min) : !(v >= min)) return false;
  if (max_open ? !(v < max) : !(v <= max)) return false;
  return true;
}

std::string Range::describe() const {
  auto bound = [](double b) {
    return std::isinf(b) ? std::string(b < 0 ? "-inf" : "inf") : fmt::format("{:g}", b);
  };
  return fmt::format("{}{}, {}{}", min_open || std::isinf(min) ? "(" : "[", bound(min), bound(max),
                     max_open || std::isinf(max) ? ")" : "]");
}

// ---- Dictionary ----

std::shared_ptr<Dictionary> Dictionary::from_string(const std::string& text,
                                                    const std::string& name) {
  std::shared_ptr<Dictionary> d(new Dictionary());
  d->name_ = name;
  d->text_ = text;
  try {
    d->root_ = toml::parse(d->text_, name);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw InputError(fmt::format("{}:{}:{}: {}", name, b.line, b.column, e.description()));
  }
  return d;
}

std::shared_ptr<Dictionary> Dictionary::from_file(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw InputError(fmt::format("{}: cannot open file", file));
  std::stringstream ss;
  ss << in.rdbuf();
  return from_string(ss.str(), file);
}

namespace {

// An element of an array of tables: the one whose `name` is `part`, or, when none has that name
// and `part` is a number, the one at that index (a name wins: an element named "0").
toml::table* element(toml::array& arr, const std::string& part, const std::string& walked,
                     const std::string& origin) {
  std::vector<std::string> names;
  for (auto& e : arr)
    if (auto* t = e.as_table())
      if (const auto* n = t->get("name"); n && n->is_string()) {
        if (n->as_string()->get() == part) return t;
        names.push_back(n->as_string()->get());
      }
  std::size_t index = 0;
  const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), index);
  const bool is_index = ec == std::errc{} && end == part.data() + part.size();
  if (is_index && index < arr.size() && arr.get(index)->is_table())
    return arr.get(index)->as_table();
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  const bool digits = !part.empty() && part.find_first_not_of("0123456789") == std::string::npos;
  throw InputError(fmt::format(
      "{}: [[{}]] has no element named '{}' (names: {}){}", origin, walked, part,
      list.empty() ? "none" : list,
      digits ? fmt::format(", and no table at index {} (it has {} elements)", part, arr.size())
             : ""));
}

// VALUE as TOML, held as "v"; a bare word is a string.
toml::table parse_value(const std::string& value, const std::string& origin) {
  try {
    return toml::parse("v = " + value, origin);
  } catch (const toml::parse_error&) {
    toml::table t;
    t.insert("v", value);
    return t;
  }
}

}  // namespace

namespace {

// The parts of a dotted key ("bodies.float.pto.C").
std::vector<std::string> key_parts(const std::string& key, const std::string& origin) {
  std::vector<std::string> parts;
  for (std::size_t start = 0;;) {
    const auto dot = key.find('.', start);
    parts.push_back(key.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (parts.back().empty()) throw InputError(fmt::format("{}: malformed key", origin));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return parts;
}

// The table that holds the last part of a key: walks the tables (and elements of arrays of
// tables) the other parts name, making the missing ones when `missing` says so.
toml::table* holder(toml::table& root, const std::vector<std::string>& parts, MissingTables missing,
                    const std::string& origin, const std::string& file) {
  toml::table* table = &root;
  std::string walked;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    walked += (walked.empty() ? "" : ".") + parts[i];
    toml::node* next = table->get(parts[i]);
    if (!next) {
      if (missing == MissingTables::refuse)
        throw InputError(fmt::format("{}: there is no table '{}' in {}", origin, walked, file));
      table = table->insert_or_assign(parts[i], toml::table{}).first->second.as_table();
    } else if (auto* t = next->as_table()) {
      table = t;
    } else if (auto* a = next->as_array()) {
      if (i + 2 >= parts.size())
        throw InputError(
            fmt::format("{}: '{}' is an array: name an element and a key", origin, walked));
      table = element(*a, parts[++i], walked, origin);
      walked += "." + parts[i];
    } else {
      throw InputError(fmt::format("{}: '{}' is not a table", origin, walked));
    }
  }
  return table;
}

}  // namespace

void apply_edit(toml::table& root, const std::string& assignment, MissingTables missing,
                const std::string& origin, const std::string& file) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError(fmt::format("{}: expected KEY=VALUE or KEY+=VALUE", origin));
  const bool append = assignment[eq - 1] == '+';
  const std::string key = assignment.substr(0, append ? eq - 1 : eq);
  const std::vector<std::string> parts = key_parts(key, origin);
  toml::table* table = holder(root, parts, missing, origin, file);
  toml::table parsed = parse_value(assignment.substr(eq + 1), origin);
  toml::node& value = *parsed.get("v");
  if (append) {
    toml::array* arr = (*table)[parts.back()].as_array();
    if (!arr) throw InputError(fmt::format("{}: '{}' is not an array to append to", origin, key));
    arr->push_back(std::move(value));
  } else {
    table->insert_or_assign(parts.back(), std::move(value));
  }
}

const toml::node& find_key(const toml::table& root, const std::string& key,
                           const std::string& origin, const std::string& file) {
  const std::vector<std::string> parts = key_parts(key, origin);
  // MissingTables::refuse: the walk only reads
  const toml::table* table =
      holder(const_cast<toml::table&>(root), parts, MissingTables::refuse, origin, file);
  const toml::node* node = table->get(parts.back());
  if (!node) throw InputError(fmt::format("{}: there is no key '{}' in {}", origin, key, file));
  return *node;
}

void Dictionary::set(const std::string& assignment) {
  const std::string origin = "--set " + assignment.substr(0, assignment.find('='));
  if (assignment.find_first_of("\n\r") != std::string::npos)
    throw InputError(
        one_line(origin + ": an edit is one line (it is kept as a '# --set' comment)"));
  apply_edit(root_, assignment, MissingTables::refuse, origin, name_);
  overrides_.push_back(assignment);
}

namespace {
constexpr std::string_view kSetComment = "\n# --set ";
}

StoredText split_stored_text(const std::string& stored) {
  // text() appends "\n# --set EDIT" per edit: take them off the end, last first
  StoredText s{stored, {}};
  for (;;) {
    const auto at = s.text.rfind(kSetComment);
    if (at == std::string::npos) break;
    const std::string edit = s.text.substr(at + kSetComment.size());
    if (edit.find('\n') != std::string::npos) break;  // a comment that is not the last line
    s.edits.insert(s.edits.begin(), edit);
    s.text.resize(at);
  }
  return s;
}

std::shared_ptr<Dictionary> Dictionary::from_stored_text(const std::string& stored,
                                                         const std::string& name) {
  const StoredText s = split_stored_text(stored);
  auto d = from_string(s.text, name);
  for (const auto& e : s.edits) d->set(e);
  return d;
}

Section Dictionary::root() {
  return Section(shared_from_this(), &root_, "");
}

std::string Dictionary::location(const toml::node* n) const {
  if (!n) return name_;
  const auto& src = n->source();
  const std::string file = src.path ? std::string(*src.path) : name_;
  if (src.begin.line == 0) return file;
  return fmt::format("{}:{}:{}", file, src.begin.line, src.begin.column);
}

bool Dictionary::used(const toml::node* n) const {
  return std::find(used_.begin(), used_.end(), n) != used_.end();
}

namespace {
struct Unused {
  const toml::node* node = nullptr;
  std::string key;
  toml::source_region where;  // of the key itself, so the message points at the name
};

void find_unused(const toml::table& t, const std::string& prefix,
                 const std::function<bool(const toml::node*)>& used, Unused& first) {
  for (const auto& [k, v] : t) {
    const std::string key =
        prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (!used(&v)) {
      const auto line = k.source().begin.line;
      if (!first.node || (line != 0 && line < first.where.begin.line))
        first = {&v, key, k.source()};
      continue;
    }
    if (const auto* sub = v.as_table()) find_unused(*sub, key, used, first);
    if (const auto* arr = v.as_array()) {
      for (std::size_t i = 0; i < arr->size(); ++i)
        if (const auto* st = arr->get(i)->as_table())
          find_unused(*st, fmt::format("{}[{}]", key, i), used, first);
    }
  }
}
}  // namespace

void Dictionary::check_all_used() const {
  Unused first;
  find_unused(
      root_, "", [this](const toml::node* n) { return used(n); }, first);
  if (first.node)
    throw InputError(fmt::format("{}:{}:{}: key '{}': unknown key (not used by this input)",
                                 first.where.path ? std::string(*first.where.path) : name_,
                                 first.where.begin.line, first.where.begin.column, first.key));
}

std::string Dictionary::text() const {
  std::string t = text_;
  for (const auto& o : overrides_) t += std::string(kSetComment) + o;
  return t;
}

// ---- Section ----

std::string Section::path(const std::string& key) const {
  if (key.empty()) return path_;
  return path_.empty() ? key : path_ + "." + key;
}

std::string Section::where(const std::string& key) const {
  if (!key.empty())
    if (const toml::node* n = table_->get(key)) return owner_->location(n);
  return owner_->location(table_);
}

void Section::fail(const std::string& key, const std::string& message) const {
  throw InputError(one_line(fmt::format("{}: key '{}': {}", where(key), path(key), message)));
}

bool Section::has(const std::string& key) const {
  return table_->contains(key);
}

bool Section::has_table(const std::string& key) const {
  const toml::node* n = table_->get(key);
  return n && n->is_table();
}

const std::string& Section::input_name() const {
  return owner_->name();
}

std::vector<std::string> Section::keys() const {
  std::vector<std::string> out;
  for (const auto& [k, v] : *table_) out.emplace_back(k.str());
  return out;
}

const toml::node* Section::node(const std::string& key) const {
  const toml::node* n = table_->get(key);
  if (n) owner_->mark(n);
  return n;
}

const toml::node* Section::required(const std::string& key) const {
  const toml::node* n = node(key);
  if (!n) fail(key, "missing required key");
  return n;
}

double Section::check(const std::string& key, double v, Range range) const {
  if (!range.contains(v))
    fail(key, fmt::format("value {:g} is outside the allowed range {}", v, range.describe()));
  return v;
}

namespace {
std::optional<double> as_number(const toml::node* n) {
  if (auto i = n->value_exact<int64_t>()) return static_cast<double>(*i);
  if (auto f = n->value_exact<double>()) return *f;
  return std::nullopt;
}
const char* type_name(const toml::node* n) {
  switch (n->type()) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a number";
    case toml::node_type::boolean:
      return "a boolean";
    default:
      return "a date/time";
  }
}
}  // namespace

double Section::number(const std::string& key, Range range) const {
  const toml::node* n = required(key);
  auto v = as_number(n);
  if (!v) fail(key, fmt::format("expected a number, got {}", type_name(n)));
  return check(key, *v, range);
}

double Section::number(const std::string& key, double fallback, Range range) const {
  if (!has(key)) return fallback;
  return number(key, range);
}

long long Section::integer(const std::string& key, Range range) const {
  const toml::node* n = required(key);
  auto v = n->value_exact<int64_t>();
  if (!v) fail(key, fmt::format("expected an integer, got {}", type_name(n)));
  check(key, static_cast<double>(*v), range);
  return *v;
}

long long Section::integer(const std::string& key, long long fallback, Range range) const {
  if (!has(key)) return fallback;
  return integer(key, range);
}

bool Section::boolean(const std::string& key, bool fallback) const {
  if (!has(key)) return fallback;
  const toml::node* n = required(key);
  auto v = n->value_exact<bool>();
  if (!v) fail(key, fmt::format("expected true or false, got {}", type_name(n)));
  return *v;
}

std::string Section::string(const std::string& key) const {
  const toml::node* n = required(key);
  auto v = n->value_exact<std::string>();
  if (!v) fail(key, fmt::format("expected a string, got {}", type_name(n)));
  return *v;
}

std::string Section::string(const std::string& key, const std::string& fallback) const {
  if (!has(key)) return fallback;
  return string(key);
}

std::string Section::choice(const std::string& key, const std::vector<std::string>& choices,
                            const std::string& fallback) const {
  const std::string v = string(key, fallback);
  if (std::find(choices.begin(), choices.end(), v) == choices.end()) {
    std::string list;
    for (const auto& c : choices) list += (list.empty() ? "" : ", ") + ("'" + c + "'");
    fail(key, fmt::format("'{}' is not one of {}", v, list));
  }
  return v;
}

std::optional<std::vector<double>> Section::numbers_if(const std::string& key, std::size_t size,
                                                       Range range) const {
  if (!has(key)) return std::nullopt;
  return numbers(key, size, range);
}

std::vector<double> Section::numbers(const std::string& key, std::size_t size, Range range) const {
  const toml::node* n = required(key);
  const toml::array* arr = n->as_array();
  if (!arr) fail(key, fmt::format("expected an array of numbers, got {}", type_name(n)));
  if (size != 0 && arr->size() != size)
    fail(key, fmt::format("expected {} numbers, got {}", size, arr->size()));
  std::vector<double> out;
  for (std::size_t i = 0; i < arr->size(); ++i) {
    auto v = as_number(arr->get(i));
    if (!v)
      fail(key, fmt::format("element {} is {}, expected a number", i, type_name(arr->get(i))));
    if (!range.contains(*v))
      fail(key, fmt::format("element {} = {:g} is outside the allowed range {}", i, *v,
                            range.describe()));
    out.push_back(*v);
  }
  return out;
}

Section Section::section(const std::string& key) const {
  const toml::node* n = required(key);
  if (!n->is_table()) fail(key, fmt::format("expected a table, got {}", type_name(n)));
  return Section(owner_, n->as_table(), path(key));
}

std::optional<Section> Section::section_if(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return section(key);
}

std::vector<Section> Section::sections(const std::string& key) const {
  std::vector<Section> out;
  if (!has(key)) return out;
  const toml::node* n = required(key);
  const toml::array* arr = n->as_array();
  if (!arr || !arr->is_array_of_tables())
    fail(key, fmt::format("expected an array of tables ([[{}]]), got {}", key, type_name(n)));
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const toml::node* t = arr->get(i);
    owner_->mark(t);
    out.push_back(Section(owner_, t->as_table(), fmt::format("{}[{}]", path(key), i)));
  }
  return out;
}

}  // namespace wec::input
