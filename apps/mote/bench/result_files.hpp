#pragma once
// The files `mote bench` writes its results to (--json, --chart): checked
// before a benchmark that may run for many minutes, and saved through
// io::save_file so that a failed write is an error, never a quiet exit 0.

#include <string>
#include <utility>
#include <vector>

namespace mote::bench {

/// An output option and its path ("--json", "out.json"); an empty path is not asked for.
using ResultFile = std::pair<std::string, std::string>;

/// 0 when every asked-for file can be written; 2 (bad usage) when one is an
/// input or another output; 1 when one cannot be saved (a device, a FIFO, a
/// folder that takes no file). The reason goes to stderr after `command`.
int check_result_files(const std::string& command, const std::vector<ResultFile>& outputs,
                       const std::vector<std::string>& inputs);

/// Saves `text` to `path`: 0, or 1 with the reason on stderr after `command`.
int write_result_file(const std::string& command, const std::string& path, const std::string& text);

}  // namespace mote::bench
