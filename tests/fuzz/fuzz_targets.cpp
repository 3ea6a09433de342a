#include "fuzz_targets.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <string_view>

#include "mote/io/emitter_file.hpp"
#include "mote/io/hash.hpp"
#include "mote/io/look_file.hpp"
#include "mote/io/scene_file.hpp"
#include "mote/io/snapshot_file.hpp"

namespace mote::io::fuzz {
namespace {

// A broken promise names its line before it stops the fuzzer, so that a
// crash file from CI says which promise it broke.
// (A macro for the line: clang 14 has no std::source_location.)
void require_at(bool promise, int line) {
    if (promise) return;
    std::fprintf(stderr, "fuzz promise broken at fuzz_targets.cpp:%d\n", line);
    __builtin_trap();
}
#define require(promise) require_at((promise), __LINE__)

std::string_view text(const std::uint8_t* data, std::size_t size) {
    return {reinterpret_cast<const char*>(data), size};
}

ReadOptions with(bool strict, bool validate) {
    ReadOptions o;
    o.strict = strict;
    o.validate = validate;
    return o;
}

// Orientations are written as Euler degrees: a quaternion that no short
// triple gives back exactly returns as the same rotation, not the same bits.
bool same_rotation(quat a, quat b) { return std::abs(std::abs(glm::dot(a, b)) - 1.0f) < 1e-5f; }

bool same_desc(EmitterDesc a, const EmitterDesc& b) {
    if (!same_rotation(a.instantiation.shape.orientation, b.instantiation.shape.orientation)) return false;
    a.instantiation.shape.orientation = b.instantiation.shape.orientation;
    return a == b;
}

bool same_scene(SceneDesc a, const SceneDesc& b) {
    if (a.emitters.size() != b.emitters.size()) return false;
    for (std::size_t k = 0; k < a.emitters.size(); ++k) {
        SceneEmitter& x = a.emitters[k];
        const SceneEmitter& y = b.emitters[k];
        if (!same_rotation(x.transform.orientation, y.transform.orientation)) return false;
        x.transform.orientation = y.transform.orientation;
        if (x.emitter != nullptr && y.emitter != nullptr) {
            if (!same_desc(*x.emitter, *y.emitter)) return false;
            x.emitter = y.emitter;
        }
    }
    return a == b;
}

// The input with its header's payload size and checksum made right, so the
// fuzzer reaches the payload decoders instead of stopping at the CRC.
std::string with_fixed_header(std::string_view bytes) {
    std::string fixed(bytes);
    if (fixed.size() < 32) return fixed;
    const std::uint64_t size = fixed.size() - 32;
    const std::uint32_t crc = crc32(std::string_view(fixed).substr(32));
    for (int k = 0; k < 8; ++k) fixed[16 + k] = static_cast<char>(size >> (8 * k));
    for (int k = 0; k < 4; ++k) fixed[24 + k] = static_cast<char>(crc >> (8 * k));
    return fixed;
}

// The version in a binary file's header (offset 8, little-endian).
std::uint32_t header_version(std::string_view bytes) {
    if (bytes.size() < 12) return 0;
    std::uint32_t v = 0;
    for (int k = 0; k < 4; ++k) v |= std::uint32_t(static_cast<unsigned char>(bytes[8 + k])) << (8 * k);
    return v;
}

// Any path names the default emitter: the fuzzer never touches the disk.
ResolvedEmitter default_emitter(const std::string&) { return {std::make_shared<EmitterDesc>(), {}, {}}; }

constexpr Target kTargets[] = {
    {"emitter_json", emitter_json}, {"scene_json", scene_json},           {"emitter_binary", emitter_binary},
    {"scene_binary", scene_binary}, {"snapshot_binary", snapshot_binary}, {"snapshot_resume", snapshot_resume},
    {"look_json", look_json},       {"look_binary", look_binary},
};

}  // namespace

void emitter_json(const std::uint8_t* data, std::size_t size) {
    for (const bool validate : {true, false}) {
        const Loaded<EmitterDesc> loaded = read_emitter_json(text(data, size), "fuzz.json", with(!validate, validate));
        require(loaded.ok() == !loaded.has_errors());
        if (!loaded.ok()) continue;
        const Loaded<EmitterDesc> again =
            read_emitter_json(write_emitter_json(*loaded.value), "again.json", with(true, validate));
        require(again.ok() && again.diagnostics.empty() && same_desc(*again.value, *loaded.value));
    }
}

void scene_json(const std::uint8_t* data, std::size_t size) {
    for (const bool validate : {true, false}) {
        const Loaded<SceneDesc> loaded =
            read_scene_json(text(data, size), "fuzz.json", default_emitter, with(!validate, validate));
        require(loaded.ok() == !loaded.has_errors());
        if (!loaded.ok()) continue;
        const Loaded<SceneDesc> again =
            read_scene_json(write_scene_json(*loaded.value), "again.json", default_emitter, with(true, validate));
        require(again.ok() && again.diagnostics.empty() && same_scene(*again.value, *loaded.value));
    }
}

void emitter_binary(const std::uint8_t* data, std::size_t size) {
    for (const std::string& bytes : {std::string(text(data, size)), with_fixed_header(text(data, size))}) {
        for (const bool validate : {true, false}) {
            // The whole file, look included: the EmitterDesc-only reader drops
            // a "render" section, so only the file's encoder can give its bytes back.
            const Loaded<EmitterFile> loaded = decode_emitter_file(bytes, "fuzz.bin", with(false, validate));
            require(loaded.ok() == !loaded.has_errors());
            if (!loaded.ok()) continue;
            // An accepted file of the current version is canonical: encoding it
            // again gives its bytes. An older one is written in the current
            // version, which reads back as it.
            const std::string again = encode_emitter(*loaded.value);
            if (header_version(bytes) == kEmitterVersion) {
                require(again == bytes);
            } else {
                const Loaded<EmitterFile> reread = decode_emitter_file(again, "again.bin", with(false, validate));
                require(reread.ok() && encode_emitter(*reread.value) == again);
            }
        }
    }
}

void scene_binary(const std::uint8_t* data, std::size_t size) {
    for (const std::string& bytes : {std::string(text(data, size)), with_fixed_header(text(data, size))}) {
        for (const bool validate : {true, false}) {
            const Loaded<SceneDesc> loaded = decode_scene(bytes, "fuzz.bin", with(false, validate));
            require(loaded.ok() == !loaded.has_errors());
            if (!loaded.ok()) continue;
            const std::string again_bytes = encode_scene(*loaded.value);
            const Loaded<SceneDesc> again = decode_scene(again_bytes, "again.bin", with(false, validate));
            // Bytes, not ==: with validation off a NaN may come through, and NaN != NaN.
            require(again.ok() && encode_scene(*again.value) == again_bytes);
        }
    }
}

void look_json(const std::uint8_t* data, std::size_t size) {
    for (const bool validate : {true, false}) {
        const Loaded<render::RenderDesc> loaded =
            read_look_json(text(data, size), "fuzz.look.json", with(!validate, validate));
        require(loaded.ok() == !loaded.has_errors());
        if (!loaded.ok()) continue;
        // Text, not ==: with validation off a NaN may come through.
        const std::string written = write_look_json(*loaded.value);
        const Loaded<render::RenderDesc> again = read_look_json(written, "again.look.json", with(true, validate));
        require(again.ok() && again.diagnostics.empty() && write_look_json(*again.value) == written);
    }
}

void look_binary(const std::uint8_t* data, std::size_t size) {
    for (const std::string& bytes : {std::string(text(data, size)), with_fixed_header(text(data, size))}) {
        for (const bool validate : {true, false}) {
            const Loaded<render::RenderDesc> loaded = decode_look(bytes, "fuzz.look.bin", with(false, validate));
            require(loaded.ok() == !loaded.has_errors());
            if (!loaded.ok()) continue;
            // One version so far: an accepted file is canonical, but for the
            // header's generator word (outside the checksum), which names this build.
            const std::string again = encode_look(*loaded.value);
            require(again.size() == bytes.size() && again.substr(0, 28) == bytes.substr(0, 28) &&
                    again.substr(32) == bytes.substr(32));
        }
    }
}

void snapshot_binary(const std::uint8_t* data, std::size_t size) {
    for (const std::string& bytes : {std::string(text(data, size)), with_fixed_header(text(data, size))}) {
        const Loaded<Snapshot> loaded = decode_snapshot(bytes, "fuzz.bin", with(false, false));
        require(loaded.ok() == !loaded.has_errors());
        if (!loaded.ok()) continue;
        const std::string again_bytes = encode_snapshot(*loaded.value);
        const Loaded<Snapshot> again = decode_snapshot(again_bytes, "again.bin", with(false, false));
        require(again.ok() && encode_snapshot(*again.value) == again_bytes);
        // Restoring checks the state's consistency; it must refuse, not crash.
        if (validate(loaded.value->scene).empty()) (void)resume(*loaded.value);
    }
}

namespace {

// One input stays fast: a few frames of a few particles at modest quality.
constexpr int kResumeFrames = 3;
constexpr std::size_t kResumeParticles = 2048;
constexpr std::uint32_t kResumeQuality = 4;  // iterations, substeps, fixed steps per frame

bool small_enough(const Snapshot& s) {
    for (const EmitterState& e : s.state.emitters) {
        if (e.particles.x.size() > kResumeParticles) return false;
        if (e.desc != nullptr && e.desc->spawning.max_particles > kResumeParticles) return false;
        if (e.has_active && e.active.spawning.max_particles > kResumeParticles) return false;
    }
    return true;
}

bool has_nan(std::span<const float> column) {
    for (float v : column) {
        if (std::isnan(v)) return true;
    }
    return false;
}

bool has_nan(const ParticleView& p) {
    for (std::span<const float> column : {p.x, p.y, p.z, p.vx, p.vy, p.vz, p.birth_time}) {
        if (has_nan(column)) return true;
    }
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (std::isnan(p.lifetime[i]) || std::isnan(p.radius[i])) return true;
    }
    return false;
}

}  // namespace

void snapshot_resume(const std::uint8_t* data, std::size_t size) {
    const Loaded<Snapshot> loaded = decode_snapshot(with_fixed_header(text(data, size)), "fuzz.bin", with(false, true));
    require(loaded.ok() == !loaded.has_errors());
    if (!loaded.ok() || !small_enough(*loaded.value)) return;
    Snapshot snapshot = *loaded.value;
    SceneWorld& world = snapshot.scene.world;
    world.collision_iterations = std::min(world.collision_iterations, kResumeQuality);
    world.collision_substeps = std::min(world.collision_substeps, kResumeQuality);
    world.max_substeps = std::min(world.max_substeps, kResumeQuality);
    // What reading accepted resumes: the one set of rules (validate(Snapshot)).
    BuiltWorld built = resume(snapshot);
    require(built.problems.empty() && built.ids.size() == snapshot.scene.emitters.size());
    double time = snapshot.time;
    for (int frame = 0; frame < kResumeFrames; ++frame) {
        apply_motion(built.world, snapshot.scene, built.ids, time);
        apply_collider_motion(built.world, snapshot.scene, built.colliders, time + 1.0 / 60.0);
        built.world.step(1.0f / 60.0f);
        time += 1.0 / 60.0;
        for (const EmitterId id : built.ids) require(!has_nan(built.world.particles(id)));
    }
}

std::span<const Target> targets() { return kTargets; }

}  // namespace mote::io::fuzz
