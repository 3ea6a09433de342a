#pragma once
// The 32-byte header of every binary file (docs/file-format.md):
//   0  "MOTE"            magic
//   4  kind              "EMTR", "SCNE", "SNAP" or "LOOK" (version 6)
//   8  u32 version       of that kind's format
//  12  u32 0x01020304    endianness marker: always little-endian
//  16  u64 payload size  bytes after the header
//  24  u32 CRC-32        of the payload
//  28  u32 generator     the Mote version that wrote it, major << 16 | minor << 8 | patch
//                        (version 5; 0 before)

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "diagnostic_sink.hpp"

namespace mote::io::detail {

inline constexpr std::size_t kHeaderSize = 32;

struct BinaryKind {
    std::string_view tag;   // "EMTR"
    std::string_view name;  // "mote.emitter"
    std::uint32_t current_version;
};

BinaryKind emitter_kind();
BinaryKind scene_kind();
BinaryKind snapshot_kind();
BinaryKind look_kind();

/// Whether `bytes` starts like a Mote binary file (rather than JSON).
bool is_binary(std::string_view bytes);

/// Header and payload.
std::string wrap_payload(const BinaryKind& kind, std::string_view payload);

struct Payload {
    std::string_view bytes;
    std::uint32_t version;
    std::string generator;  ///< "mote 0.1.0"; empty before version 5
};

/// Checks the header against `kind` and the payload against its size and
/// checksum; reports what is wrong to `sink`.
std::optional<Payload> unwrap_payload(std::string_view file, const BinaryKind& kind, DiagnosticSink& sink);

}  // namespace mote::io::detail
