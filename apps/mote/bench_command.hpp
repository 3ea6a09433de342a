#pragma once
// `mote bench`: the testing grounds, the scaling run and the quality run.

namespace CLI {
class App;
}

namespace mote::cli {

void add_bench_command(CLI::App& app, int& exit_code);

}  // namespace mote::cli
