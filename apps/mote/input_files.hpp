#pragma once
// The files a command reads, so that it never writes over one of them:
// `mote convert a.scene.json a.scene.json` would replace its input with a
// rewritten copy, `mote run s.scene.json --snapshot s.scene.json` a scene with
// a snapshot. The emitter files a scene names and a resumed snapshot are
// inputs as much as the file on the command line. Writing over an input is
// bad usage (exit status 2), found before anything is written.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "mote/scene.hpp"

namespace mote::cli {

class InputFiles {
public:
    /// `what` says which input it is in a message: "the file read", "the snapshot resumed".
    void add(const std::filesystem::path& path, std::string what);
    /// Every emitter file `scene` names, resolved against `scene_file`'s folder as the loader does.
    void add_emitter_files(const std::filesystem::path& scene_file, const SceneDesc& scene);
    /// Every look file the scene's emitters name (look_paths[k] beside
    /// scene.emitters[k]: relative to the scene for an inline emitter, to
    /// its emitter file for one named by path), as the loader resolves them.
    void add_look_files(const std::filesystem::path& scene_file, const SceneDesc& scene,
                        const std::vector<std::string>& look_paths);

    /// Why writing `output` is refused: it is one of the inputs (the same
    /// file, whatever path or link names it), e.g. "--snapshot s.scene.json is
    /// the file read (s.scene.json): it would be replaced; write to another
    /// file". `option` names the output ("--snapshot", "OUT"). Empty when it is none.
    std::optional<std::string> overwritten_by(const std::string& option, const std::filesystem::path& output) const;

    /// The first input that lies in `folder` and whose name `matches`, as
    /// overwritten_by words it: for outputs named by pattern (exported frames).
    std::optional<std::string> in_folder(const std::string& option, const std::filesystem::path& folder,
                                         bool (*matches)(const std::string& file_name)) const;

private:
    struct Input {
        std::filesystem::path path;
        std::string what;
    };
    std::vector<Input> inputs_;
};

/// Whether `a` and `b` are one file: the same device and inode when both
/// exist (hard links, symbolic links, "./a" and "a"), else the same path once
/// links and dots are resolved.
bool same_file(const std::filesystem::path& a, const std::filesystem::path& b);

}  // namespace mote::cli
