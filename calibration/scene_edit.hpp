#pragma once
// Scene variants without new scene files: a scene's TOML with KEY=VALUE edits, like
// `wec run --set`, but able to reach into arrays of tables by name, so one case file serves a
// whole calibration plan or spot-check (another release angle, wave period, PTO damping, dp).
//   domain.dp=0.1                  a key of a table (missing tables are made: `wec run` rejects
//                                  keys it does not know, so a typo still fails there)
//   bodies.float.pto.C=2e4         `bodies` is an array of tables: the element whose name = "float"
//   bodies.0.hinge.theta0=0.2      ... or by index
//   probes+={kind="surface_elevation", name="g", position=[5.0]}   append to an array
// Values are TOML (a bare word is a string). The derived text starts with comments naming the
// source file and the edits, then the edited table; `wec run` stores that text in run.h5, so a
// reused run is checked against exactly the variant asked for.
#include <string>
#include <vector>

#include <toml++/toml.h>

namespace wec::calibration {

// A float's `device = "FILE"` is written in as FILE's [device] table first
// (sph::with_device_files_inline), so the derived text needs no path and
// `bodies.float.device.mass=...` reaches the device's numbers.
// Throws wec::input::InputError naming the edit when a path does not exist, an element name is
// unknown, or the value does not parse.
std::string edited_scene_text(const std::string& scene_file, const std::vector<std::string>& edits);

// The scene a run ran, from the text it stored (RunRecord::scene): `wec run --set` keeps the
// file's text and lists its edits as trailing `# --set KEY=VALUE` comments
// (input::split_stored_text), which are applied here (a scene made by edited_scene_text already
// holds its edits). Throws InputError when the
// text does not parse or an edit does not apply.
toml::table scene_of_run(const std::string& stored_text);

// Writes `text` to `file` unless the file already holds exactly that text (so its time stamp,
// and anything keyed on it, stays); creates parent folders.
void write_if_changed(const std::string& file, const std::string& text);

}  // namespace wec::calibration
