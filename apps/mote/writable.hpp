#pragma once
// Checks made before a long run, so that a file written at its end (a
// snapshot) or during it (exported frames) cannot fail for want of a folder.

#include <filesystem>
#include <optional>
#include <string>

namespace mote::cli {

/// Why no file can be created in `folder` (it is missing, not a folder, or
/// refuses a new file); empty when one can. Tried for real: a uniquely
/// named empty file is created there and removed.
std::optional<std::string> cannot_write_in(const std::filesystem::path& folder);

/// Why the file `path` could not be saved: it is a folder, or its folder
/// (the working folder for a bare name) fails cannot_write_in; empty when it could.
std::optional<std::string> cannot_save_to(const std::filesystem::path& path);

}  // namespace mote::cli
