#include "input_files.hpp"

#include <system_error>

namespace mote::cli {

namespace fs = std::filesystem;

bool same_file(const fs::path& a, const fs::path& b) {
    std::error_code ec;
    if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
    std::error_code ea, eb;
    const fs::path ca = fs::weakly_canonical(fs::absolute(a, ea), ea);
    const fs::path cb = fs::weakly_canonical(fs::absolute(b, eb), eb);
    return !ea && !eb && ca == cb;
}

void InputFiles::add(const fs::path& path, std::string what) {
    if (!path.empty()) inputs_.push_back({path, std::move(what)});
}

void InputFiles::add_emitter_files(const fs::path& scene_file, const SceneDesc& scene) {
    const fs::path folder = scene_file.parent_path();
    for (const SceneEmitter& e : scene.emitters) {
        if (e.emitter_path.empty()) continue;
        add(folder / fs::path(e.emitter_path), "the emitter file instance '" + e.name + "' names");
    }
}

void InputFiles::add_look_files(const fs::path& scene_file, const SceneDesc& scene,
                                const std::vector<std::string>& look_paths) {
    const fs::path folder = scene_file.parent_path();
    for (std::size_t k = 0; k < scene.emitters.size() && k < look_paths.size(); ++k) {
        if (look_paths[k].empty()) continue;
        const SceneEmitter& e = scene.emitters[k];
        const fs::path base = e.emitter_path.empty() ? folder : (folder / fs::path(e.emitter_path)).parent_path();
        add(base / fs::path(look_paths[k]), "the look file instance '" + e.name + "' names");
    }
}

std::optional<std::string> InputFiles::overwritten_by(const std::string& option, const fs::path& output) const {
    for (const Input& input : inputs_) {
        if (same_file(input.path, output)) {
            return option + " " + output.string() + " is " + input.what + " (" + input.path.string() +
                   "): it would be replaced; write to another file";
        }
    }
    return std::nullopt;
}

std::optional<std::string> InputFiles::in_folder(const std::string& option, const fs::path& folder,
                                                 bool (*matches)(const std::string& file_name)) const {
    // Every file there that a writer would replace, whatever it is: an input
    // itself, or a link (symbolic or hard) to one kept elsewhere, which the
    // writer would follow.
    std::error_code ec;
    for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
        const fs::path& entry = it->path();
        if (!matches(entry.filename().string())) continue;
        for (const Input& input : inputs_) {
            if (!same_file(input.path, entry)) continue;
            const fs::path input_folder = input.path.has_parent_path() ? input.path.parent_path() : fs::path(".");
            std::error_code same_ec;
            const bool itself =
                entry.filename() == input.path.filename() && fs::equivalent(input_folder, folder, same_ec);
            return option + " " + folder.string() + " would write over " + input.what + " (" + input.path.string() +
                   ")" + (itself ? "" : " through " + entry.string()) + "; write to another folder";
        }
    }
    return std::nullopt;
}

}  // namespace mote::cli
