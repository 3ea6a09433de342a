#pragma once
// Which program wrote a file (version 5): JSON files carry "generator":
// "mote 0.1.0"; binary files the same version in their header's last word,
// as major << 16 | minor << 8 | patch. Informational only: no reader acts on
// it, so a file stays valid whoever wrote it.

#include <cstdint>
#include <string>

namespace mote::io::detail {

/// "mote 0.1.0": this build.
std::string this_generator();
/// This build's version as the binary header's word.
std::uint32_t this_generator_word();
/// The header's word as "mote 0.1.0"; empty for 0 (a file before version 5).
std::string generator_from_word(std::uint32_t word);

}  // namespace mote::io::detail
