#include "file_watch.hpp"

#include <system_error>

namespace mote::editor {

FileWatcher::Stamp FileWatcher::stamp_of(const std::filesystem::path& file) {
    std::error_code error;
    Stamp stamp;
    stamp.time = std::filesystem::last_write_time(file, error);
    if (error) return {};
    stamp.size = std::filesystem::file_size(file, error);
    if (error) return {};
    stamp.exists = true;
    return stamp;
}

void FileWatcher::watch(std::vector<std::filesystem::path> files) {
    files_ = std::move(files);
    stamps_.clear();
    for (const std::filesystem::path& f : files_) stamps_.push_back(stamp_of(f));
}

void FileWatcher::acknowledge(const std::filesystem::path& file) {
    for (std::size_t k = 0; k < files_.size(); ++k) {
        if (files_[k] == file) stamps_[k] = stamp_of(file);
    }
}

std::vector<std::filesystem::path> FileWatcher::poll() {
    std::vector<std::filesystem::path> changed;
    for (std::size_t k = 0; k < files_.size(); ++k) {
        Stamp now = stamp_of(files_[k]);
        if (now == stamps_[k]) continue;
        stamps_[k] = now;
        changed.push_back(files_[k]);
    }
    return changed;
}

}  // namespace mote::editor
