// mote: the command-line tool. Each subcommand lives in its own file.

#include <iostream>
#include <new>

#include <CLI/CLI.hpp>

#include "mote/io/emitter_file.hpp"
#include "mote/io/scene_file.hpp"
#include "mote/io/snapshot_file.hpp"
#include "mote/version.hpp"

#include "bench_command.hpp"
#include "convert_command.hpp"
#include "export_command.hpp"
#include "info_command.hpp"
#include "new_command.hpp"
#include "render_command.hpp"
#include "run_command.hpp"
#include "validate_command.hpp"

int main(int argc, char** argv) {
    CLI::App app{
        "mote: a real-time 3D particle physics engine, headless. Runs, inspects, converts and exports\n"
        "simulations; every subcommand has --help.",
        "mote"};
    app.require_subcommand(1);
    // One version, CMake's project(VERSION); the files' formats have their own.
    app.set_version_flag("--version", "mote " + std::string(mote::kVersion) + " (file formats: emitter version " +
                                          std::to_string(mote::io::kEmitterVersion) + ", scene version " +
                                          std::to_string(mote::io::kSceneVersion) + ", snapshot version " +
                                          std::to_string(mote::io::kSnapshotVersion) + ")");
    app.footer(
        "Exit status: 0 success, 1 a failed check (a broken file, a write that failed), 2 bad usage.\n"
        "Files: *.emitter.json/.bin (one emitter), *.scene.json/.bin (a world and its emitters),\n"
        "*.snapshot.bin (a running world's whole state). Examples in scenes/.\n"
        "\n"
        "Examples:\n"
        "  mote run scenes/fountain.scene.json                 simulate 600 frames headless, print a summary\n"
        "  mote run scenes/fountain.scene.json --seconds 5 --json\n"
        "  mote export scenes/fountain.scene.json -o out --format csv --every 10\n"
        "                                                      particle states, one file per frame (csv|ply|vtk)\n"
        "  mote convert scenes/fountain.scene.json fountain.scene.bin   JSON <-> binary by extension\n"
        "  mote info scenes/fountain.scene.json                what a file holds\n"
        "  mote validate scenes/*.scene.json                   every problem, exit 1 if any\n"
        "  mote new --list                                     ready emitters and scenes to start from\n"
        "  mote new --preset burst -o sparks.emitter.json");
    int exit_code = 0;
    mote::cli::add_run_command(app, exit_code);
    mote::cli::add_export_command(app, exit_code);
    mote::cli::add_render_command(app, exit_code);
    mote::cli::add_validate_command(app, exit_code);
    mote::cli::add_convert_command(app, exit_code);
    mote::cli::add_info_command(app, exit_code);
    mote::cli::add_new_command(app, exit_code);
    mote::cli::add_bench_command(app, exit_code);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? 0 : 2;  // bad usage is exit status 2
    } catch (const std::bad_alloc&) {
        // A broken run, not a crash: saves happen at the end and atomically, so
        // the files it was to write are neither created nor harmed.
        const std::vector<CLI::App*> parsed = app.get_subcommands();
        std::cerr << "mote" << (parsed.empty() ? "" : " " + parsed.front()->get_name())
                  << ": out of memory: an allocation failed and the command stopped (files still to be saved were "
                     "not written); lower spawning.max_particles or the spawn rates, or allow more memory\n";
        return 1;
    }
    return exit_code;
}
