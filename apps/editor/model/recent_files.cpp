#include "recent_files.hpp"

#include <algorithm>
#include <cstdlib>
#include <system_error>

#include <nlohmann/json.hpp>

#include "mote/io/save.hpp"

namespace mote::editor {

RecentFiles::RecentFiles(std::filesystem::path store, std::size_t capacity)
    : store_(store.empty() ? default_store() : std::move(store)), capacity_(capacity == 0 ? 1 : capacity) {}

std::filesystem::path RecentFiles::default_store() {
    if (const char* config = std::getenv("XDG_CONFIG_HOME"); config != nullptr && *config != '\0') {
        return std::filesystem::path(config) / "mote" / "recent.json";
    }
    if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0') {
        return std::filesystem::path(home) / ".config" / "mote" / "recent.json";
    }
    return "mote-recent.json";
}

std::string RecentFiles::add(const std::filesystem::path& file) {
    std::error_code error;
    std::filesystem::path absolute = std::filesystem::absolute(file, error).lexically_normal();
    if (error) absolute = file;
    remove(absolute);
    files_.insert(files_.begin(), absolute);
    if (files_.size() > capacity_) files_.resize(capacity_);
    return save();
}

void RecentFiles::remove(const std::filesystem::path& file) {
    files_.erase(std::remove(files_.begin(), files_.end(), file), files_.end());
}

void RecentFiles::load() {
    files_.clear();
    const io::FileContents contents = io::read_file(store_, 1u << 20);
    if (!contents.ok()) return;
    const nlohmann::json json = nlohmann::json::parse(contents.bytes, nullptr, false);
    if (!json.is_object() || !json.contains("files") || !json["files"].is_array()) return;
    for (const nlohmann::json& f : json["files"]) {
        if (f.is_string() && files_.size() < capacity_) files_.emplace_back(f.get<std::string>());
    }
}

std::string RecentFiles::save() const {
    nlohmann::json json = {{"files", nlohmann::json::array()}};
    for (const std::filesystem::path& f : files_) json["files"].push_back(f.string());
    std::error_code error;
    std::filesystem::create_directories(store_.parent_path(), error);
    return io::save_file(store_, json.dump(2) + "\n").error;
}

}  // namespace mote::editor
