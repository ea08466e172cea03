// Scene edits (calibration/scene_edit.hpp): keys of tables, [[bodies]] elements by name and by
// index, appends, and clear errors; plan-side `set` reaches the derived scene file.
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <toml++/toml.h>

#include "calibration/calibration_plan.hpp"
#include "calibration/run_store.hpp"
#include "calibration/scene_edit.hpp"
#include "common/input/parameter_dictionary.hpp"
#include "sph/scene/float_device.hpp"
#include "tests/sph/io/temp_dir.hpp"

using namespace wec::calibration;
using wec::input::InputError;
using wec::sph::io::testing::TempDir;

namespace {

const char* kScene = R"(# a comment
[domain]
dim = 2
dp = 0.05

[[bodies]]
name = "paddle"
[bodies.prescribed]
H = 0.25

[[bodies]]
name = "float"
[bodies.pto]
C = 3.5e4

[[probes]]
kind = "density"
)";

std::string write(const std::string& file, const std::string& text) {
  std::ofstream(file) << text;
  return file;
}

}  // namespace

TEST(SceneEdit, ReachesTablesAndArrayElements) {
  TempDir dir("scene_edit");
  const std::string f = write(dir.file("s.toml"), kScene);
  const std::string text = edited_scene_text(
      f, {"domain.dp=0.1", "bodies.float.pto.C=1234.5", "bodies.0.prescribed.H=0.5",
          "probes+={kind = \"surface_elevation\", name = \"g\", position = [5.0]}", "time.end=3"});
  EXPECT_NE(text.find("#   bodies.float.pto.C=1234.5"), std::string::npos);
  const toml::table t = toml::parse(text);
  EXPECT_DOUBLE_EQ(t["domain"]["dp"].value_or(0.0), 0.1);
  EXPECT_DOUBLE_EQ(t["bodies"][1]["pto"]["C"].value_or(0.0), 1234.5);
  EXPECT_DOUBLE_EQ(t["bodies"][0]["prescribed"]["H"].value_or(0.0), 0.5);
  EXPECT_EQ(t["probes"].as_array()->size(), 2u);
  EXPECT_EQ(t["probes"][1]["name"].value_or(std::string()), "g");
  EXPECT_DOUBLE_EQ(t["time"]["end"].value_or(0.0), 3.0);
  // no edits: the same table
  EXPECT_EQ(toml::parse(edited_scene_text(f, {})), toml::parse(kScene));
}

TEST(SceneEdit, BadEditsAreClearErrors) {
  TempDir dir("scene_edit_bad");
  const std::string f = write(dir.file("s.toml"), kScene);
  auto message = [&](const std::string& e) {
    try {
      edited_scene_text(f, {e});
    } catch (const InputError& err) {
      return std::string(err.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("bodies.wedge.pto.C=1").find("no element named 'wedge' (names: paddle, float)"),
            std::string::npos);
  EXPECT_NE(message("bodies.7.pto.C=1").find("no table at index 7"), std::string::npos);
  EXPECT_NE(message("domain.dp.x=1").find("'domain.dp' is not a table"), std::string::npos);
  EXPECT_NE(message("domain.dp").find("expected KEY=VALUE"), std::string::npos);
  EXPECT_NE(message("domain.dp+=1").find("not an array"), std::string::npos);
  EXPECT_NE(message("bodies.pto=1").find("is an array: name an element"), std::string::npos);
}

TEST(SceneEdit, PlanRunsUseTheDerivedScene) {
  TempDir dir("scene_edit_plan");
  write(dir.file("s.toml"), kScene);
  write(dir.file("dev.toml"), "[device]\n");
  write(dir.file("plan.toml"), R"([calibration]
device = "dev.toml"
device_set = "water.depth=1.5"
output = "out.toml"
runs = "runs"
allow_incomplete = true
[sph]
dp = 0.1
set = "domain.dp=0.1"
[[free_decay]]
name = "d1"
scene = "s.toml"
set = "bodies.float.pto.C=0; time.end=4"
[[forced]]
name = "f1"
scene = "s.toml"
period = 2.0
[[forced]]
name = "f2"
scene = "s.toml"
period = 2.0
[[fixed]]
name = "x1"
scene = "s.toml"
period = 2.0
)");
  const CalibrationPlan plan = read_calibration_plan(dir.file("plan.toml"));
  ASSERT_EQ(plan.scene_edits.size(), 1u);
  ASSERT_EQ(plan.device_edits, std::vector<std::string>{"water.depth=1.5"});
  ASSERT_EQ(plan.runs[0].scene_edits.size(), 2u);
  const std::string derived = run_scene_file(plan, plan.runs[0]);
  EXPECT_EQ(derived, dir.file("runs/scenes/d1.toml"));
  const toml::table t = toml::parse_file(derived);
  EXPECT_DOUBLE_EQ(t["domain"]["dp"].value_or(0.0), 0.1);
  EXPECT_DOUBLE_EQ(t["bodies"][1]["pto"]["C"].value_or(-1.0), 0.0);
  EXPECT_DOUBLE_EQ(t["time"]["end"].value_or(0.0), 4.0);
  // a run with only the plan-wide edit gets its own derived file too
  EXPECT_EQ(run_scene_file(plan, plan.runs[1]), dir.file("runs/scenes/f1.toml"));
  // a bad edit in a plan names the plan's key
  write(dir.file("plan2.toml"), R"([calibration]
device = "dev.toml"
output = "out.toml"
runs = "runs"
allow_incomplete = true
[sph]
dp = 0.1
set = "domain.dp"
[[free_decay]]
name = "d1"
scene = "s.toml"
)");
  try {
    read_calibration_plan(dir.file("plan2.toml"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("plan2.toml:8:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("is not KEY=VALUE"), std::string::npos) << e.what();
  }
}

// The scene a `wec run --set` run ran is its stored text with the listed edits applied: the
// dictionary's own provenance text round-trips to the values the run used.
TEST(SceneEdit, SceneOfARunAppliesItsSetComments) {
  auto d = wec::input::Dictionary::from_string(kScene, "s.toml");
  d->set("bodies.paddle.prescribed.H=0.1");
  d->set("domain.dp=0.2");
  const toml::table t = scene_of_run(d->text());
  EXPECT_DOUBLE_EQ(t["bodies"][0]["prescribed"]["H"].value_or(0.0), 0.1);
  EXPECT_DOUBLE_EQ(t["domain"]["dp"].value_or(0.0), 0.2);
  EXPECT_DOUBLE_EQ(t["bodies"][1]["pto"]["C"].value_or(0.0), 3.5e4);
  // a text without edits is just parsed
  EXPECT_DOUBLE_EQ(scene_of_run(kScene)["domain"]["dp"].value_or(0.0), 0.05);
  EXPECT_THROW(scene_of_run("[domain\n"), InputError);
  EXPECT_THROW(scene_of_run(std::string(kScene) + "\n# --set bodies.wedge.mass=1"), InputError);
}

// Scene edits and `wec run --set` are one engine (input::apply_edit): the same key reaches the
// same element, a name winning over an index, and a stored run's `# --set` comments reach unnamed
// [[probes]] as `wec run --set` did.
TEST(SceneEdit, EditsAndSetPickTheSameElement) {
  TempDir dir("scene_edit_same");
  const std::string text =
      "[[bodies]]\nname = \"a\"\n[[bodies]]\nname = \"0\"\n[[probes]]\n"
      "kind = \"energy\"\n";
  const std::string f = write(dir.file("s.toml"), text);
  const toml::table edited = toml::parse(edited_scene_text(f, {"bodies.0.mass=7"}));
  EXPECT_FALSE(edited["bodies"][0]["mass"]);
  EXPECT_DOUBLE_EQ(edited["bodies"][1]["mass"].value_or(0.0), 7.0);
  auto d = wec::input::Dictionary::from_string(text, "s.toml");
  d->set("bodies.0.mass=7");
  d->set("probes.0.prefix=\"tank_\"");
  EXPECT_EQ(d->root().sections("bodies")[1].number("mass"), 7.0);
  const toml::table run = scene_of_run(d->text());
  EXPECT_DOUBLE_EQ(run["bodies"][1]["mass"].value_or(0.0), 7.0);
  EXPECT_EQ(run["probes"][0]["prefix"].value_or(std::string()), "tank_");
}

// A reused run's scene is compared as a scene reader sees it: layout, comments and the integer
// or float spelling of a number do not matter; values, keys and `--set` comments do.
TEST(SceneEdit, SameSceneComparesNumbersByValue) {
  const std::string file = "[time]\nend = 24.0\n[[bodies]]\nname = \"float\"\nlower = [1.0, -2]\n";
  EXPECT_TRUE(same_scene(file, file));
  EXPECT_TRUE(
      same_scene("# edited\n[time]\nend = 24\n[[bodies]]\nname = 'float'\n"
                 "lower = [1, -2.0]\n",
                 file));
  EXPECT_FALSE(
      same_scene("[time]\nend = 24.5\n[[bodies]]\nname = \"float\"\nlower = [1.0, -2]\n", file));
  EXPECT_FALSE(
      same_scene("[time]\nend = 24.0\n[[bodies]]\nname = \"paddle\"\nlower = [1.0, -2]\n", file));
  EXPECT_FALSE(
      same_scene("[time]\nend = 24.0\n[[bodies]]\nname = \"float\"\nlower = [1.0]\n", file));
  EXPECT_FALSE(
      same_scene("[time]\nend = 24.0\nstart = 0.0\n[[bodies]]\nname = \"float\"\n"
                 "lower = [1.0, -2]\n",
                 file));
  EXPECT_FALSE(
      same_scene("[time]\nend = \"24\"\n[[bodies]]\nname = \"float\"\nlower = [1.0, -2]\n", file));
  EXPECT_FALSE(same_scene(file + "# --set time.end=24\n", file));
}

// Runs made at e81b06c and before spelled the float with body keys (tests/data/scenes_e81b06c/);
// the shipped scenes now name their device file. A calibration still reuses those runs: the
// stored scene and the planned one (the same edits, the float's device written in) compare by
// their values, and a changed number still tells them apart.
TEST(SceneEdit, RunsStoredBeforeDeviceFloatsAreReused) {
  const std::string src = WECSPH_SOURCE_DIR;
  for (const char* scene :
       {"wavestar_forced_3d.toml", "wavestar_pto_2d.toml", "wavestar_decay_2d.toml"}) {
    SCOPED_TRACE(scene);
    const std::string old = src + "/tests/data/scenes_e81b06c/" + scene;
    const std::string now = src + "/cases/" + scene;
    const std::vector<std::string> edits{"domain.dp=0.1", "time.end=7.6"};
    const std::string planned = edited_scene_text(now, edits);
    EXPECT_NE(planned.find("device = {"), std::string::npos);
    EXPECT_TRUE(same_scene(edited_scene_text(old, edits), planned));
    // a run of the file itself (wec run stores the text with the device written in)
    std::ifstream in(now);
    std::stringstream ss;
    ss << in.rdbuf();
    EXPECT_TRUE(
        same_scene(edited_scene_text(old, {}), wec::sph::with_device_files_inline(ss.str(), now)));
    // another number is another scene
    std::vector<std::string> heavier = edits;
    heavier.push_back("bodies.float.mass=221");
    EXPECT_FALSE(same_scene(edited_scene_text(old, heavier), planned));
    std::vector<std::string> other_hinge = edits;
    other_hinge.push_back(std::string(scene).find("3d") != std::string::npos
                              ? "bodies.float.arm_hinge=[3.402, 0.0, 1.7]"
                              : "bodies.float.arm_hinge=[3.402, 1.7]");
    EXPECT_FALSE(same_scene(edited_scene_text(old, other_hinge), planned));
  }
}
