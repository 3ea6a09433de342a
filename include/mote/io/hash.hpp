#pragma once
/// Checksums for binary files and content hashes for shared resources.

#include <cstdint>
#include <string>
#include <string_view>

#include "mote/collider_geometry.hpp"
#include "mote/emitter_desc.hpp"
#include "mote/render/render_desc.hpp"

namespace mote::io {

/// CRC-32 (the ISO-HDLC / zlib polynomial 0xEDB88320); `crc` continues an
/// earlier call over the preceding bytes.
std::uint32_t crc32(std::string_view bytes, std::uint32_t crc = 0);

/// A 64-bit non-cryptographic hash (FNV-1a with a final avalanche mix).
std::uint64_t hash64(std::string_view bytes);

/// Identifies a desc by content, as the thesis named its resources by the
/// MD5 of their JSON: the hash of its binary encoding, in which every field
/// is stored exactly. Equal descs (bit for bit) give equal hashes.
std::uint64_t content_hash(const EmitterDesc& desc);
/// A look's, likewise: the hash of its fields as a look file stores them
/// (the payload only, so the hash does not change with the writing program).
std::uint64_t content_hash(const render::RenderDesc& look);
/// A mesh's: its vertices and triangles as stored (bit for bit).
std::uint64_t content_hash(const TriangleMesh& mesh);

/// 16 lowercase hex digits, e.g. for a file name.
std::string to_hex(std::uint64_t value);

}  // namespace mote::io
