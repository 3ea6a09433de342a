#pragma once
// `mote bench`: the testing grounds, the scaling run, the quality run and many emitters.

namespace CLI {
class App;
}

namespace mote::cli {

void add_bench_command(CLI::App& app, int& exit_code);

}  // namespace mote::cli
