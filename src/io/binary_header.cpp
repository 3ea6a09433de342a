#include "binary_header.hpp"

#include <cstdio>

#include "mote/io/emitter_file.hpp"
#include "mote/io/hash.hpp"
#include "mote/io/look_file.hpp"
#include "mote/io/scene_file.hpp"
#include "mote/io/snapshot_file.hpp"

#include "byte_io.hpp"
#include "generator.hpp"

namespace mote::io::detail {
namespace {

constexpr std::uint32_t kEndianMarker = 0x01020304u;

std::string hex32(std::uint32_t v) {
    char text[16];
    std::snprintf(text, sizeof text, "0x%08x", v);
    return text;
}

std::string_view kind_name(std::string_view tag) {
    for (const BinaryKind& k : {emitter_kind(), scene_kind(), snapshot_kind(), look_kind()}) {
        if (k.tag == tag) return k.name;
    }
    return {};
}

}  // namespace

BinaryKind emitter_kind() { return {"EMTR", "mote.emitter", kEmitterVersion}; }
BinaryKind scene_kind() { return {"SCNE", "mote.scene", kSceneVersion}; }
BinaryKind snapshot_kind() { return {"SNAP", "mote.snapshot", kSnapshotVersion}; }
BinaryKind look_kind() { return {"LOOK", "mote.look", kLookVersion}; }

bool is_binary(std::string_view bytes) { return bytes.starts_with("MOTE"); }

std::string wrap_payload(const BinaryKind& kind, std::string_view payload) {
    ByteWriter out;
    out.raw("MOTE");
    out.raw(kind.tag);
    out.u32(kind.current_version);
    out.u32(kEndianMarker);
    out.u64(payload.size());
    out.u32(crc32(payload));
    out.u32(this_generator_word());
    out.raw(payload);
    return std::move(out.bytes());
}

std::optional<Payload> unwrap_payload(std::string_view file, const BinaryKind& kind, DiagnosticSink& sink) {
    auto refuse = [&](std::string rule, std::string value = {}) {
        sink.error({}, "", std::move(rule), std::move(value));
        return std::nullopt;
    };
    if (file.size() < kHeaderSize) {
        return refuse("truncated: a binary file starts with a " + std::to_string(kHeaderSize) + "-byte header",
                      std::to_string(file.size()) + " bytes");
    }
    if (!file.starts_with("MOTE")) return refuse("not a Mote binary file: it must start with \"MOTE\"");
    const std::string_view tag = file.substr(4, 4);
    if (tag != kind.tag) {
        const std::string_view other = kind_name(tag);
        return refuse("must be a " + std::string(kind.name) + " file",
                      other.empty() ? "an unknown kind of file" : "a " + std::string(other) + " file");
    }
    ByteReader header(file.substr(8, kHeaderSize - 8), 8);
    std::uint32_t version = 0, marker = 0, crc = 0, generator = 0;
    std::uint64_t size = 0;
    header.u32(version), header.u32(marker), header.u64(size), header.u32(crc), header.u32(generator);
    if (marker == 0x04030201u) return refuse("big-endian files are not supported");
    if (marker != kEndianMarker) return refuse("damaged header: bad endianness marker", hex32(marker));
    if (version == 0) return refuse("version: must be at least 1", "0");
    if (version > kind.current_version) {
        return refuse("version: must be at most " + std::to_string(kind.current_version) +
                          ", the newest version this build of Mote reads",
                      std::to_string(version));
    }
    // Before version 5 the last word was reserved flags, always 0.
    if (version < 5 && generator != 0) {
        return refuse("damaged header: its last word must be 0 before version 5", hex32(generator));
    }
    const std::uint64_t actual = file.size() - kHeaderSize;
    if (size != actual) {
        return refuse(size > actual ? "truncated: the header announces " + std::to_string(size) + " payload bytes"
                                    : "trailing bytes: the header announces " + std::to_string(size) + " payload bytes",
                      std::to_string(actual) + " bytes");
    }
    const std::string_view payload = file.substr(kHeaderSize);
    const std::uint32_t computed = crc32(payload);
    if (computed != crc) {
        return refuse("damaged: the payload's CRC-32 must be " + hex32(crc) + " as the header says", hex32(computed));
    }
    return Payload{payload, version, generator_from_word(generator)};
}

}  // namespace mote::io::detail
