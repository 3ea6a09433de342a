// mote: the command-line tool. Each subcommand lives in its own file.

#include <CLI/CLI.hpp>

#include "bench_command.hpp"
#include "convert_command.hpp"
#include "render_command.hpp"
#include "run_command.hpp"
#include "validate_command.hpp"

int main(int argc, char** argv) {
    CLI::App app{"mote: a real-time 3D particle physics engine, headless"};
    app.require_subcommand(1);
    int exit_code = 0;
    mote::cli::add_run_command(app, exit_code);
    mote::cli::add_render_command(app, exit_code);
    mote::cli::add_bench_command(app, exit_code);
    mote::cli::add_validate_command(app, exit_code);
    mote::cli::add_convert_command(app, exit_code);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? 0 : 2;  // bad usage is exit status 2
    }
    return exit_code;
}
