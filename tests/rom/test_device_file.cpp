// The device file: a good one reads back what was written; bad ones get one clear line that
// names the key.
#include <gtest/gtest.h>

#include <string>

#include "rom/device_file.hpp"
#include "tests/rom/synthetic_device.hpp"

namespace wec::rom {
namespace {

using testing::replace_line;
using testing::synthetic_device_toml;

Device read(const std::string& text) {
  auto dict = input::Dictionary::from_string(text, "device.toml");
  return read_device(*dict);
}

// The error message for `text`, or "" when it reads.
std::string error_of(const std::string& text) {
  try {
    read(text);
  } catch (const input::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(DeviceFile, ReadsWhatWasWritten) {
  const Device ref = testing::synthetic_device();
  const Device d = read(synthetic_device_toml());
  EXPECT_EQ(d.hydro.omega.size(), ref.hydro.omega.size());
  EXPECT_NEAR(d.hydro.radiation_damping[7], ref.hydro.radiation_damping[7], 1e-6);
  EXPECT_NEAR(d.geometry.mass, 220.0, 1e-9);
  EXPECT_EQ(d.pto.kind, PtoKind::Linear);
  EXPECT_FALSE(d.pto.end_stops.has_value());
  EXPECT_EQ(d.fidelity, "nonlinear-hydrostatics");
  EXPECT_EQ(d.provenance.at("generated_by"), "tests/rom/synthetic_device.hpp");
}

TEST(DeviceFile, OptionalKeys) {
  std::string t = synthetic_device_toml();
  t = replace_line(t, "kind", "kind = \"rotary\"\nend_stops = [-0.3, 0.4]");
  t += "\n[model]\nfidelity = \"+radiation-memory\"\n";
  EXPECT_EQ(read(t).hydro.added_stiffness, 0.0);  // absent: no stiffness beyond the geometry's
  t = replace_line(t, "quadratic_damping", "quadratic_damping = 0.0\nadded_stiffness = -1234.5");
  const Device d = read(t);
  EXPECT_DOUBLE_EQ(d.hydro.added_stiffness, -1234.5);
  EXPECT_EQ(d.pto.kind, PtoKind::Rotary);
  ASSERT_TRUE(d.pto.end_stops.has_value());
  EXPECT_DOUBLE_EQ((*d.pto.end_stops)[1], 0.4);
  EXPECT_EQ(d.fidelity, "nonlinear-hydrostatics+radiation-memory");
}

TEST(DeviceFile, BadInputNamesTheKey) {
  const std::string good = synthetic_device_toml();
  struct Bad {
    std::string key, line, expect;
  };
  const std::vector<Bad> cases = {
      {"mass", "", "device.mass"},                                  // missing
      {"mass", "mass = -220.0", "device.mass"},                     // negative
      {"inertia_cog", "inertia_cog = 0.0", "device.inertia_cog"},   // not positive
      {"omega", "omega = [1.0, 3.0, 2.0]", "hydrodynamics.omega"},  // not increasing
      {"radiation_damping", "radiation_damping = [1.0, 2.0]", "hydrodynamics.radiation_damping"},
      {"depth", "depth = -3.0", "water.depth"},
      {"kind", "kind = \"hydraulic\"", "pto.kind"},
      {"stiffness", "stiffness = 0.0\nend_stops = [0.4, -0.3]", "pto.end_stops"},
      {"quadratic_damping", "quadratic_damping = -1.0", "hydrodynamics.quadratic_damping"},
      {"gravity", "gravity = 9.81\nsalinity = 35.0", "water.salinity"},  // unknown key
  };
  for (const auto& c : cases) {
    std::string t = replace_line(good, c.key, c.line);
    if (c.key == "omega") {  // a short table needs short companions
      t = replace_line(t, "added_inertia", "added_inertia = [1.0, 1.0, 1.0]");
      t = replace_line(t, "radiation_damping", "radiation_damping = [1.0, 1.0, 1.0]");
      t = replace_line(t, "excitation_amplitude", "excitation_amplitude = [1.0, 1.0, 1.0]");
      t = replace_line(t, "excitation_phase", "excitation_phase = [0.0, 0.0, 0.0]");
    }
    ASSERT_NE(t, good) << c.key;
    const std::string e = error_of(t);
    EXPECT_NE(e.find(c.expect), std::string::npos) << c.key << ": got '" << e << "'";
    EXPECT_EQ(e.find('\n'), std::string::npos) << "one line: " << e;
  }
}

TEST(DeviceFile, BadFidelityNamesTheKey) {
  const std::string e = error_of(synthetic_device_toml() + "\n[model]\nfidelity = \"cfd\"\n");
  EXPECT_NE(e.find("model.fidelity"), std::string::npos) << e;
}

TEST(DeviceFile, FroudeScaling) {
  Device d = testing::synthetic_device();
  d.hydro.added_stiffness = 7000.0;
  const Device s = d.scaled(5.0);
  EXPECT_NEAR(s.hydro.added_stiffness / d.hydro.added_stiffness, 625.0, 1e-9);  // a moment / rad
  EXPECT_NEAR(s.water.depth, 15.0, 1e-12);
  EXPECT_NEAR(s.geometry.mass / d.geometry.mass, 125.0, 1e-9);
  EXPECT_NEAR(s.hydro.omega[3] / d.hydro.omega[3], 1 / std::sqrt(5.0), 1e-12);
  EXPECT_NEAR(s.hydro.radiation_damping[3] / d.hydro.radiation_damping[3], std::pow(5.0, 4.5),
              1e-6);
  EXPECT_NEAR(s.diameter(), 5.0, 1e-12);
}

}  // namespace
}  // namespace wec::rom
