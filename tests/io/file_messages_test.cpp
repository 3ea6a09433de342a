// Messages about binary files, referenced files and written angles that
// said the wrong thing (issue 12, item 9), read through the public API.

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "mote/io/angles.hpp"
#include "mote/io/emitter_file.hpp"
#include "mote/io/resource_cache.hpp"
#include "mote/io/scene_file.hpp"

#include "binary_header.hpp"
#include "temp_folder.hpp"

namespace mote::io {
namespace {

using Lines = std::vector<std::string>;

Lines lines(const std::vector<Diagnostic>& diagnostics) {
    Lines out;
    for (const Diagnostic& d : diagnostics) out.push_back(d.message());
    return out;
}

TEST(FileMessages, ANonFiniteValueInABinaryFileIsReportedOnce) {
    EmitterDesc desc;
    desc.instantiation.lifetime.value = std::numeric_limits<float>::quiet_NaN();  // fixed: finite, then > 0
    desc.physics.boundary.type = BoundaryType::sphere;
    desc.physics.boundary.sphere_radius = std::numeric_limits<float>::infinity();  // finite, then > 0
    EXPECT_EQ(lines(decode_emitter(encode_emitter(desc), "e.bin").diagnostics),
              (Lines{"e.bin: instantiation.lifetime.value: must be finite, got nan",
                     "e.bin: physics.boundary.sphere_radius: must be finite, got inf"}));
}

TEST(FileMessages, ALoopOfSymbolicLinksIsNamedAsSuch) {
    const testing::TempFolder folder;
    std::filesystem::create_symlink("b.emitter.json", folder.path() / "a.emitter.json");
    std::filesystem::create_symlink("a.emitter.json", folder.path() / "b.emitter.json");
    testing::write_text(folder.path() / "s.scene.json",
                        "{\"format\": \"mote.scene\", \"version\": 1, \"emitters\": [\n"
                        "  {\"emitter\": \"a.emitter.json\"}]}");
    ResourceCache cache;
    const Loaded<SceneDesc> scene = load_scene(folder.path() / "s.scene.json", cache);
    EXPECT_EQ(lines(scene.diagnostics),
              Lines{(folder.path() / "s.scene.json").string() +
                    ":2:15: emitters[0].emitter: cannot read \"a.emitter.json\": Too many levels of symbolic links"});
}

TEST(FileMessages, TrailingBytesInABinaryFileAreTrailingBytes) {
    const std::string emitter = encode_emitter(EmitterDesc{}).substr(detail::kHeaderSize);
    for (const std::string& junk : {std::string("\x07xyz"), std::string(1, '\0')}) {
        const std::string payload = emitter + junk;
        EXPECT_EQ(lines(decode_emitter(detail::wrap_payload(detail::emitter_kind(), payload), "e.bin").diagnostics),
                  Lines{"e.bin: trailing bytes: the payload ends " + std::to_string(junk.size()) +
                        " bytes early (at byte " + std::to_string(detail::kHeaderSize + emitter.size()) + ")"});
    }
    SceneDesc one;
    one.emitters.push_back({});
    one.emitters[0].emitter = std::make_shared<EmitterDesc>();
    const std::string scene = encode_scene(one).substr(detail::kHeaderSize);
    for (const std::string& junk : {std::string("\x07xyzwvut"), std::string("\0\0", 2)}) {
        const std::string payload = scene + junk;
        EXPECT_EQ(lines(decode_scene(detail::wrap_payload(detail::scene_kind(), payload), "s.bin").diagnostics),
                  Lines{"s.bin: trailing bytes: the payload ends " + std::to_string(junk.size()) +
                        " bytes early (at byte " + std::to_string(detail::kHeaderSize + scene.size()) + ")"});
    }
}

TEST(FileMessages, WrittenOrientationsAreNeverMinus180) {
    // Documented range: x and z in (-180, 180]. Every multiple of 15 degrees
    // (and so every -180 a file can hold) is written in it, as the same rotation.
    for (float x = -180.0f; x <= 180.0f; x += 15.0f) {
        for (float y = -90.0f; y <= 90.0f; y += 15.0f) {
            for (float z = -180.0f; z <= 180.0f; z += 15.0f) {
                const quat q = quat_from_euler_degrees({x, y, z});
                const vec3 written = euler_degrees_from_quat(q);
                ASSERT_GT(written.x, -180.0f) << x << " " << y << " " << z;
                ASSERT_GT(written.z, -180.0f) << x << " " << y << " " << z;
                ASSERT_GE(written.y, -90.0f);
                ASSERT_LE(written.y, 90.0f);
                const quat back = quat_from_euler_degrees(written);
                ASSERT_NEAR(std::abs(glm::dot(back, q)), 1.0f, 1e-6f) << x << " " << y << " " << z;
            }
        }
    }
    EmitterDesc desc;
    desc.instantiation.shape.orientation = quat_from_euler_degrees({-180.0f, 0.0f, -180.0f});
    EXPECT_EQ(write_emitter_json(desc).find("-180"), std::string::npos);
}

}  // namespace
}  // namespace mote::io
