// Positions of values in JSON text, and the limits checked while parsing.

#include "json_document.hpp"

#include <string>

#include <gtest/gtest.h>

#include "mote/io/limits.hpp"

namespace mote::io::detail {
namespace {

struct Parsed {
    std::optional<JsonDocument> doc;
    std::vector<Diagnostic> diagnostics;
};

Parsed parse(std::string_view text) {
    DiagnosticSink sink("t.json");
    Parsed p;
    p.doc = JsonDocument::parse(text, sink);
    p.diagnostics = sink.take();
    return p;
}

std::string at(Position p) { return std::to_string(p.line) + ":" + std::to_string(p.column); }

TEST(JsonDocument, FindsEveryValueAndKey) {
    const std::string text =
        "{\n"
        "  \"a\": 1,\n"
        "  \"b\": {\"c\": [10, 20,\n"
        "              {\"d\": \"x\"}]},\n"
        "  \"é\": true\n"
        "}\n";
    const Parsed p = parse(text);
    ASSERT_TRUE(p.doc) << p.diagnostics.size();
    const JsonDocument& d = *p.doc;
    EXPECT_EQ(at(d.value_position("")), "1:1");
    EXPECT_EQ(at(d.value_position("a")), "2:8");
    EXPECT_EQ(at(d.key_position("a")), "2:3");
    EXPECT_EQ(at(d.value_position("b")), "3:8");
    EXPECT_EQ(at(d.value_position("b.c")), "3:14");
    EXPECT_EQ(at(d.value_position("b.c[1]")), "3:19");
    EXPECT_EQ(at(d.value_position("b.c[2]")), "4:15");
    EXPECT_EQ(at(d.value_position("b.c[2].d")), "4:21");
    EXPECT_EQ(at(d.key_position("b.c[2].d")), "4:16");
    EXPECT_EQ(at(d.value_position("é")), "5:8");  // columns count characters, not bytes
}

TEST(JsonDocument, AMissingPathGivesItsNearestEnclosingValue) {
    const Parsed p = parse("{\"a\": {\n  \"b\": 1}}");
    ASSERT_TRUE(p.doc);
    EXPECT_EQ(at(p.doc->value_position("a.nothing.deeper")), "1:7");
    EXPECT_EQ(at(p.doc->value_position("a[4]")), "1:7");
    EXPECT_EQ(at(p.doc->value_position("zzz")), "1:1");
}

TEST(JsonDocument, StringsMayHoldBracketsQuotesAndEscapes) {
    const Parsed p = parse(R"({"a": "x]}\"{[", "b": [1], "c\"": 2})");
    ASSERT_TRUE(p.doc);
    EXPECT_EQ(at(p.doc->value_position("b[0]")), "1:24");
    EXPECT_EQ(at(p.doc->value_position("c\"")), "1:35");
}

TEST(JsonDocument, ReportsDuplicateKeysAtTheSecondOne) {
    const Parsed p = parse("{\"a\": 1,\n \"b\": {\"x\": 1, \"x\": 2},\n \"a\": 3}");
    ASSERT_EQ(p.diagnostics.size(), 2u);
    EXPECT_EQ(p.diagnostics[0].message(), "t.json:2:16: b.x: duplicate key");
    EXPECT_EQ(p.diagnostics[1].message(), "t.json:3:2: a: duplicate key");
}

TEST(JsonDocument, ReportsSyntaxErrorsWhereTheyAre) {
    Parsed p = parse("{\"a\": [1, 2,\n }");
    ASSERT_FALSE(p.doc);
    ASSERT_EQ(p.diagnostics.size(), 1u);
    EXPECT_EQ(p.diagnostics[0].message(),
              "t.json:2:2: syntax error while parsing value - unexpected '}'; expected '[', '{', or a literal");
    p = parse("{\"a\": 1e39}");
    ASSERT_EQ(p.diagnostics.size(), 1u);
    EXPECT_EQ(p.diagnostics[0].message(), "t.json:1:7: number overflow parsing '1e39'");
    p = parse("");
    ASSERT_EQ(p.diagnostics.size(), 1u);
    EXPECT_EQ(
        p.diagnostics[0].message(),
        "t.json:1:1: syntax error while parsing value - unexpected end of input; expected '[', '{', or a literal");
    p = parse("{} {}");
    ASSERT_EQ(p.diagnostics.size(), 1u);
    EXPECT_EQ(p.diagnostics[0].message(),
              "t.json:1:4: syntax error while parsing value - unexpected '{'; expected end of input");
}

TEST(JsonDocument, RefusesDeepNestingBeforeBuildingAnything) {
    std::string text(100000, '[');
    const Parsed p = parse(text);
    ASSERT_FALSE(p.doc);
    ASSERT_EQ(p.diagnostics.size(), 1u);
    EXPECT_EQ(p.diagnostics[0].message(), "t.json:1:65: nested deeper than 64 levels");
    std::string ok(64, '[');
    ok += std::string(64, ']');
    EXPECT_TRUE(parse(ok).doc);
}

TEST(JsonDocument, RefusesHugeStringsAndTooManyValues) {
    const Parsed p = parse("[\"" + std::string(30000, 'x') + "\"]");
    ASSERT_EQ(p.diagnostics.size(), 1u);
    EXPECT_EQ(p.diagnostics[0].message(), "t.json:1:2: string longer than 4096 characters");

    std::string many = "[";
    for (std::uint64_t k = 0; k <= kMaxJsonValues; ++k) many += "0,";
    many += "0]";
    const Parsed q = parse(many);
    ASSERT_FALSE(q.doc);
    ASSERT_EQ(q.diagnostics.size(), 1u);
    EXPECT_EQ(q.diagnostics[0].message(),
              "t.json:1:" + std::to_string(2 * kMaxJsonValues) + ": too many values: the limit is 8000000");
}

TEST(JsonDocument, AnObjectWithManyKeysIsFast) {
    std::string text = "{";
    for (int k = 0; k < 200000; ++k) text += "\"k" + std::to_string(k) + "\": 0,";
    text += "\"k0\": 1}";
    const Parsed p = parse(text);  // linear: nlohmann's own insert would take minutes
    ASSERT_TRUE(p.doc);
    ASSERT_EQ(p.diagnostics.size(), 1u);
    EXPECT_EQ(p.diagnostics[0].path, "k0");
    EXPECT_EQ(p.diagnostics[0].rule, "duplicate key");
}

}  // namespace
}  // namespace mote::io::detail
