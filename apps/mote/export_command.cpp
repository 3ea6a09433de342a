#include "export_command.hpp"

#include <memory>

#include <CLI/CLI.hpp>

#include "number_checks.hpp"
#include "run_command.hpp"

namespace mote::cli {

void add_export_command(CLI::App& app, int& exit_code) {
    auto o = std::make_shared<RunOptions>();
    o->report = RunOptions::Report::files;
    CLI::App* cmd = app.add_subcommand(
        "export", "Simulate a scene and write particle states to CSV, PLY or VTK files, one per frame");
    cmd->add_option("scene", o->source.scene, "Scene or emitter file, JSON or binary (default: the built-in fountain)");
    cmd->add_option("-o,--output", o->export_dir, "Folder for the files: DIR/frame_000120.csv and so on")->required();
    cmd->add_option("--format", o->format, "csv (spreadsheets, pandas), ply (Blender, MeshLab) or vtk (ParaView)")
        ->check(CLI::IsMember({"csv", "ply", "vtk"}))
        ->capture_default_str();
    cmd->add_option("--every", o->every, "Write every K-th frame")
        ->transform(whole_number(1, 100'000'000))
        ->capture_default_str();
    add_stepping_options(*cmd, *o);
    cmd->add_option("--resume", o->source.resume, "Carry on from a snapshot instead of a scene (use the same --dt)")
        ->excludes("scene")
        ->excludes("--seed");
    cmd->footer(
        "Each file holds every emitter's particles, in world space: emitter, id, x, y, z, vx, vy, vz, age,\n"
        "lifetime, radius. PLY and VTK name the emitters by index in their header.\n"
        "Examples:\n"
        "  mote export scenes/fountain.scene.json -o frames --seconds 2 --every 6\n"
        "  mote export scenes/fountain.scene.json -o frames --format ply --frames 120 --every 30");
    cmd->callback([o, &exit_code] { exit_code = run_scene("export", *o); });
}

}  // namespace mote::cli
