#include "generator.hpp"

#include "mote/version.hpp"

namespace mote::io::detail {

std::string this_generator() { return "mote " + std::string(kVersion); }

std::uint32_t this_generator_word() {
    static_assert(kVersionMajor < 65536 && kVersionMinor < 256 && kVersionPatch < 256, "the word's fields");
    return std::uint32_t(kVersionMajor) << 16 | std::uint32_t(kVersionMinor) << 8 | std::uint32_t(kVersionPatch);
}

std::string generator_from_word(std::uint32_t word) {
    if (word == 0) return {};
    return "mote " + std::to_string(word >> 16) + "." + std::to_string((word >> 8) & 0xFFu) + "." +
           std::to_string(word & 0xFFu);
}

}  // namespace mote::io::detail
