#include "result_files.hpp"

#include <iostream>
#include <optional>

#include "mote/io/save.hpp"

#include "../input_files.hpp"
#include "../writable.hpp"

namespace mote::bench {

int check_result_files(const std::string& command, const std::vector<ResultFile>& outputs,
                       const std::vector<std::string>& inputs) {
    cli::InputFiles read;
    for (const std::string& input : inputs) read.add(input, "an input of the benchmark");
    for (std::size_t k = 0; k < outputs.size(); ++k) {
        const auto& [option, path] = outputs[k];
        if (path.empty()) continue;
        std::optional<std::string> clash = read.overwritten_by(option, path);
        for (std::size_t j = 0; j < k && !clash; ++j) {
            if (!outputs[j].second.empty() && cli::same_file(outputs[j].second, path)) {
                clash = option + " " + path + " is also the " + outputs[j].first + " file; give each its own";
            }
        }
        if (clash) {
            std::cerr << command << ": " << *clash << "\n";
            return 2;
        }
        if (const std::optional<std::string> why = cli::cannot_save_to(path)) {
            std::cerr << command << ": " << option << " " << path << ": " << *why << "\n";
            return 1;
        }
    }
    return 0;
}

int write_result_file(const std::string& command, const std::string& path, const std::string& text) {
    const io::SaveResult saved = io::save_file(path, text);
    if (saved.ok()) return 0;
    std::cerr << command << ": " << saved.error << "\n";
    return 1;
}

}  // namespace mote::bench
