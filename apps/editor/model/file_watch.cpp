#include "file_watch.hpp"

#include <fstream>
#include <iterator>
#include <string>
#include <system_error>

#include "mote/io/hash.hpp"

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

std::uint64_t FileWatcher::hash_of(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) return 0;
    const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    return in.bad() ? 0 : io::hash64(bytes);
}

void FileWatcher::watch(std::vector<std::filesystem::path> files) {
    files_ = std::move(files);
    stamps_.clear();
    hashes_.clear();
    for (const std::filesystem::path& f : files_) {
        stamps_.push_back(stamp_of(f));
        hashes_.push_back(stamps_.back().exists ? hash_of(f) : 0);
    }
}

void FileWatcher::acknowledge(const std::filesystem::path& file) {
    for (std::size_t k = 0; k < files_.size(); ++k) {
        if (files_[k] != file) continue;
        stamps_[k] = stamp_of(file);
        hashes_[k] = stamps_[k].exists ? hash_of(file) : 0;
    }
}

std::vector<std::filesystem::path> FileWatcher::poll() {
    std::vector<std::filesystem::path> changed;
    for (std::size_t k = 0; k < files_.size(); ++k) {
        const Stamp now = stamp_of(files_[k]);
        if (now.same_time_and_size(stamps_[k])) continue;
        const bool existed = stamps_[k].exists;
        stamps_[k] = now;
        // Time or size moved: the contents decide (a touch, or a save of the
        // same bytes, is no change).
        const std::uint64_t hash = now.exists ? hash_of(files_[k]) : 0;
        if (now.exists == existed && hash == hashes_[k]) continue;
        hashes_[k] = hash;
        changed.push_back(files_[k]);
    }
    return changed;
}

}  // namespace mote::editor
