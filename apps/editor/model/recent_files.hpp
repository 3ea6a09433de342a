#pragma once
/// The File menu's recent files, newest first, kept in a small JSON file
/// between sessions ($XDG_CONFIG_HOME/mote/recent.json, or ~/.config/...).

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace mote::editor {

class RecentFiles {
public:
    explicit RecentFiles(std::filesystem::path store = {}, std::size_t capacity = 10);
    /// Where the list is kept when no store is given.
    static std::filesystem::path default_store();

    /// Moves `file` (made absolute) to the front, dropping the oldest past
    /// capacity, and saves the list (atomically; a failure is not an error
    /// worth stopping for, it is returned).
    std::string add(const std::filesystem::path& file);
    void remove(const std::filesystem::path& file);
    const std::vector<std::filesystem::path>& files() const { return files_; }

    /// Reads the store; a missing or broken one gives an empty list.
    void load();
    std::string save() const;

private:
    std::filesystem::path store_;
    std::size_t capacity_;
    std::vector<std::filesystem::path> files_;
};

}  // namespace mote::editor
