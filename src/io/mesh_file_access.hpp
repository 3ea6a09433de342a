#pragma once
// What both mesh loaders (colliders and particles) check before assimp
// opens a file: that it exists, is a regular file and is not too large.

#include <filesystem>
#include <string>

namespace mote::io::detail {

/// Empty when the file may be read; else why not, in the system's words
/// where it has some ("No such file or directory").
std::string mesh_file_problem(const std::filesystem::path& path);

}  // namespace mote::io::detail
