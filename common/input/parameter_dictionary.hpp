#pragma once
// One reader for every TOML input (scenes, device files, calibration plans): every key read is
// marked used, so unknown or unused keys, wrong types and out-of-range values are reported with
// file:line:column and the key's dotted name before any work starts.
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <toml++/toml.h>

namespace wec::input {

// Thrown for any bad input; what() is one line: "file:line:col: key 'a.b': message".
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Closed or open bounds for a number; the default accepts every finite value.
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;
  bool max_open = false;
  static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  static Range non_negative() {
    return {0.0, std::numeric_limits<double>::infinity(), false, false};
  }
  static Range closed(double lo, double hi) { return {lo, hi, false, false}; }
  static Range open_closed(double lo, double hi) { return {lo, hi, true, false}; }
  bool contains(double v) const;
  std::string describe() const;
};

class Dictionary;

// A view of one TOML table, with the dotted path that leads to it.
class Section {
 public:
  bool has(const std::string& key) const;
  bool has_table(const std::string& key) const;  // present and a table (not marked used)
  std::vector<std::string> keys() const;         // in file order
  // The name of the input this table was read from (Dictionary::name(): the file, for a file).
  const std::string& input_name() const;

  double number(const std::string& key, Range range = {}) const;  // required
  double number(const std::string& key, double fallback, Range range = {}) const;
  long long integer(const std::string& key, Range range = {}) const;
  long long integer(const std::string& key, long long fallback, Range range = {}) const;
  bool boolean(const std::string& key, bool fallback) const;
  std::string string(const std::string& key) const;
  std::string string(const std::string& key, const std::string& fallback) const;
  // A string that must be one of `choices`.
  std::string choice(const std::string& key, const std::vector<std::string>& choices,
                     const std::string& fallback) const;
  // An array of numbers; `size` 0 accepts any length.
  std::vector<double> numbers(const std::string& key, std::size_t size = 0, Range range = {}) const;
  std::optional<std::vector<double>> numbers_if(const std::string& key, std::size_t size = 0,
                                                Range range = {}) const;

  Section section(const std::string& key) const;  // required sub-table
  std::optional<Section> section_if(const std::string& key) const;
  // An array of tables ([[key]]); empty when absent.
  std::vector<Section> sections(const std::string& key) const;

  // "file:line:col" of a key (or of this table when key is empty).
  std::string where(const std::string& key = "") const;
  std::string path(const std::string& key = "") const;  // dotted name, e.g. "bodies.float.pto.C"
  // Throws InputError located at `key` (or at this table).
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;

 private:
  friend class Dictionary;
  Section(std::shared_ptr<Dictionary> owner, const toml::table* table, std::string path)
      : owner_(std::move(owner)), table_(table), path_(std::move(path)) {}
  const toml::node* node(const std::string& key) const;  // marks used; nullptr if absent
  const toml::node* required(const std::string& key) const;
  double check(const std::string& key, double v, Range range) const;

  std::shared_ptr<Dictionary> owner_;
  const toml::table* table_;
  std::string path_;
};

// One edit of a TOML table, the key syntax of `wec run --set`, a calibration plan's `set`, a
// spot-check's scene edits and the `# --set` comments of a stored scene (one implementation):
//   domain.dp=0.1               a key of a table
//   bodies.float.pto.C=2e4      `bodies` is an array of tables: the element whose name = "float",
//   probes.3.position=[0.5]     or, when no element has that name and the part is a number, the
//                               element at that index (unnamed [[probes]], [[fluid.blocks]]);
//                               a name wins over an index (an element named "0")
//   probes+={kind = "energy"}   KEY+=VALUE appends VALUE to the array KEY
// VALUE is TOML; a bare word is a string. A missing table on the way is an error (refuse: `wec
// run --set`, so that a typo fails) or made (create: scene edits, which the scene reader then
// checks). Throws InputError starting with `origin`; `file` names the input in messages.
enum class MissingTables { refuse, create };
void apply_edit(toml::table& root, const std::string& assignment, MissingTables missing,
                const std::string& origin, const std::string& file);

// The value KEY names in `root`, in apply_edit's key syntax (the same walk: a table's key, an
// array of tables' element by name or index); throws InputError starting with `origin` when a
// part does not exist (`file` names the input).
const toml::node& find_key(const toml::table& root, const std::string& key,
                           const std::string& origin, const std::string& file);

// A text as Dictionary::text() stores it (run.h5 `scene`), split back into the input's own text
// and the `--set` edits appended to it: the trailing "# --set KEY=VALUE" lines, in order.
struct StoredText {
  std::string text;
  std::vector<std::string> edits;
};
StoredText split_stored_text(const std::string& stored);

class Dictionary : public std::enable_shared_from_this<Dictionary> {
 public:
  static std::shared_ptr<Dictionary> from_file(const std::string& file);
  static std::shared_ptr<Dictionary> from_string(const std::string& text, const std::string& name);
  // The input a stored text (text()) was made from: its own text with its `--set` edits applied
  // again, so that text() gives the stored text back.
  static std::shared_ptr<Dictionary> from_stored_text(const std::string& stored,
                                                      const std::string& name);

  // `--set a.b.c=VALUE` (apply_edit above): the key must name an existing value or a new key
  // inside an existing table; the assignment is one line (text() keeps it as one comment line).
  void set(const std::string& assignment);

  Section root();
  // Throws InputError naming the first key (in file order) that nothing read.
  void check_all_used() const;
  // The input text, with the --set overrides appended as comments, for provenance.
  std::string text() const;
  const std::string& name() const { return name_; }

 private:
  friend class Section;
  Dictionary() = default;
  std::string location(const toml::node* n) const;
  void mark(const toml::node* n) { used_.push_back(n); }
  bool used(const toml::node* n) const;

  std::string name_;
  std::string text_;
  std::vector<std::string> overrides_;
  toml::table root_;
  std::vector<const toml::node*> used_;
};

}  // namespace wec::input
