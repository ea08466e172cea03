#include "common/input/parameter_dictionary.hpp"

#include <gtest/gtest.h>

using wec::input::Dictionary;
using wec::input::InputError;
using wec::input::Range;

namespace {
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(ParameterDictionary, ReadsTypedValuesAndDefaults) {
  auto d = Dictionary::from_string("[a]\nx = 2\ny = 0.5\nname = \"w\"\nv = [1, 2.5]\n", "t.toml");
  auto a = d->root().section("a");
  EXPECT_EQ(a.number("x"), 2.0);
  EXPECT_EQ(a.number("y", Range::positive()), 0.5);
  EXPECT_EQ(a.number("z", 7.0), 7.0);
  EXPECT_EQ(a.string("name"), "w");
  EXPECT_EQ(a.numbers("v", 2), (std::vector<double>{1.0, 2.5}));
  EXPECT_NO_THROW(d->check_all_used());
}

TEST(ParameterDictionary, UnknownKeyNamesFileLineColumn) {
  auto d = Dictionary::from_string("[a]\nx = 2\ntypo = 3\n", "t.toml");
  d->root().section("a").number("x");
  EXPECT_EQ(error_of([&] { d->check_all_used(); }),
            "t.toml:3:1: key 'a.typo': unknown key (not used by this input)");
}

TEST(ParameterDictionary, WrongTypeMissingAndRange) {
  auto d = Dictionary::from_string("[a]\nx = \"two\"\ndp = -1.0\n", "t.toml");
  auto a = d->root().section("a");
  EXPECT_NE(error_of([&] { a.number("x"); }).find("t.toml:2:5: key 'a.x': expected a number"),
            std::string::npos);
  EXPECT_NE(error_of([&] { a.number("missing"); }).find("key 'a.missing': missing required key"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              a.number("dp", Range::positive());
            }).find("outside the allowed range (0, inf)"),
            std::string::npos);
}

TEST(ParameterDictionary, SetOverridesAndRecordsProvenance) {
  auto d = Dictionary::from_string("[bodies.float.pto]\nC = 1.0\n", "t.toml");
  d->set("bodies.float.pto.C=2e4");
  EXPECT_EQ(d->root().section("bodies").section("float").section("pto").number("C"), 2e4);
  EXPECT_NE(d->text().find("# --set bodies.float.pto.C=2e4"), std::string::npos);
  EXPECT_THROW(d->set("nothere.C=1"), InputError);
}

TEST(ParameterDictionary, SetAddressesArrayOfTablesElementsByName) {
  auto d = Dictionary::from_string(
      "[[bodies]]\nname = \"paddle\"\n[[bodies]]\nname = \"float\"\n[bodies.pto]\nC = 1.0\n",
      "t.toml");
  d->set("bodies.float.pto.C=2e4");
  d->set("bodies.paddle.mass=3.5");
  const auto bodies = d->root().sections("bodies");
  ASSERT_EQ(bodies.size(), 2u);
  EXPECT_EQ(bodies[1].section("pto").number("C"), 2e4);
  EXPECT_EQ(bodies[0].number("mass"), 3.5);
  EXPECT_NE(error_of([&] {
              d->set("bodies.wedge.mass=1");
            }).find("[[bodies]] has no element named 'wedge'"),
            std::string::npos);
  EXPECT_THROW(d->set("bodies.float=1"), InputError);
}

// Unnamed elements ([[fluid.blocks]]) by their index, as a calibration plan's `set` allows.
TEST(ParameterDictionary, SetAddressesUnnamedElementsByIndex) {
  auto d = Dictionary::from_string(
      "[[fluid.blocks]]\nlower = [0.0, 0.0]\n[[fluid.blocks]]\nlower = [1.0, 1.0]\n", "t.toml");
  d->set("fluid.blocks.1.lower=[2.0, 3.0]");
  const auto blocks = d->root().section("fluid").sections("blocks");
  ASSERT_EQ(blocks.size(), 2u);
  EXPECT_EQ(blocks[1].numbers("lower"), (std::vector<double>{2.0, 3.0}));
  EXPECT_EQ(blocks[0].numbers("lower"), (std::vector<double>{0.0, 0.0}));
  EXPECT_NE(error_of([&] {
              d->set("fluid.blocks.2.lower=[0.0, 0.0]");
            }).find("no table at index 2 (it has 2 elements)"),
            std::string::npos);
  // a name wins over an index: an element named "0" is the one addressed
  auto named =
      Dictionary::from_string("[[bodies]]\nname = \"a\"\n[[bodies]]\nname = \"0\"\n", "t.toml");
  named->set("bodies.0.mass=7");
  EXPECT_EQ(named->root().sections("bodies")[1].number("mass"), 7.0);
}

TEST(ParameterDictionary, ChoiceAndArrayOfTables) {
  auto d = Dictionary::from_string("[[g]]\nx = 1\n[[g]]\nx = 2\n[e]\nm = \"b\"\n", "t.toml");
  auto r = d->root();
  auto gs = r.sections("g");
  ASSERT_EQ(gs.size(), 2u);
  EXPECT_EQ(gs[1].number("x"), 2.0);
  EXPECT_NE(error_of([&] {
              r.section("e").choice("m", {"a", "c"}, "a");
            }).find("'b' is not one of 'a', 'c'"),
            std::string::npos);
}

// Unnamed [[probes]] (an energy or density probe has no name) by index, appends, and an index
// too large for any integer is an InputError like any other (it was std::out_of_range).
TEST(ParameterDictionary, SetReachesUnnamedProbesAndAppends) {
  auto d = Dictionary::from_string(
      "[[probes]]\nkind = \"energy\"\n[[probes]]\nkind = \"pressure\"\nname = \"p\"\n"
      "position = [0.1, 0.2]\n",
      "t.toml");
  d->set("probes.0.prefix=\"tank_\"");
  d->set("probes.1.position=[0.3, 0.4]");
  d->set("probes+={kind = \"density\"}");
  const auto probes = d->root().sections("probes");
  ASSERT_EQ(probes.size(), 3u);
  EXPECT_EQ(probes[0].string("prefix"), "tank_");
  EXPECT_EQ(probes[1].numbers("position"), (std::vector<double>{0.3, 0.4}));
  EXPECT_EQ(probes[2].string("kind"), "density");
  EXPECT_NE(error_of([&] {
              d->set("probes.99999999999999999999999.prefix=1");
            }).find("no table at index 99999999999999999999999"),
            std::string::npos);
  EXPECT_NE(error_of([&] { d->set("probes.p=1"); }).find("'probes' is an array"),
            std::string::npos);
  EXPECT_NE(error_of([&] { d->set("probes.kind+=1"); }).find("is an array"), std::string::npos);
}

// A stored text (run.h5 `scene`) gives back the input and the edits it was made with, so a run
// made with --set can be rebuilt (wec run --resume) without them being given again.
TEST(ParameterDictionary, StoredTextGivesBackTheInputAndItsEdits) {
  // the file's own comments, a "# --set" one among them, stay part of its text
  const std::string file =
      "# --set in the file is only a comment\n[domain]\ndp = 0.1\n[[probes]]\nkind = "
      "\"energy\"\n# --set at the end of the file, then a newline\n";
  auto d = Dictionary::from_string(file, "s.toml");
  d->set("domain.dp=0.05");
  d->set("probes.0.prefix=\"tank_\"");
  const std::string stored = d->text();
  const auto split = wec::input::split_stored_text(stored);
  EXPECT_EQ(split.text, file);
  EXPECT_EQ(split.edits, (std::vector<std::string>{"domain.dp=0.05", "probes.0.prefix=\"tank_\""}));
  // rebuilt: the same values and the same stored text
  auto again = Dictionary::from_stored_text(stored, "s.toml");
  EXPECT_EQ(again->root().section("domain").number("dp"), 0.05);
  EXPECT_EQ(again->root().sections("probes")[0].string("prefix"), "tank_");
  EXPECT_EQ(again->text(), stored);
  // a text without edits is its own text
  EXPECT_TRUE(wec::input::split_stored_text(file).edits.empty());
  EXPECT_EQ(Dictionary::from_stored_text(file, "s.toml")->text(), file);
  // an edit of two lines could not be read back: refused
  EXPECT_NE(error_of([&] { d->set("domain.dp=0.1\n[x]"); }).find("an edit is one line"),
            std::string::npos);
}

// find_key reads a value by the edits' key syntax (the same walk as apply_edit): a table's key,
// an element of an array of tables by name or index; a missing part is an InputError naming it.
TEST(ParameterDictionary, FindKeyReadsWhatAnEditWouldWrite) {
  toml::table root = toml::parse(
      "[domain]\ndp = 0.1\n[[bodies]]\nname = \"float\"\n[bodies.prescribed]\nperiod = 2.0\n"
      "[[probes]]\nkind = \"energy\"\n");
  wec::input::apply_edit(root, "bodies.float.prescribed.period=1.25",
                         wec::input::MissingTables::refuse, "edit", "t.toml");
  auto key = [&](const std::string& k) -> const toml::node& {
    return wec::input::find_key(root, k, "--key " + k, "t.toml");
  };
  EXPECT_EQ(key("bodies.float.prescribed.period").value_or(0.0), 1.25);
  EXPECT_EQ(key("bodies.0.prescribed.period").value_or(0.0), 1.25);
  EXPECT_EQ(key("domain.dp").value_or(0.0), 0.1);
  EXPECT_EQ(key("probes.0.kind").value_or(std::string()), "energy");
  EXPECT_TRUE(key("domain").is_table());
  EXPECT_TRUE(key("probes").is_array());
  EXPECT_NE(error_of([&] { key("domain.h"); }).find("--key domain.h: there is no key 'domain.h'"),
            std::string::npos);
  EXPECT_NE(error_of([&] { key("bodies.wedge.mass"); }).find("no element named 'wedge'"),
            std::string::npos);
  EXPECT_NE(error_of([&] { key("time.end"); }).find("there is no table 'time' in t.toml"),
            std::string::npos);
  // a read makes nothing
  EXPECT_FALSE(root.contains("time"));
}
