#pragma once
// `mote export SCENE -o DIR --format csv|ply|vtk`: simulates a scene headless
// and writes its particle states, one file per exported frame with every
// emitter: position, velocity, age, lifetime, radius, the emitter's name.
// CSV for spreadsheets and pandas, PLY for Blender and MeshLab, legacy VTK
// for ParaView (apps/mote/export/).

namespace CLI {
class App;
}

namespace mote::cli {

/// Adds the `export` subcommand to `app`; its callback stores the exit code in `exit_code`.
void add_export_command(CLI::App& app, int& exit_code);

}  // namespace mote::cli
