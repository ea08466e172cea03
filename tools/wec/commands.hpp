#pragma once
// Each command family registers its CLI11 subcommands here; main() wires them.
#include <CLI/CLI.hpp>

namespace wec::cli {
void register_sph_commands(CLI::App& app);          // run (cmd_run.cpp)
void register_rom_commands(CLI::App& app);          // optimise, sweep, power-matrix (cmd_rom.cpp)
void register_calibration_commands(CLI::App& app);  // calibrate (cmd_calibrate.cpp)
void register_spotcheck_commands(CLI::App& app);    // spotcheck (cmd_spotcheck.cpp)
void register_study_commands(CLI::App& app);        // study accuracy (cmd_study.cpp)
void register_scene_commands(CLI::App& app);        // scene show (cmd_scene.cpp)
}  // namespace wec::cli

// Convention for command callbacks: bad input -> print the InputError's one line to stderr and
// `throw CLI::RuntimeError(2)`; other failures -> message and `throw CLI::RuntimeError(1)`.
