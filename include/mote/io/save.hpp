#pragma once
/// Saving without ever losing the previous version: the bytes go to a
/// temporary file in the same folder, which is flushed to the disk (fsync)
/// and only then renamed over the old file. Renaming within one file system
/// is atomic, so a crash, a full disk or a refused write leaves either the
/// old file or the new one, never a mix, and a failed save reports why.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace mote::io {

struct SaveResult {
    std::string error;  ///< empty on success, else e.g. "cannot save a.json: write: No space left on device"
    bool ok() const { return error.empty(); }
};

/// Replaces (or creates) the file at `path` with `bytes`, atomically. The
/// replaced file's permissions are kept; through a symbolic link, the file
/// it points to is replaced and the link kept. Only a regular file is ever
/// replaced: a path that is (or links to) a device, a FIFO, a socket or a
/// folder is refused before anything is written, whoever runs it.
SaveResult save_file(const std::filesystem::path& path, std::string_view bytes);

/// What a `stat` file mode is, in words: "a character device", "a FIFO
/// (named pipe)", "a folder", "a regular file"...
std::string describe_file_type(unsigned mode);

struct FileContents {
    std::string bytes;
    std::string error;  ///< empty on success, else e.g. "cannot open: No such file or directory"
    bool ok() const { return error.empty(); }
};

/// The whole file, refused without reading when it is over `max_bytes`.
FileContents read_file(const std::filesystem::path& path, std::uint64_t max_bytes);

}  // namespace mote::io
