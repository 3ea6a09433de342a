// Emitter files in JSON: defaults, round trips, the shape of the text.

#include <gtest/gtest.h>

#include "mote/io/angles.hpp"
#include "mote/io/emitter_file.hpp"
#include "mote/validate.hpp"

#include "json_value.hpp"
#include "random_desc.hpp"

namespace mote::io {
namespace {

ReadOptions unchecked() {
    ReadOptions o;
    o.validate = false;
    return o;
}

TEST(EmitterJson, MissingFieldsTakeTheirDefaults) {
    const Loaded<EmitterDesc> loaded = read_emitter_json(R"({"format": "mote.emitter", "version": 3})", "e.json");
    ASSERT_TRUE(loaded.ok()) << loaded.report();
    EXPECT_TRUE(loaded.diagnostics.empty());
    EXPECT_EQ(*loaded.value, EmitterDesc{});

    const Loaded<EmitterDesc> some = read_emitter_json(
        R"({"format": "mote.emitter", "version": 3, "physics": {"collider": {"type": "sphere"}}})", "e.json");
    ASSERT_TRUE(some.ok()) << some.report();
    EmitterDesc expected;
    expected.physics.collider.type = ColliderType::sphere;
    EXPECT_EQ(*some.value, expected);
}

TEST(EmitterJson, AnyDescSurvivesTheTripExactly) {
    testing::Random r(1);
    for (int k = 0; k < 300; ++k) {
        const EmitterDesc desc = testing::any_emitter(r);
        const std::string text = write_emitter_json(desc);
        const Loaded<EmitterDesc> back = read_emitter_json(text, "e.json", unchecked());
        ASSERT_TRUE(back.ok()) << back.report() << text;
        ASSERT_EQ(*back.value, desc) << text;
        ASSERT_EQ(write_emitter_json(*back.value), text);
    }
}

TEST(EmitterJson, ValidDescsLoadWithValidationOn) {
    testing::Random r(2);
    for (int k = 0; k < 300; ++k) {
        const EmitterDesc desc = testing::valid_emitter(r);
        ASSERT_TRUE(validate(desc).empty()) << validate(desc)[0].message();
        const Loaded<EmitterDesc> back = read_emitter_json(write_emitter_json(desc), "e.json");
        ASSERT_TRUE(back.ok()) << back.report();
        ASSERT_EQ(*back.value, desc);
    }
}

TEST(EmitterJson, EveryModeOfEveryEnumSurvives) {
    EmitterDesc d;
    for (int m = 0; m < 6; ++m) {
        d.spawning.mode = static_cast<SpawnMode>(m % 3);
        d.spawning.interval.mode = static_cast<IntervalMode>(m % 3);
        d.instantiation.lifetime.mode = static_cast<Lifetime::Mode>(m % 3);
        d.instantiation.shape.type = static_cast<ShapeType>(m);
        d.instantiation.velocity.mode = static_cast<InitialVelocity::Mode>(m % 3);
        d.space.space = static_cast<SimulationSpace>(m % 2);
        d.physics.forces.mode = static_cast<ForceMode>(m % 4);
        d.physics.boundary.type = static_cast<BoundaryType>(m % 4);
        d.physics.boundary.effect = static_cast<BoundaryEffect>(m % 2);
        d.physics.collider.type = static_cast<ColliderType>(m % 3);
        const Loaded<EmitterDesc> back = read_emitter_json(write_emitter_json(d), "e.json", unchecked());
        ASSERT_TRUE(back.ok()) << back.report();
        EXPECT_EQ(*back.value, d) << m;
    }
}

TEST(EmitterJson, WritesEnumsByNameAnglesInDegreesAndKeysInDeclarationOrder) {
    EmitterDesc d;
    d.spawning.mode = SpawnMode::burst;
    d.instantiation.shape.type = ShapeType::hollow_sphere;
    d.instantiation.shape.orientation = quat_from_euler_degrees({0.0f, 30.0f, -45.5f});
    d.physics.collider.radius = FloatValue::random(0.1f, 0.25f);
    const detail::Json j = detail::Json::parse(write_emitter_json(d));
    EXPECT_EQ(j["spawning"]["mode"], "burst");
    EXPECT_EQ(j["instantiation"]["shape"]["type"], "hollow_sphere");
    EXPECT_EQ(j["instantiation"]["shape"]["orientation"].dump(), "[0.0,30.0,-45.5]");
    EXPECT_EQ(j["physics"]["collider"]["radius"].dump(), R"({"min":0.1,"max":0.25})");
    EXPECT_EQ(j["physics"]["collider"]["mass"].dump(), R"({"value":1.0})");
    std::vector<std::string> keys;
    for (const auto& [key, value] : j.items()) keys.push_back(key);
    EXPECT_EQ(keys, (std::vector<std::string>{"format", "version", "generator", "playback", "spawning", "instantiation",
                                              "space", "physics", "seed", "events"}));
}

TEST(EmitterJson, FloatsAreWrittenShortestAndReadExactly) {
    EmitterDesc d;
    d.playback.duration = 0.1f;
    d.spawning.rate = 1.0f / 3.0f;
    d.physics.forces.gravity = 1e-45f;  // the smallest subnormal
    const std::string text = write_emitter_json(d);
    EXPECT_NE(text.find("\"duration\": 0.1,"), std::string::npos) << text;
    EXPECT_NE(text.find("\"rate\": 0.33333334,"), std::string::npos) << text;
    const Loaded<EmitterDesc> back = read_emitter_json(text, "e.json", unchecked());
    ASSERT_TRUE(back.ok());
    EXPECT_EQ(back.value->spawning.rate, 1.0f / 3.0f);
    EXPECT_EQ(back.value->physics.forces.gravity, 1e-45f);
}

TEST(EmitterJson, AcceptsABareNumberForAFixedValue) {
    const Loaded<EmitterDesc> loaded = read_emitter_json(
        R"({"format": "mote.emitter", "version": 1, "physics": {"collider": {"mass": 2.5, "radius": {"value": 0.5}}}})",
        "e.json");
    ASSERT_TRUE(loaded.ok()) << loaded.report();
    EXPECT_EQ(loaded.value->physics.collider.mass, FloatValue::fixed(2.5f));
    EXPECT_EQ(loaded.value->physics.collider.radius, FloatValue::fixed(0.5f));
}

TEST(EmitterJson, UnknownFieldsWarnOrFailWhenStrict) {
    const std::string text =
        "{\"format\": \"mote.emitter\", \"version\": 1,\n \"playback\": {\"lop\": true},\n \"rendr\": {}}";
    const Loaded<EmitterDesc> loose = read_emitter_json(text, "e.json");
    ASSERT_TRUE(loose.ok());
    ASSERT_EQ(loose.diagnostics.size(), 2u);
    EXPECT_EQ(loose.diagnostics[0].message(), "e.json:2:15: warning: playback.lop: unknown field, ignored, got true");
    EXPECT_EQ(loose.diagnostics[1].message(), "e.json:3:2: warning: rendr: unknown field, ignored, got {}");

    ReadOptions strict;
    strict.strict = true;
    const Loaded<EmitterDesc> refused = read_emitter_json(text, "e.json", strict);
    EXPECT_FALSE(refused.ok());
    ASSERT_EQ(refused.diagnostics.size(), 2u);
    EXPECT_EQ(refused.diagnostics[0].message(), "e.json:2:15: playback.lop: unknown field, got true");
}

}  // namespace
}  // namespace mote::io
