// The scene's float is its device (sph/scene/float_device.hpp): the shipped float scenes build the
// hull, hinge, mass, CoG, inertia and PTO ends of the device file they name, both spellings of
// the device (a file, the table written in) build the same particles, and a body key that would
// repeat a device number is refused at its FILE:LINE:COL.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>

#include "common/geometry/device_geometry.hpp"
#include "common/input/parameter_dictionary.hpp"
#include "sph/bodies/hinge_motion.hpp"
#include "sph/bodies/prescribed_motion.hpp"
#include "sph/bodies/rigid_body_motion.hpp"
#include "sph/geometry/shapes_from_scene.hpp"
#include "sph/scene/float_device.hpp"
#include "sph/scene/scene.hpp"
#include "tests/sph/scene_run.hpp"

using namespace wec::sph;
namespace st = wec::sph::scenetest;
using wec::geometry::DeviceGeometry;
using wec::input::Dictionary;
using wec::input::InputError;

namespace {

DeviceGeometry device_file(const std::string& name) {
  return DeviceGeometry::from_section(
      Dictionary::from_file(st::case_file(name))->root().section("device"));
}

const RigidMotion& float_motion(const Scene& s) {
  for (const auto& b : s.simulation->bodies())
    if (b.name == "float") return dynamic_cast<const RigidBodyMotion&>(*b.motion).motion();
  throw std::runtime_error("no body 'float'");
}

// The refusal of `text` (named as the case file `name`), or "" when it builds.
std::string refusal(const std::string& text, const std::string& name = "wavestar_decay_2d.toml") {
  try {
    auto d = Dictionary::from_string(text, st::case_file(name));
    d->set("domain.dp=0.25");
    build_scene(*d);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// `text` with `line` inserted after the first line that starts with `after`; `at` gets the new
// line's number.
std::string inserted(std::string text, const std::string& after, const std::string& line, int& at) {
  const auto p = text.find("\n" + after);
  EXPECT_NE(p, std::string::npos) << after;
  const auto eol = text.find('\n', p + 1);
  at = 2;
  for (std::size_t i = 0; i < eol; ++i) at += text[i] == '\n';
  return text.insert(eol + 1, line + "\n");
}

}  // namespace

TEST(FloatDevice, TheSphFloatIsTheDeviceFileFloat) {
  for (const auto& [scene, device, dim] :
       {std::tuple{"wavestar_pto_2d.toml", "wavestar_2d.linear-theory.toml", 2},
        std::tuple{"wavestar_forced_3d.toml", "wavestar_1to10.linear-theory.toml", 3}}) {
    SCOPED_TRACE(scene);
    const DeviceGeometry dev = device_file(device);
    const Scene s = load_scene(st::case_file(scene), {"domain.dp=0.25"});
    const RigidMotion& m = float_motion(s);
    // mass, CoG and inertia about the hinge (so the hinge too): the device's
    EXPECT_LT((m.kinematics().cog - dev.cog).norm(), 1e-12);  // (turned by theta = 0)
    if (const auto* h = dynamic_cast<const HingeMotion*>(&m)) {
      EXPECT_NEAR(h->inertia_about_axis(), dev.inertia_about_hinge(),
                  1e-12 * dev.inertia_about_hinge());
      const double lever = dev.cog.x() - dev.hinge.x();
      EXPECT_NEAR(h->gravity_moment(0.0), -dev.mass * 9.81 * lever, 1e-9 * dev.mass * 9.81 * lever);
      EXPECT_NEAR(h->pto().length(0.0), dev.pto_length(0.0), 1e-12);  // the device's PTO ends
    } else {
      const auto& p = dynamic_cast<const PrescribedMotion&>(m);  // a rotation about the hinge
      EXPECT_NEAR(p.inertia_about_axis(), dev.inertia_about_hinge(),
                  1e-12 * dev.inertia_about_hinge());
    }
    // the hull: the device's solid (its draught, and its volume on a grid)
    auto d = Dictionary::from_file(st::case_file(scene));
    const auto body = d->root().sections("bodies").back();
    const auto shape = build_scene_shape("float", body, dim);
    const Eigen::Vector3d keel(dev.sphere_centre.x(), dev.sphere_centre.y(), -dev.draught());
    EXPECT_NEAR(shape->sdf(keel), 0.0, 1e-12);  // the hull's lowest point at the draught
    EXPECT_LT(shape->sdf(keel + Eigen::Vector3d(0, 0, 1e-6)), 0.0);
    const double top = dev.sphere_centre.z() + dev.cylinder_height, R = dev.radius;
    const int n = dim == 2 ? 400 : 80;
    const double hx = 2.4 * R / n, hz = (top + 0.1 - (dev.sphere_centre.z() - 1.2 * R)) / n;
    double volume = 0.0;
    int disagree = 0;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < (dim == 2 ? 1 : n); ++j)
        for (int k = 0; k < n; ++k) {
          const Eigen::Vector3d x(dev.sphere_centre.x() - 1.2 * R + (i + 0.5) * hx,
                                  dim == 2 ? 0.0 : -1.2 * R + (j + 0.5) * hx,
                                  dev.sphere_centre.z() - 1.2 * R + (k + 0.5) * hz);
          if (x.z() > top) continue;  // the arm's side of the top
          const bool in = shape->sdf(x) < 0.0;
          disagree += in != dev.float_contains(x, 0.0);
          if (in) volume += hx * hz * (dim == 2 ? 1.0 : hx);
        }
    EXPECT_EQ(disagree, 0);
    EXPECT_NEAR(volume, dev.float_volume(), 0.01 * dev.float_volume());
  }
}

TEST(FloatDevice, TheDeviceFileAndItsTableWrittenInBuildTheSameParticles) {
  for (const char* scene : {"wavestar_decay_2d.toml", "wavestar_fixed_relax_3d.toml"}) {
    SCOPED_TRACE(scene);
    const std::string file = st::case_file(scene);
    const std::string text = st::read_text(file);
    const std::string inline_text = with_device_files_inline(text, file);
    ASSERT_NE(inline_text, text);
    EXPECT_EQ(inline_text.find("device = \"wavestar"), std::string::npos);
    // every line but the device's is the file's (the reader's locations stay)
    auto lines = [](const std::string& t) { return std::count(t.begin(), t.end(), '\n'); };
    EXPECT_EQ(lines(inline_text), lines(text));
    auto build = [&](const std::string& t) {
      auto d = Dictionary::from_string(t, file);
      d->set("domain.dp=0.25");
      return build_scene(*d);
    };
    const Scene a = build(text), b = build(inline_text);
    EXPECT_EQ(a.simulation->particles().position, b.simulation->particles().position);
    EXPECT_EQ(float_motion(a).kinematics().cog, float_motion(b).kinematics().cog);
    // wec run stores the text with the device written in
    EXPECT_EQ(load_scene(file).text, inline_text);
  }
}

TEST(FloatDevice, SetReachesTheDeviceNumbersWrittenIn) {
  const DeviceGeometry dev = device_file("wavestar_2d.linear-theory.toml");
  const Scene s = load_scene(st::case_file("wavestar_still_2d.toml"),
                             {"domain.dp=0.25", "bodies.float.device.mass=300.0"});
  const auto& h = dynamic_cast<const HingeMotion&>(float_motion(s));
  const double r2 = (dev.cog - dev.hinge).squaredNorm();
  EXPECT_NEAR(h.inertia_about_axis(), dev.inertia_cog + 300.0 * r2, 1e-9);
  // the body key the device owns is refused, with where to give it
  try {
    load_scene(st::case_file("wavestar_still_2d.toml"), {"bodies.float.mass=300.0"});
    ADD_FAILURE() << "accepted bodies.float.mass";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bodies.float.device.mass"), std::string::npos)
        << e.what();
  }
}

TEST(FloatDevice, AKeyThatRepeatsADeviceNumberIsRefusedAtItsLocation) {
  const std::string file = st::case_file("wavestar_decay_2d.toml");
  const std::string text = st::read_text(file);
  ASSERT_EQ(refusal(text), "");
  int line = 0;
  for (const auto& [after, key, value] :
       {std::tuple{"device = ", "mass", "mass = 334.8606793"},
        std::tuple{"device = ", "sphere_centre", "sphere_centre = [5.0, 0.1]"},
        std::tuple{"device = ", "arm_hinge", "arm_hinge = [3.402, 1.694]"},
        std::tuple{"theta0 = ", "hinge.point", "point = [3.402, 1.694]"}}) {
    SCOPED_TRACE(key);
    const std::string why = refusal(inserted(text, after, value, line));
    EXPECT_EQ(why.rfind(file + ":" + std::to_string(line) + ":", 0), 0u) << why;
    EXPECT_NE(why.find(": key 'bodies[0]." + std::string(key) + "'"), std::string::npos) << why;
  }
  // the old spelling without a device: refused with the device's name for it
  std::string old = text;
  old.replace(old.find("device = "), 9, "arm_hinge = [3.402, 1.694]\n# device = ");
  EXPECT_NE(refusal(old).find("where this number is 'hinge'"), std::string::npos) << refusal(old);
  // a float without a device; a device file that is not there; a 3D device in a 2D scene
  std::string none = text;
  none.replace(none.find("device = "), 9, "# device = ");
  EXPECT_NE(refusal(none).find("key 'bodies[0].device': a float needs its device"),
            std::string::npos)
      << refusal(none);
  const std::size_t name_at = text.find("device = \"") + 10;  // the device file's name
  std::string missing = text;
  missing.replace(name_at, 30, "no_such_device.toml");
  EXPECT_NE(refusal(missing).find("cannot open the device file"), std::string::npos);
  std::string three = text;
  three.replace(name_at, 30, "wavestar_1to10.linear-theory.toml");
  EXPECT_NE(refusal(three).find("a 2D scene needs a 2D device"), std::string::npos);
  // a bad number in the device file is located there
  std::string bad_table = with_device_files_inline(text, file);
  bad_table.replace(bad_table.find("radius = 0.5", bad_table.find("device = {")), 12,
                    "radius = -0.5");
  EXPECT_NE(refusal(bad_table).find("key 'bodies[0].device.radius'"), std::string::npos)
      << refusal(bad_table);
}
