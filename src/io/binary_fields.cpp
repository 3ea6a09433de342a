#include "binary_fields.hpp"

namespace mote::io::detail {

bool is_utf8(std::string_view text) {
    std::size_t i = 0;
    while (i < text.size()) {
        const auto c = static_cast<unsigned char>(text[i]);
        std::size_t length = 0;
        std::uint32_t code = 0;
        if (c < 0x80)
            length = 1, code = c;
        else if ((c & 0xE0u) == 0xC0u)
            length = 2, code = c & 0x1Fu;
        else if ((c & 0xF0u) == 0xE0u)
            length = 3, code = c & 0x0Fu;
        else if ((c & 0xF8u) == 0xF0u)
            length = 4, code = c & 0x07u;
        else
            return false;
        if (i + length > text.size()) return false;
        for (std::size_t k = 1; k < length; ++k) {
            const auto next = static_cast<unsigned char>(text[i + k]);
            if ((next & 0xC0u) != 0x80u) return false;
            code = (code << 6) | (next & 0x3Fu);
        }
        // Overlong forms, surrogates and code points past Unicode are not UTF-8.
        static constexpr std::uint32_t kMinimum[] = {0, 0, 0x80, 0x800, 0x10000};
        if (code < kMinimum[length] || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return false;
        i += length;
    }
    return true;
}

}  // namespace mote::io::detail
