#include "script.hpp"

#include "editor_test_support.hpp"

namespace mote::editor {
namespace {

TEST(Script, ParsesTheSmokeTestsSequence) {
    const ParsedScript script = parse_script("screenshot before.png; play; frames 120\nscreenshot after.png;quit");
    ASSERT_TRUE(script.ok()) << script.error;
    ASSERT_EQ(script.commands.size(), 5u);
    EXPECT_EQ(script.commands[0].kind, ScriptCommand::Kind::screenshot);
    EXPECT_EQ(script.commands[0].text, "before.png");
    EXPECT_EQ(script.commands[2].kind, ScriptCommand::Kind::frames);
    EXPECT_EQ(script.commands[2].count, 120u);
    EXPECT_EQ(script.commands[4].kind, ScriptCommand::Kind::quit);
    EXPECT_EQ(describe(script.commands[2]), "frames 120");
}

TEST(Script, EveryCommandReadsBack) {
    const ParsedScript script = parse_script(
        "play; pause; stop; frames 3; seek 1.5; select my emitter; screenshot a b.png; save; save x.scene.json; "
        "open y.scene.json; undo; redo; quit");
    ASSERT_TRUE(script.ok()) << script.error;
    EXPECT_EQ(script.commands.size(), 13u);
    EXPECT_EQ(script.commands[4].seconds, 1.5);
    EXPECT_EQ(script.commands[5].text, "my emitter");
    EXPECT_EQ(script.commands[6].text, "a b.png");
    EXPECT_EQ(script.commands[7].text, "");
    std::string joined;
    for (const ScriptCommand& c : script.commands) joined += describe(c) + ";";
    const ParsedScript again = parse_script(joined);
    ASSERT_TRUE(again.ok()) << again.error;
    EXPECT_EQ(again.commands.size(), 13u);
}

TEST(Script, ColliderCommandsReadBack) {
    const ParsedScript script = parse_script(
        "add_collider capsule; select_collider the floor; edit_collider position 1 2 3; duplicate_collider; "
        "delete_collider");
    ASSERT_TRUE(script.ok()) << script.error;
    ASSERT_EQ(script.commands.size(), 5u);
    EXPECT_EQ(script.commands[0].kind, ScriptCommand::Kind::add_collider);
    EXPECT_EQ(script.commands[1].text, "the floor");
    EXPECT_EQ(script.commands[2].text, "position 1 2 3");
    EXPECT_EQ(describe(script.commands[2]), "edit_collider position 1 2 3");
    EXPECT_EQ(script.commands[4].kind, ScriptCommand::Kind::delete_collider);
    EXPECT_EQ(parse_script("edit_collider").error, "command 1 \"edit_collider\": expects an argument");
    EXPECT_EQ(parse_script("delete_collider floor").error, "command 1 \"delete_collider floor\": takes no argument");
}

TEST(Script, ErrorsNameTheCommandAndTheRule) {
    EXPECT_EQ(parse_script("play; frames x").error, "command 2 \"frames x\": expects a whole number of frames > 0");
    EXPECT_EQ(parse_script("frames 0").error, "command 1 \"frames 0\": expects a whole number of frames > 0");
    EXPECT_EQ(parse_script("seek -1").error, "command 1 \"seek -1\": expects seconds >= 0");
    EXPECT_EQ(parse_script("screenshot").error, "command 1 \"screenshot\": expects an argument");
    EXPECT_EQ(parse_script("play now").error, "command 1 \"play now\": takes no argument");
    EXPECT_NE(parse_script("jump").error.find("command 1 \"jump\": is not a command"), std::string::npos);
    EXPECT_TRUE(parse_script("jump").commands.empty());
    EXPECT_TRUE(parse_script(" ; \n ;").ok());
}

}  // namespace
}  // namespace mote::editor
