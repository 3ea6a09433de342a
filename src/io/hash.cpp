#include "mote/io/hash.hpp"

#include <array>

#include "mote/io/emitter_file.hpp"

#include "binary_fields.hpp"

namespace mote::io {
namespace {

constexpr std::array<std::uint32_t, 256> make_crc_table() {
    std::array<std::uint32_t, 256> table{};
    for (std::uint32_t n = 0; n < 256; ++n) {
        std::uint32_t c = n;
        for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
        table[n] = c;
    }
    return table;
}

constexpr auto kCrcTable = make_crc_table();

}  // namespace

std::uint32_t crc32(std::string_view bytes, std::uint32_t crc) {
    crc = ~crc;
    for (const char byte : bytes) crc = kCrcTable[(crc ^ static_cast<unsigned char>(byte)) & 0xFFu] ^ (crc >> 8);
    return ~crc;
}

std::uint64_t hash64(std::string_view bytes) {
    std::uint64_t h = 0xcbf29ce484222325ull;
    for (const char byte : bytes) {
        h ^= static_cast<unsigned char>(byte);
        h *= 0x100000001b3ull;
    }
    // FNV's last bytes barely reach the high bits; the murmur3 finaliser mixes them in.
    h ^= h >> 33;
    h *= 0xff51afd7ed558ccdull;
    h ^= h >> 33;
    h *= 0xc4ceb9fe1a85ec53ull;
    h ^= h >> 33;
    return h;
}

std::uint64_t content_hash(const EmitterDesc& desc) { return hash64(encode_emitter(desc)); }

std::uint64_t content_hash(const render::RenderDesc& look) {
    detail::ByteWriter out;
    detail::BinaryWriter(out).put(look);
    return hash64(out.bytes());
}

std::uint64_t content_hash(const TriangleMesh& mesh) {
    detail::ByteWriter out;
    out.u32(static_cast<std::uint32_t>(mesh.vertices().size()));
    for (const vec3& v : mesh.vertices()) out.f32(v.x), out.f32(v.y), out.f32(v.z);
    for (const std::uint32_t i : mesh.indices()) out.u32(i);
    return hash64(out.bytes());
}

std::string to_hex(std::uint64_t value) {
    static constexpr char kDigits[] = "0123456789abcdef";
    std::string text(16, '0');
    for (int k = 15; k >= 0; --k, value >>= 4) text[static_cast<std::size_t>(k)] = kDigits[value & 0xFu];
    return text;
}

}  // namespace mote::io
