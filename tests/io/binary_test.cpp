// Binary files: exact round trips, and damaged or hostile files refused
// cleanly (no crash, no allocation beyond the file's size).

#include <gtest/gtest.h>

#include "mote/io/emitter_file.hpp"
#include "mote/io/hash.hpp"
#include "mote/io/scene_file.hpp"
#include "mote/io/snapshot_file.hpp"
#include "mote/version.hpp"

#include "byte_io.hpp"
#include "random_desc.hpp"

namespace mote::io {
namespace {

ReadOptions unchecked() {
    ReadOptions o;
    o.validate = false;
    return o;
}

std::string first_message(const std::vector<Diagnostic>& d) { return d.empty() ? "" : d[0].message(); }

// A binary file with `payload` behind a header that is right about it.
std::string with_header(std::string_view tag, std::uint32_t version, std::string_view payload,
                        std::uint32_t generator = 0) {
    detail::ByteWriter out;
    out.raw("MOTE");
    out.raw(tag);
    out.u32(version);
    out.u32(0x01020304u);
    out.u64(payload.size());
    out.u32(crc32(payload));
    out.u32(generator);
    out.raw(payload);
    return out.bytes();
}

TEST(Binary, AnyDescSurvivesBitForBit) {
    testing::Random r(5);
    for (int k = 0; k < 300; ++k) {
        EmitterDesc desc = testing::any_emitter(r);
        // Binary keeps what JSON cannot: the unused numbers of a FloatValue, any quaternion.
        desc.physics.collider.mass.min = r.any_float();
        desc.instantiation.shape.orientation = quat(r.any_float(), r.any_float(), r.any_float(), r.any_float());
        const std::string bytes = encode_emitter(desc);
        const Loaded<EmitterDesc> back = decode_emitter(bytes, "e.bin", unchecked());
        ASSERT_TRUE(back.ok()) << back.report();
        ASSERT_EQ(*back.value, desc);
        ASSERT_EQ(encode_emitter(*back.value), bytes);
    }
}

TEST(Binary, ValidationProblemsComeThroughWithTheirPaths) {
    EmitterDesc desc;
    desc.playback.duration = -1.0f;
    const Loaded<EmitterDesc> back = decode_emitter(encode_emitter(desc), "e.bin");
    EXPECT_FALSE(back.ok());
    EXPECT_EQ(first_message(back.diagnostics), "e.bin: playback.duration: must be > 0, got -1");
}

TEST(Binary, HeaderProblems) {
    const std::string good = encode_emitter(EmitterDesc{});
    auto message = [](const std::string& bytes) { return first_message(decode_emitter(bytes, "e.bin").diagnostics); };
    EXPECT_EQ(message(good.substr(0, 10)),
              "e.bin: truncated: a binary file starts with a 32-byte header, got 10 bytes");
    EXPECT_EQ(message("{\"format\": \"mote.emitter\", \"version\": 1}"),
              "e.bin: not a Mote binary file: it must start with \"MOTE\"");
    EXPECT_EQ(message(encode_scene(SceneDesc{})), "e.bin: must be a mote.emitter file, got a mote.scene file");
    std::string wrong = good;
    wrong[12] = 0x01, wrong[13] = 0x02, wrong[14] = 0x03, wrong[15] = 0x04;
    EXPECT_EQ(message(wrong), "e.bin: big-endian files are not supported");
    const std::string payload = good.substr(32);
    EXPECT_EQ(message(with_header("EMTR", 8, payload)),
              "e.bin: version: must be at most 7, the newest version this build of Mote reads, got 8");
    // The generator word was reserved flags, 0, before version 5.
    EXPECT_EQ(message(with_header("EMTR", 4, payload, 0x10203u))
                  .rfind("e.bin: damaged header: its last word must be 0 before version 5, got 0x", 0),
              0u)
        << message(with_header("EMTR", 4, payload, 0x10203u));
    // From version 5 on it names the generator (version 7's payload: the fields are the current ones).
    const Loaded<EmitterFile> named = decode_emitter_file(with_header("EMTR", 7, payload, 0x10203u), "e.bin");
    ASSERT_TRUE(named.ok()) << named.report();
    EXPECT_EQ(named.generator, "mote 1.2.3");
    EXPECT_EQ(decode_emitter(with_header("EMTR", 7, payload), "e.bin").generator, "");
    EXPECT_EQ(decode_emitter(good, "e.bin").generator, "mote " + std::string(kVersion));
    EXPECT_EQ(message(with_header("EMTR", 0, payload)), "e.bin: version: must be at least 1, got 0");
    EXPECT_EQ(message(good.substr(0, good.size() - 1)), "e.bin: truncated: the header announces " +
                                                            std::to_string(payload.size()) + " payload bytes, got " +
                                                            std::to_string(payload.size() - 1) + " bytes");
    EXPECT_EQ(message(good + "x"), "e.bin: trailing bytes: the header announces " + std::to_string(payload.size()) +
                                       " payload bytes, got " + std::to_string(payload.size() + 1) + " bytes");
    std::string flipped = good;
    flipped[40] = static_cast<char>(flipped[40] ^ 0x10);
    EXPECT_EQ(message(flipped).rfind("e.bin: damaged: the payload's CRC-32 must be 0x", 0), 0u) << message(flipped);
}

TEST(Binary, PayloadProblemsNameTheFieldAndTheByte) {
    // A payload that passes the checksum but is wrong inside: a checksum
    // protects against damage, not against a hostile writer.
    std::string payload = encode_emitter(EmitterDesc{}).substr(32);
    const std::size_t mode_at = 1 + 4 * 3 + 1 + 4;  // playback (bool, 3 floats, bool), max_particles
    payload[mode_at] = 9;
    EXPECT_EQ(first_message(decode_emitter(with_header("EMTR", 2, payload), "e.bin").diagnostics),
              "e.bin: spawning.mode: must be one of \"single\", \"burst\", \"flow\" (0 to 2) (at byte " +
                  std::to_string(32 + mode_at + 1) + "), got 9");
    payload = encode_emitter(EmitterDesc{}).substr(32);
    payload[0] = 2;
    EXPECT_EQ(first_message(decode_emitter(with_header("EMTR", 2, payload), "e.bin").diagnostics),
              "e.bin: playback.loop: must be 0 or 1 (at byte 33), got 2");
    payload[0] = 1;
    EXPECT_EQ(first_message(decode_emitter(with_header("EMTR", 2, payload.substr(0, 3)), "e.bin").diagnostics),
              "e.bin: playback.duration: truncated: needs 4 more bytes, 2 left (at byte 33)");
}

TEST(Binary, HostileCountsAreCheckedBeforeAllocating) {
    // A scene claiming 200000 emitters in no bytes.
    EmitterDesc smallest;
    smallest.spawning.interval.durations.clear();
    const std::size_t min_desc = encode_emitter(smallest).size() - 32;
    detail::ByteWriter p;
    std::string world = encode_scene(SceneDesc{}).substr(32);
    // Drop the five empty counts: emitter table, instances, colliders, volumes, force fields.
    world.resize(world.size() - 20);
    p.raw(world);
    p.u32(200000);  // the emitter table
    const std::size_t at = 32 + world.size() + 4;
    EXPECT_EQ(first_message(decode_scene(with_header("SCNE", kSceneVersion, p.bytes()), "s.bin").diagnostics),
              "s.bin: emitter_table: truncated: 200000 emitters need " + std::to_string(200000 * min_desc) +
                  " bytes, 0 left (at byte " + std::to_string(at) + ")");
    detail::ByteWriter q;
    q.raw(world);
    q.u32(250000);
    EXPECT_EQ(
        first_message(decode_scene(with_header("SCNE", kSceneVersion, q.bytes()), "s.bin").diagnostics),
        "s.bin: emitter_table: must hold at most 200000 emitters (at byte " + std::to_string(at) + "), got 250000");
}

TEST(Binary, EveryTruncationIsRefusedCleanly) {
    testing::Random r(9);
    const SceneDesc scene = testing::any_scene(r, true, 3, 2, false);
    const std::string bytes = encode_scene(scene);
    for (std::size_t n = 0; n < bytes.size(); ++n) {
        const Loaded<SceneDesc> back = decode_scene(std::string_view(bytes).substr(0, n), "s.bin");
        ASSERT_FALSE(back.ok()) << n;
        ASSERT_EQ(back.diagnostics.size(), 1u) << n;
    }
    EXPECT_TRUE(decode_scene(bytes, "s.bin").ok());
}

// Except in the generator word (bytes 28 to 31): it only says what wrote the
// file, no reader acts on it, so any value reads.
TEST(Binary, EveryBitFlipIsRefusedCleanly) {
    const std::string bytes = encode_emitter(EmitterDesc{});
    for (std::size_t bit = 0; bit < bytes.size() * 8; ++bit) {
        if (bit / 8 >= 28 && bit / 8 < 32) continue;
        std::string damaged = bytes;
        damaged[bit / 8] = static_cast<char>(damaged[bit / 8] ^ (1 << (bit % 8)));
        const Loaded<EmitterDesc> back = decode_emitter(damaged, "e.bin");
        ASSERT_FALSE(back.ok()) << "bit " << bit;
        ASSERT_FALSE(back.diagnostics.empty());
    }
}

TEST(Binary, FlippedBitsInsideAValidChecksumNeverCrash) {
    // The payload changed and the checksum recomputed: what a hostile writer
    // can do. Every outcome must be a clean success or a clean refusal.
    testing::Random r(4);
    const std::string bytes = encode_scene(testing::any_scene(r, true, 4, 2, true));
    const std::string payload = bytes.substr(32);
    for (std::size_t bit = 0; bit < payload.size() * 8; ++bit) {
        std::string damaged = payload;
        damaged[bit / 8] = static_cast<char>(damaged[bit / 8] ^ (1 << (bit % 8)));
        const Loaded<SceneDesc> back = decode_scene(with_header("SCNE", 2, damaged), "s.bin");
        ASSERT_EQ(back.ok(), !back.has_errors());
    }
}

}  // namespace
}  // namespace mote::io
