#pragma once

#include <filesystem>

#include "mote/io/save.hpp"

namespace mote::io::detail {

/// The whole file, capped at kMaxBinaryBytes when it starts like a binary
/// file and at kMaxJsonBytes otherwise, so a huge text file is refused
/// before it is read.
FileContents read_mote_file(const std::filesystem::path& path);

}  // namespace mote::io::detail
