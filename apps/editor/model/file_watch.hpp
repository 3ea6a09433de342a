#pragma once
/// Notices files changed on disk by someone else (a text editor, another
/// tool), by polling their modification time and size: the thesis's engine
/// looked for asset changes in the spare time of each frame. Polling a
/// handful of files a few times a second costs nothing and works the same
/// on every platform and file system, where change notifications do not.
/// A file whose time or size moved is read and its content hash compared
/// with the one remembered: a file touched, or saved again with the same
/// bytes, is no change (io::hash64 of the whole file).

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <vector>

namespace mote::editor {

class FileWatcher {
public:
    /// Watches exactly these files from now on, remembering how they are now.
    void watch(std::vector<std::filesystem::path> files);
    /// Remembers how `file` is now, so the editor's own save is not taken
    /// for someone else's change.
    void acknowledge(const std::filesystem::path& file);
    /// Files whose contents changed since they were last remembered (each
    /// reported once: they are remembered as they are now). A file that
    /// disappears counts as changed; so does one that appears.
    std::vector<std::filesystem::path> poll();
    const std::vector<std::filesystem::path>& files() const { return files_; }

private:
    struct Stamp {
        bool exists = false;
        std::filesystem::file_time_type time{};
        std::uintmax_t size = 0;
        bool same_time_and_size(const Stamp& other) const {
            return exists == other.exists && time == other.time && size == other.size;
        }
    };
    /// Time and size; the hash is read only when those moved.
    static Stamp stamp_of(const std::filesystem::path& file);
    /// The content hash of the whole file; 0 when it cannot be read.
    static std::uint64_t hash_of(const std::filesystem::path& file);

    std::vector<std::filesystem::path> files_;
    std::vector<Stamp> stamps_;
    std::vector<std::uint64_t> hashes_;
};

}  // namespace mote::editor
