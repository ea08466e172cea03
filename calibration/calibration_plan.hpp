#pragma once
// A calibration plan (PLAN.toml, documented in docs/CALIBRATION.md): which device file to start
// from, where the SPH runs live, the resolution they must have, which run.h5 series hold the angle,
// the moment and the elevation, and the runs themselves (free decays, forced oscillations, fixed
// float in waves, empty tank). Read with the project's dictionary, so an unknown key, a missing
// scene file or an incomplete set of runs is an InputError naming file:line:col and the key.
#include <string>
#include <vector>

#include "common/input/parameter_dictionary.hpp"

namespace wec::calibration {

enum class RunKind { free_decay, forced, fixed, empty_tank };
const char* to_string(RunKind kind);

// Where the quadratic damping B_q of the device file comes from: the free decays (their
// whole-trajectory fit), or the forced oscillations' two or more amplitudes (one B_q pooled over
// every period, a B per period). The second is for floats whose free decay is too heavily damped
// to identify B_q (one swing, then a creep: the 2D section at coarse dp, docs/CALIBRATION.md).
// `none`: B_q = 0, and B(ω) is each period's equivalent linear damping, mean over the amplitudes:
// for a float whose damping grows with amplitude faster than B + B_q θ'|θ'| can follow (the 3D
// float at dp = 0.2 m: B_eq ×2.85 for θa ×2 at T = 1.0 s, so a pooled B_q makes B(ω) < 0).
enum class QuadraticDampingSource { free_decay, forced, none };

// Whether the forced runs' impedance is split into an added stiffness ΔK and I_a(ω): `none`
// takes every in-phase moment as inertia, I_a = −Re(R1/Θ)/ω²; `forced` fits
// −Re(R1/Θ)/ω² = A − ΔK/ω² over all forced runs (one ΔK and, for the split only, one constant
// A) and tabulates I_a = −Re(R1/Θ)/ω² + ΔK/ω². For a particle float that is stiffer than its
// geometry (3D DBC at dp = 0.2 m: the fluid keeps about dp/2 off the hull, docs/CALIBRATION.md),
// where `none` gives a negative total inertia at long periods.
enum class AddedStiffnessSource { none, forced };

struct PlannedRun {
  RunKind kind = RunKind::free_decay;
  std::string name;           // folder under the runs directory, unique in the plan
  std::string scene;          // scene file (resolved against the plan's folder)
  std::string where;          // file:line:col of the run's table, for messages
  std::string key;            // its dotted key, e.g. "forced[2]", for messages
  double start = 0.0;         // s: free decay, release time (samples before it are ignored)
  double period = 0.0;        // s: forced, fixed, empty tank
  double settle = 0.0;        // s: forced, fixed: ignore samples before
  double end = 0.0;           // s: fixed: ignore samples after (reflections); 0 = record end
  std::string incident;       // fixed: name of the empty-tank run giving the incident elevation
  double gauge_offset = 0.0;  // fixed: x_float − x_gauge of the elevation channel, m
  std::vector<std::string> scene_edits;  // `set`: scene edits of this run (scene_edit.hpp)
};

struct CalibrationPlan {
  std::string file;    // the plan file
  std::string text;    // its text, for provenance
  std::string device;  // device file to start from (geometry, mass, water, PTO kept)
  std::string output;  // device file to write
  std::vector<std::string> device_edits;  // device_set: edits of the starting device file
  std::string runs_directory;             // one folder per run: <runs>/<name>/run.h5
  double dp = 0.0;                        // m: every run must have this particle spacing
  int threads = 0;                        // for the SPH runs; 0 = the solver's default
  int jobs = 1;                           // SPH runs made side by side (separate processes)
  bool same_commit = false;              // reuse only runs of this exact commit (else same version)
  std::vector<std::string> scene_edits;  // [sph] set: scene edits applied to every run first
  bool allow_incomplete = false;  // accept fewer runs than the minimum (tests, drafts)
  QuadraticDampingSource quadratic_damping = QuadraticDampingSource::free_decay;
  AddedStiffnessSource added_stiffness = AddedStiffnessSource::none;
  double max_decay_residual = 0.05;     // RMS misfit / amplitude of a free-decay fit
  double max_moment_residual = 0.3;     // share of a forced/fixed moment not in its first harmonic
  double max_motion_residual = 0.05;    // share of a forced motion not at its frequency
  double max_stiffness_residual = 0.1;  // of the ΔK split (StiffnessSplit::residual)
  // run.h5 series names
  std::string theta_channel = "float.theta";
  // summed: the fluid + gravity moment about the hinge ("a + b" in the plan)
  std::vector<std::string> moment_channels{"float.moment_fluid", "float.moment_gravity"};
  std::string elevation_channel = "gauge_float.eta";
  std::vector<PlannedRun> runs;

  std::vector<const PlannedRun*> of_kind(RunKind kind) const;
  const PlannedRun* find(const std::string& name) const;  // nullptr if absent
};

// Reads and checks a plan. Relative paths are taken from the plan file's folder. Throws
// wec::input::InputError (missing scene file, duplicate run name, too few runs, unknown
// incident run, forced and fixed periods that differ, unknown or unused key).
CalibrationPlan read_calibration_plan(const std::string& file,
                                      const std::vector<std::string>& overrides = {});

}  // namespace wec::calibration
