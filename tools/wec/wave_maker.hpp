#pragma once
// The wave maker of a scene, for the commands that set a scene's wave (spotcheck, study): a
// relaxation zone ([effects.wave_relaxation_zone]) when the scene has one, else the piston paddle
// body named `paddle`.
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <toml++/toml.h>

namespace wec::cli {

inline const toml::table* relaxation_zone(const toml::table& scene) {
  return scene["effects"]["wave_relaxation_zone"].as_table();
}

// Scene edits that make the wave maker produce H, T.
inline std::vector<std::string> wave_maker_edits(const toml::table& scene,
                                                 const std::string& paddle, double H, double T) {
  const std::string maker = relaxation_zone(scene) ? std::string("effects.wave_relaxation_zone")
                                                   : fmt::format("bodies.{}.prescribed", paddle);
  return {fmt::format("{}.H={:g}", maker, H), fmt::format("{}.T={:g}", maker, T)};
}

// The wave the wave maker is asked for, {H, T}, read from the same keys wave_maker_edits sets;
// {0, 0} when the scene has no such wave maker.
inline std::pair<double, double> wave_maker_wave(const toml::table& scene,
                                                 const std::string& paddle) {
  const toml::table* maker = relaxation_zone(scene);
  if (const auto* bodies = scene["bodies"].as_array(); !maker && bodies)
    for (const auto& b : *bodies)
      if (const auto* t = b.as_table(); t && (*t)["name"].value_or(std::string()) == paddle)
        maker = (*t)["prescribed"].as_table();
  if (!maker) return {0.0, 0.0};
  return {(*maker)["H"].value_or(0.0), (*maker)["T"].value_or(0.0)};
}

}  // namespace wec::cli
