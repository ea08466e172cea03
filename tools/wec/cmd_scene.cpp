// `wec scene show SOURCE [--set KEY=VALUE]... [--key KEY] [--json]`: a scene as its edits leave
// it, for tools that read scene values (tools/plot_validation.py) without a second
// implementation of the edit syntax. SOURCE is a scene file, or a run (its folder or its run.h5):
// the scene the run ran, the text it stored with its `# --set` edits applied (the same code as
// the calibration's calibration::scene_of_run). `--set` edits it further, as `wec run --set`
// would; `--key` prints one value (the edits' key syntax: bodies.float.prescribed.period).
// Values are as written (the scene reader's defaults for keys left out are not filled in).
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "calibration/scene_edit.hpp"
#include "common/input/parameter_dictionary.hpp"
#include "sph/io/run_writer.hpp"
#include "tools/wec/commands.hpp"

namespace wec::cli {

namespace {

namespace fs = std::filesystem;

struct SceneShowOptions {
  std::string source, key;
  std::vector<std::string> sets;
  bool json = false;
};

// The scene SOURCE names, its edits applied.
toml::table resolved_scene(const SceneShowOptions& o) {
  toml::table scene;
  const bool is_run = fs::is_directory(o.source) || fs::path(o.source).extension() == ".h5";
  if (is_run) {
    const fs::path dir =
        fs::is_directory(o.source) ? fs::path(o.source) : fs::path(o.source).parent_path();
    if (!fs::is_regular_file(dir / "run.h5"))
      throw input::InputError(fmt::format(
          "{}: no run.h5 there (give a scene file, or a run: its folder or its run.h5)", o.source));
    scene = calibration::scene_of_run(sph::io::stored_scene_text(dir.string()));
  } else {
    std::ifstream in(o.source);
    if (!in) throw input::InputError(fmt::format("{}: cannot open scene file", o.source));
    std::stringstream text;
    text << in.rdbuf();
    try {
      scene = toml::parse(text.str(), o.source);
    } catch (const toml::parse_error& e) {
      throw input::InputError(fmt::format("{}:{}:{}: {}", o.source, e.source().begin.line,
                                          e.source().begin.column, e.description()));
    }
  }
  for (const auto& e : o.sets)
    input::apply_edit(scene, e, input::MissingTables::refuse, "--set " + e.substr(0, e.find('=')),
                      o.source);
  return scene;
}

void show(const SceneShowOptions& o) {
  const toml::table scene = resolved_scene(o);
  const toml::node& node =
      o.key.empty() ? scene : input::find_key(scene, o.key, "--key " + o.key, o.source);
  if (o.json)
    std::cout << toml::json_formatter(node) << "\n";
  else
    std::cout << toml::toml_formatter(node) << "\n";
}

}  // namespace

void register_scene_commands(CLI::App& app) {
  CLI::App* scene = app.add_subcommand("scene", "Scene files and the scenes of runs");
  scene->require_subcommand(1);
  auto o = std::make_shared<SceneShowOptions>();
  CLI::App* c = scene->add_subcommand(
      "show",
      "Print a scene (or one value of it) with its edits applied: a scene file, or the "
      "scene a run ran with its --set edits");
  c->add_option("source", o->source, "scene file, or a run (folder or its run.h5)")
      ->required()
      ->check(CLI::ExistingPath);
  c->add_option("--set", o->sets, "edit the scene first, KEY=VALUE (as wec run --set)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  c->add_option("--key", o->key,
                "print only this value, e.g. bodies.float.prescribed.period ([[bodies]] by name, "
                "unnamed elements by index: probes.0.kind)");
  c->add_flag("--json", o->json, "print JSON instead of TOML");
  c->callback([o] {
    try {
      show(*o);
    } catch (const input::InputError& e) {
      std::cerr << "wec scene show: " << e.what() << "\n";
      throw CLI::RuntimeError(2);
    } catch (const std::exception& e) {
      std::cerr << "wec scene show: " << e.what() << "\n";
      throw CLI::RuntimeError(1);
    }
  });
}

}  // namespace wec::cli
