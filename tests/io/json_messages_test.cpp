// Messages of the JSON reader that pointed at the wrong place or said the
// wrong thing (issue 12, item 9), read through the public loaders.

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "mote/io/emitter_file.hpp"
#include "mote/io/limits.hpp"

namespace mote::io {
namespace {

using Lines = std::vector<std::string>;

Lines emitter_messages(const std::string& text) {
    Lines out;
    for (const Diagnostic& d : read_emitter_json(text, "fx.json").diagnostics) out.push_back(d.message());
    return out;
}

TEST(JsonMessages, AByteOrderMarkKeepsLinesAndColumns) {
    // The mark is no character: the positions are those an editor shows.
    const std::string bom = "\xEF\xBB\xBF";
    EXPECT_EQ(emitter_messages(bom + "{\"format\": \"mote.emitter\", \"version\": 1,\n \"seed\": -1}"),
              Lines{"fx.json:2:10: seed: must be a whole number in [0, 18446744073709551615], got -1"});
    EXPECT_EQ(emitter_messages(bom + "{\"format\": \"mote.emitter\",\n \"version\": 1,,}"),
              Lines{"fx.json:2:15: syntax error while parsing object key - unexpected ','; expected string literal"});
}

TEST(JsonMessages, AKeyWithDotsIsNotTheFieldItSpells) {
    // "instantiation.shape.radius" as one key is an unknown field of the top
    // level, named so that it cannot be taken for the nested field; the
    // nested field's own problem stays at its own line.
    const std::string text =
        "{\"format\": \"mote.emitter\", \"version\": 1,\n"
        " \"instantiation.shape.radius\": 5,\n"
        " \"instantiation\": {\"shape\": {\"type\": \"sphere\",\n"
        "   \"radius\": -1}}}";
    EXPECT_EQ(emitter_messages(text),
              (Lines{"fx.json:2:2: warning: [\"instantiation.shape.radius\"]: unknown field, ignored, got 5",
                     "fx.json:4:14: instantiation.shape.radius: must be > 0, got -1"}));
    // The same deeper down, and a key that is a path's brackets.
    EXPECT_EQ(emitter_messages("{\"format\": \"mote.emitter\", \"version\": 1,\n"
                               " \"spawning\": {\"interval.durations[0]\": 1}}"),
              Lines{"fx.json:2:15: warning: spawning[\"interval.durations[0]\"]: unknown field, ignored, got 1"});
}

TEST(JsonMessages, MinusZeroInAWholeNumberFieldIsShownAsWritten) {
    EXPECT_EQ(emitter_messages("{\"format\": \"mote.emitter\", \"version\": 1,\n \"seed\": -0}"),
              Lines{"fx.json:2:10: seed: must be a whole number in [0, 18446744073709551615], got -0"});
}

TEST(JsonMessages, PastTheCapTheFirstMessagesInFileOrderAreKept) {
    // Unknown fields are reported after every type error, though they come
    // first in the file: the messages kept are still the file's first ones.
    std::string text = "{\"format\": \"mote.emitter\", \"version\": 1,\n";
    for (int k = 0; k < 1500; ++k) text += " \"unknown_" + std::to_string(k) + "\": 1,\n";
    text += " \"seed\": \"x\"}";
    const Lines found = emitter_messages(text);
    ASSERT_EQ(found.size(), kMaxDiagnostics + 1);
    EXPECT_EQ(found.front(), "fx.json:2:2: warning: unknown_0: unknown field, ignored, got 1");
    EXPECT_EQ(found[kMaxDiagnostics - 1], "fx.json:1001:2: warning: unknown_999: unknown field, ignored, got 1");
    EXPECT_EQ(found.back(), "fx.json: 501 more problems not shown");
}

}  // namespace
}  // namespace mote::io
