#include "mote/io/hash.hpp"

#include <gtest/gtest.h>

namespace mote::io {
namespace {

TEST(Hash, Crc32MatchesTheStandardCheckValue) {
    EXPECT_EQ(crc32("123456789"), 0xCBF43926u);
    EXPECT_EQ(crc32(""), 0u);
    EXPECT_EQ(crc32("56789", crc32("1234")), 0xCBF43926u);  // continues over pieces
}

TEST(Hash, ContentHashFollowsEquality) {
    EmitterDesc a, b;
    EXPECT_EQ(content_hash(a), content_hash(b));
    b.seed = 2;
    EXPECT_NE(content_hash(a), content_hash(b));
    b = a;
    b.physics.collider.radius.max = 0.3f;  // hidden by the fixed mode, but stored: a different desc
    EXPECT_NE(content_hash(a), content_hash(b));
    EXPECT_EQ(to_hex(0x0123456789abcdefull), "0123456789abcdef");
}

TEST(Hash, Hash64SpreadsSmallChanges) {
    EXPECT_NE(hash64("a"), hash64("b"));
    const std::uint64_t x = hash64("emitter"), y = hash64("emitteR");
    EXPECT_GE(__builtin_popcountll(x ^ y), 16);
}

}  // namespace
}  // namespace mote::io
