// Every error a JSON emitter file can give (docs/file-format.md, "Errors"),
// with its exact message: file, line, column, path, rule and value found.

#include <gtest/gtest.h>

#include "mote/io/emitter_file.hpp"
#include "mote/version.hpp"

namespace mote::io {
namespace {

std::vector<std::string> messages(const std::string& text, ReadOptions options = {}) {
    const Loaded<EmitterDesc> loaded = read_emitter_json(text, "fx.json", options);
    EXPECT_EQ(loaded.ok(), !loaded.has_errors());
    std::vector<std::string> out;
    for (const Diagnostic& d : loaded.diagnostics) out.push_back(d.message());
    return out;
}

using Lines = std::vector<std::string>;

// A file whose body is `body` (at line 2).
std::string file(const std::string& body) { return "{\"format\": \"mote.emitter\", \"version\": 1,\n" + body + "}"; }

TEST(EmitterErrors, Header) {
    EXPECT_EQ(messages("[1]"), Lines{"fx.json:1:1: the file must hold a JSON object, got [1]"});
    EXPECT_EQ(messages("{}"), (Lines{"fx.json:1:1: format: is missing; it must be \"mote.emitter\"",
                                     "fx.json:1:1: version: is missing; it must be a whole number from 1 to 7"}));
    EXPECT_EQ(messages(R"({"format": "mote.scene", "version": 1})"),
              Lines{"fx.json:1:12: format: must be \"mote.emitter\", got \"mote.scene\""});
    EXPECT_EQ(messages(R"({"format": "mote.emitter", "version": "1"})"),
              Lines{"fx.json:1:39: version: must be a whole number from 1 to 7, got \"1\""});
    EXPECT_EQ(messages(R"({"format": "mote.emitter", "version": 0})"),
              Lines{"fx.json:1:39: version: must be at least 1, got 0"});
    EXPECT_EQ(messages(R"({"format": "mote.emitter", "version": 8, "playback": 5})"),
              Lines{"fx.json:1:39: version: must be at most 7, the newest version this build of Mote reads, got 8"});
    // Version 5's "generator" says what wrote the file; any string reads, nothing else.
    EXPECT_EQ(messages(R"({"format": "mote.emitter", "version": 5, "generator": 5})"),
              Lines{"fx.json:1:55: generator: must be a string of at most 256 characters: the program that wrote the "
                    "file, got 5"});
    EXPECT_EQ(messages(R"({"format": "mote.emitter", "version": 5, "generator": "houdini 20"})"), Lines{});
    const Loaded<EmitterFile> named =
        read_emitter_file_json(R"({"format": "mote.emitter", "version": 5, "generator": "houdini 20"})", "fx.json");
    ASSERT_TRUE(named.ok());
    EXPECT_EQ(named.generator, "houdini 20");
    // Writers name this build, after the version; migration keeps a file's own out of the way.
    const std::string written = write_emitter_json(EmitterDesc{});
    EXPECT_NE(written.find("\"version\": 7,\n  \"generator\": \"mote " + std::string(kVersion) + "\""),
              std::string::npos)
        << written;
}

TEST(EmitterErrors, Syntax) {
    EXPECT_EQ(messages("{\"format\": \"mote.emitter\",\n \"version\": 1,,}"),
              Lines{"fx.json:2:15: syntax error while parsing object key - unexpected ','; expected string literal"});
}

TEST(EmitterErrors, Types) {
    EXPECT_EQ(messages(file(R"( "playback": 3)")), Lines{"fx.json:2:14: playback: must be an object, got 3"});
    EXPECT_EQ(messages(file(R"( "playback": {"duration": "5"})")),
              Lines{"fx.json:2:27: playback.duration: must be a number, got \"5\""});
    EXPECT_EQ(messages(file(R"( "playback": {"loop": 1})")),
              Lines{"fx.json:2:23: playback.loop: must be true or false, got 1"});
    EXPECT_EQ(messages(file(R"( "spawning": {"mode": "flw"})")),
              Lines{"fx.json:2:23: spawning.mode: must be one of \"single\", \"burst\", \"flow\", got \"flw\""});
    EXPECT_EQ(messages(file(R"( "spawning": {"max_particles": -1, "count": 1.5})")),
              (Lines{"fx.json:2:32: spawning.max_particles: must be a whole number in [0, 4294967295], got -1",
                     "fx.json:2:45: spawning.count: must be a whole number in [0, 4294967295], got 1.5"}));
    EXPECT_EQ(messages(file(R"( "seed": -2)")),
              Lines{"fx.json:2:10: seed: must be a whole number in [0, 18446744073709551615], got -2"});
    EXPECT_EQ(messages(file(R"( "instantiation": {"shape": {"position": [1, 2], "box_size": [1, null, 3]}})")),
              (Lines{"fx.json:2:42: instantiation.shape.position: must be an array of 3 numbers, got [1,2]",
                     "fx.json:2:66: instantiation.shape.box_size[1]: must be a number, got null"}));
    EXPECT_EQ(messages(file(R"( "instantiation": {"shape": {"orientation": {"w": 1}}})")),
              Lines{"fx.json:2:45: instantiation.shape.orientation: must be an array of 3 angles in degrees (x, y, z), "
                    "got {\"w\":1}"});
}

TEST(EmitterErrors, FixedOrRandomValues) {
    EXPECT_EQ(
        messages(file(R"( "physics": {"collider": {"mass": "heavy"}})")),
        Lines{"fx.json:2:35: physics.collider.mass: must be a number, {\"value\": x} or {\"min\": a, \"max\": b}, "
              "got \"heavy\""});
    EXPECT_EQ(messages(file(R"( "physics": {"collider": {"mass": {"value": 1, "min": 0}}})")),
              Lines{"fx.json:2:35: physics.collider.mass: must give either \"value\" or \"min\" and \"max\", not both, "
                    "got {\"value\":1,\"min\":0}"});
    EXPECT_EQ(messages(file(R"( "physics": {"collider": {"mass": {"min": 0}}})")),
              Lines{"fx.json:2:35: physics.collider.mass: must give both \"min\" and \"max\", got {\"min\":0}"});
    EXPECT_EQ(messages(file(R"( "physics": {"collider": {"mass": {"min": 0, "max": true}}})")),
              Lines{"fx.json:2:53: physics.collider.mass.max: must be a number, got true"});
}

TEST(EmitterErrors, Limits) {
    std::string many = "[";
    for (int k = 0; k < 1025; ++k) many += k > 0 ? ",0" : "0";
    many += "]";
    EXPECT_EQ(messages(file(" \"spawning\": {\"interval\": {\"durations\": " + many + "}}")),
              Lines{"fx.json:2:41: spawning.interval.durations: must hold at most 1024 values, got 1025 values"});
}

TEST(EmitterErrors, UnknownAndDuplicateFields) {
    EXPECT_EQ(messages(file(R"( "playback": {"loop": true, "loop": false, "lop": 1})")),
              (Lines{"fx.json:2:29: playback.loop: duplicate key",
                     "fx.json:2:44: warning: playback.lop: unknown field, ignored, got 1"}));
}

TEST(EmitterErrors, ValidationProblemsPointAtTheValue) {
    EXPECT_EQ(messages(file(" \"physics\": {\"collider\": {\"type\": \"sphere\",\n"
                            "   \"radius\": {\"value\": -1}, \"restitution\": {\"min\": 0.9, \"max\": 0.1}}}")),
              (Lines{"fx.json:3:24: physics.collider.radius.value: must be > 0, got -1",
                     "fx.json:3:44: physics.collider.restitution: min must be <= max, got min 0.9, max 0.1"}));
    // A bare number stands for {"value": x}: the message points at the number.
    EXPECT_EQ(messages(file(" \"playback\": {\"duration\": -2}")),
              Lines{"fx.json:2:27: playback.duration: must be > 0, got -2"});
    // A rule broken by a default points at the object that left it out.
    EXPECT_EQ(messages(file(" \"instantiation\": {\"shape\": {\"type\": \"ring\", \"radius\": 0.05}}")),
              Lines{"fx.json:2:29: instantiation.shape.ring_width: must be in [0, 0.1], got 0.2"});
    EXPECT_EQ(messages(file(" \"spawning\": {\"interval\": {\"mode\": \"custom\", \"durations\": [1, -1, 2]}}")),
              (Lines{"fx.json:2:59: spawning.interval.durations: must hold an even number (2 to 1024) of on, off "
                     "durations, got 3 values",
                     "fx.json:2:63: spawning.interval.durations[1]: must be >= 0, got -1"}));
}

TEST(EmitterErrors, EveryProblemIsReportedAtOnce) {
    const Lines found =
        messages(file(" \"playback\": {\"duration\": \"x\", \"start_delay\": -1},\n"
                      " \"spawning\": {\"mode\": 7, \"rate\": -5},\n"
                      " \"space\": {\"inherit\": true}"));
    EXPECT_EQ(found, (Lines{"fx.json:2:27: playback.duration: must be a number, got \"x\"",
                            "fx.json:2:47: playback.start_delay: must be >= 0, got -1",
                            "fx.json:3:23: spawning.mode: must be one of \"single\", \"burst\", \"flow\", got 7",
                            "fx.json:3:34: spawning.rate: must be in [0, 1000000000], got -5",
                            "fx.json:4:12: warning: space.inherit: unknown field, ignored, got true"}));
}

TEST(EmitterErrors, LoadingAMissingFile) {
    const Loaded<EmitterDesc> loaded = load_emitter("/nonexistent/fx.emitter.json");
    ASSERT_FALSE(loaded.ok());
    ASSERT_EQ(loaded.diagnostics.size(), 1u);
    EXPECT_EQ(loaded.diagnostics[0].message(),
              "/nonexistent/fx.emitter.json: cannot read the file: No such file or directory");
}

}  // namespace
}  // namespace mote::io
