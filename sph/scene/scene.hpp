#pragma once
// A scene file (TOML, docs/SCENES.md) turned into a ready-to-run simulation, its probes and its
// output schedule. Every key is read through wec::input, so any bad input stops here, with
// file:line:col and the key, before a particle is made.
#include <memory>
#include <string>
#include <vector>

#include "common/input/parameter_dictionary.hpp"
#include "sph/core/simulation.hpp"
#include "sph/probes/probe.hpp"

namespace wec::sph {

struct Box {
  std::array<double, 3> lower{}, upper{};  // first dim components used
};

struct OutputSettings {
  double series_interval = 0.0;      // s of simulated time between probe rows
  double snapshot_interval = 0.0;    // s of simulated time between snapshots; 0: none
  double checkpoint_interval = 0.0;  // s of wall-clock time between checkpoints; 0: at the end only
};

struct Scene {
  std::string file;  // scene file name, for messages
  std::string text;  // scene text with --set overrides, for provenance
  int dim = 2;
  Box tank;  // interior of the tank
  std::unique_ptr<Simulation> simulation;
  ProbeSet probes;
  OutputSettings output;
  double end_time = 0.0;  // s
};

// Reads and validates the whole scene; throws input::InputError on any bad input.
Scene build_scene(input::Dictionary& dictionary);
// from_file, each float's device file written in (with_device_files_inline: Scene::text holds
// the device's numbers), `--set` overrides, build_scene.
Scene load_scene(const std::string& file, const std::vector<std::string>& overrides = {});
// The scene a run was made from, from the text it stored (Scene::text, run.h5 `scene`): the
// file's text with its `--set` edits applied again (input::Dictionary::from_stored_text);
// `file` names it in messages. Its text is the stored text.
Scene load_stored_scene(const std::string& stored_text, const std::string& file);

}  // namespace wec::sph
