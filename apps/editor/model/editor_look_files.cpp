// The look files a document's instances name (Editor, editor.hpp): where
// each is on disk, how it was there when read, and saving those that were
// edited. A look named by several instances is one shared RenderDesc, so an
// edit through any of them is an edit of the file; the scene keeps naming it.

#include <set>
#include <string>
#include <system_error>

#include "mote/io/look_file.hpp"

#include "editor.hpp"

namespace mote::editor {
namespace {

// One spelling per file, however its folder was named.
std::string key_of(const std::filesystem::path& path) {
    std::error_code error;
    const std::filesystem::path absolute = std::filesystem::absolute(path, error);
    return (error ? path : absolute).lexically_normal().string();
}

}  // namespace

std::filesystem::path Editor::look_file_path(const Document& doc, std::size_t k,
                                             const std::filesystem::path& folder) const {
    // A look path is relative to the file whose "render" names it: the
    // scene for an inline emitter, else the instance's emitter file.
    const SceneEmitter& e = doc.file.scene.emitters[k];
    const std::filesystem::path base =
        e.emitter_path.empty() ? folder : (folder / std::filesystem::path(e.emitter_path)).parent_path();
    return base / std::filesystem::path(io::look_path_of(doc.file, k));
}

std::vector<std::filesystem::path> Editor::look_files() const {
    std::vector<std::filesystem::path> files;
    std::set<std::string> seen;
    const Document& doc = document();
    for (std::size_t k = 0; k < doc.size(); ++k) {
        if (io::look_path_of(doc.file, k).empty()) continue;
        std::filesystem::path path = look_file_path(doc, k, file_.path.parent_path());
        if (seen.insert(key_of(path)).second) files.push_back(std::move(path));
    }
    return files;
}

void Editor::remember_disk_looks() {
    disk_looks_.clear();
    const Document& doc = document();
    for (std::size_t k = 0; k < doc.size(); ++k) {
        if (io::look_path_of(doc.file, k).empty() || doc.file.looks[k] == nullptr) continue;
        disk_looks_[key_of(look_file_path(doc, k, file_.path.parent_path()))] = *doc.file.looks[k];
    }
}

bool Editor::save_look_files(const std::filesystem::path& folder, std::string* error) {
    const Document& doc = document();
    std::set<std::string> written;
    for (std::size_t k = 0; k < doc.size(); ++k) {
        if (io::look_path_of(doc.file, k).empty() || doc.file.looks[k] == nullptr) continue;
        const std::filesystem::path path = look_file_path(doc, k, folder);
        const std::string key = key_of(path);
        if (!written.insert(key).second) continue;
        const auto on_disk = disk_looks_.find(key);
        if (on_disk != disk_looks_.end() && on_disk->second == *doc.file.looks[k]) continue;  // unchanged
        const io::Format format = path.extension() == ".bin" ? io::Format::binary : io::Format::json;
        const io::SaveResult saved = io::save_look(path, *doc.file.looks[k], format);
        if (!saved.ok()) {
            if (error != nullptr) *error = saved.error;
            status_ = saved.error;
            return false;
        }
        disk_looks_[key] = *doc.file.looks[k];
        watcher_.acknowledge(path);
    }
    return true;
}

}  // namespace mote::editor
