#pragma once
// Checks made before a long run, so that a file written at its end (a
// snapshot) or during it (exported frames) cannot fail for want of a folder,
// and so that no writer puts a plain file in place of a device or a FIFO.

#include <filesystem>
#include <optional>
#include <string>

namespace mote::cli {

/// Why no file can be created in `folder` (it is missing, not a folder, or
/// refuses a new file); empty when one can. Tried for real: a uniquely
/// named empty file is created there and removed.
std::optional<std::string> cannot_write_in(const std::filesystem::path& folder);

/// Why `path` must not be written: it exists (itself or where its links
/// lead) and is not a regular file, e.g. "/dev/null is a character device,
/// not a regular file; ..."; empty when it is absent or a regular file.
std::optional<std::string> not_a_regular_file(const std::filesystem::path& path);

/// Why the file `path` could not be saved: it is a folder, it is not a
/// regular file (not_a_regular_file), or its folder (the working folder for a
/// bare name) fails cannot_write_in; empty when it could.
std::optional<std::string> cannot_save_to(const std::filesystem::path& path);

}  // namespace mote::cli
