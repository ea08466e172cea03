// wec: the wecsph command line. Subcommands live in cmd_*.cpp, one file per family.
#include <cstdio>

#include <CLI/CLI.hpp>

#include "sph/version.hpp"
#include "tools/wec/commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"wecsph: SPH-calibrated power and PTO damping of a pitching point absorber"};
  app.require_subcommand(0, 1);
  app.set_version_flag("--version",
                       "wec " + wec::version() + " (commit " + wec::git_commit() + ")");
  wec::cli::register_sph_commands(app);
  wec::cli::register_rom_commands(app);
  wec::cli::register_calibration_commands(app);
  wec::cli::register_spotcheck_commands(app);
  wec::cli::register_study_commands(app);
  wec::cli::register_scene_commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);  // usage errors exit 106/109...; input errors inside commands exit 2
  }
  if (app.get_subcommands().empty()) {
    std::fputs(app.help().c_str(), stdout);
    return 0;
  }
  return 0;
}
