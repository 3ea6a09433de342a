#pragma once
// What the sample files under tests/data/v<N>/ hold. make_samples wrote them
// once from these descs, each folder in its version; they are never
// rewritten, so that old files keep being read as they were. Version 2 added
// the fields marked so (v1's files were written before they existed).

#include <memory>

#include "mote/io/angles.hpp"
#include "mote/render/render_desc.hpp"
#include "mote/scene.hpp"

namespace mote::io::testing {

inline EmitterDesc sample_fountain() {
    EmitterDesc d;
    d.playback.duration = 4.0f;
    d.spawning.rate = 250.0f;
    d.spawning.max_particles = 5000;
    d.spawning.interval = {IntervalMode::custom, 1.0f, 1.0f, {0.5f, 0.25f, 1.0f, 0.25f}, 0.1f};
    d.instantiation.lifetime = {Lifetime::Mode::random, 1.5f, 1.0f, 2.5f};
    d.instantiation.shape.type = ShapeType::ring;
    d.instantiation.shape.radius = 0.5f;
    d.instantiation.shape.ring_width = 0.1f;
    d.instantiation.shape.orientation = quat_from_euler_degrees({15.0f, 30.0f, 0.0f});
    d.instantiation.velocity.mode = InitialVelocity::Mode::per_axis;
    d.instantiation.velocity.per_axis = {FloatValue::random(-0.5f, 0.5f), FloatValue::random(4.0f, 6.0f),
                                         FloatValue::random(-0.5f, 0.5f)};
    d.physics.boundary.type = BoundaryType::plane;
    d.physics.collider.type = ColliderType::sphere;
    d.physics.collider.radius = FloatValue::random(0.03f, 0.06f);
    d.physics.collider.inter_collisions = true;
    d.physics.collider.layer_mask = 0b101;      // version 2
    d.physics.collider.static_friction = 0.8f;  // version 2
    d.physics.collider.dynamic_friction = 0.7f;
    d.seed = 2024;
    d.events.hits = true;  // version 3
    d.events.deaths = true;
    d.events.hit_impulse_threshold = 0.5f;
    d.events.capacity = 256;
    d.events.volume_mask = 0b11;
    d.physics.collider.collision_group = 3;  // version 4
    d.events.contacts = true;
    return d;
}

inline EmitterDesc sample_sparks() {
    EmitterDesc d;
    d.spawning.mode = SpawnMode::burst;
    d.spawning.count = 40;
    d.spawning.burst_period = 0.5f;
    d.instantiation.shape.type = ShapeType::sphere;
    d.instantiation.shape.radius = 0.1f;
    d.space = {SimulationSpace::local, true, 0.75f};
    d.physics.forces = {ForceMode::gravity_and_wind, 9.81f, {1.5f, 0.0f, -0.5f}};
    return d;
}

/// Two instances of fountain.emitter.json (by path), one of sparks inline.
inline SceneDesc sample_scene() {
    auto fountain = std::make_shared<EmitterDesc>(sample_fountain());
    auto sparks = std::make_shared<EmitterDesc>(sample_sparks());
    SceneDesc s;
    s.world.update_mode = UpdateMode::fixed_time_step;
    s.world.solver = SolverKind::grid;
    s.world.threads = 2;
    s.emitters.push_back({"fountain left",
                          {{-2.0f, 0.0f, 0.0f}, quat_from_euler_degrees({0.0f, 0.0f, 10.0f})},
                          {},
                          {},
                          fountain,
                          "fountain.emitter.json"});
    s.emitters.push_back(
        {"fountain right", {{2.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f, 0.0f}}, {}, {}, fountain, "fountain.emitter.json"});
    SceneEmitter orbit{"sparks on a circle", {}, {}, {}, sparks, ""};
    orbit.motion.type = ParentMotion::Type::circle;
    orbit.motion.center = {0.0f, 1.0f, 0.0f};
    orbit.motion.radius = 3.0f;
    orbit.motion.angular_speed = radians_from_degrees(90.0f);
    s.emitters.push_back(orbit);
    SceneEmitter sweep{"sparks on a line", {}, {}, {}, sparks, ""};
    sweep.motion.type = ParentMotion::Type::line;
    sweep.motion.from = {-3.0f, 2.0f, 0.0f};
    sweep.motion.to = {3.0f, 2.0f, 0.0f};
    sweep.motion.period = 4.0f;
    s.emitters.push_back(sweep);
    // Version 2: world colliders.
    ColliderDesc floor;
    floor.shape = ColliderShape::plane;
    floor.layer = 2;
    s.colliders.push_back({"floor", floor, {{0.0f, -0.5f, 0.0f}, {1.0f, 0.0f, 0.0f, 0.0f}}, {}, ""});
    ColliderDesc post;
    post.shape = ColliderShape::capsule;
    post.radius = 0.25f;
    post.half_height = 1.0f;
    post.restitution = 0.6f;
    post.static_friction = 0.4f;
    post.dynamic_friction = 0.3f;
    s.colliders.push_back({"post", post, {{1.0f, 1.0f, 0.5f}, quat_from_euler_degrees({0.0f, 0.0f, 30.0f})}, {}, ""});
    // Version 3: a kinematic collider's scripted motion.
    ColliderDesc paddle;
    paddle.shape = ColliderShape::box;
    paddle.half_extents = {0.6f, 0.1f, 0.4f};
    paddle.kinematic = true;
    SceneCollider sweeping{"paddle", paddle, {{0.0f, 0.5f, 0.0f}, {1.0f, 0.0f, 0.0f, 0.0f}}, {}, ""};
    sweeping.motion.type = ParentMotion::Type::line;
    sweeping.motion.from = {-2.0f, 0.5f, 0.0f};
    sweeping.motion.to = {2.0f, 0.5f, 0.0f};
    sweeping.motion.period = 1.5f;
    s.colliders.push_back(sweeping);
    // Version 3: a heightfield, its grid inline (a mesh would need a mesh file beside the sample).
    ColliderDesc mound;
    mound.shape = ColliderShape::heightfield;
    mound.heightfield =
        make_heightfield(4, 3, 0.5f, 0.75f, {0.0f, 0.1f, 0.1f, 0.0f, 0.1f, 0.4f, 0.3f, 0.1f, 0.0f, 0.1f, 0.1f, 0.0f});
    mound.restitution = 0.1f;
    s.colliders.push_back({"mound", mound, {{-3.0f, -0.5f, 2.0f}, {1.0f, 0.0f, 0.0f, 0.0f}}, {}, ""});
    // Version 3: kill and trigger volumes.
    VolumeDesc goal;
    goal.half_extents = {0.5f, 0.25f, 0.5f};
    goal.layer = 1;
    s.volumes.push_back({"goal", goal, {{-2.0f, 0.5f, 0.0f}, quat_from_euler_degrees({0.0f, 45.0f, 0.0f})}});
    VolumeDesc drain;
    drain.kind = VolumeKind::kill;
    drain.shape = VolumeShape::capsule;
    drain.radius = 0.3f;
    drain.half_height = 0.2f;
    s.volumes.push_back({"drain", drain, {{2.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f, 0.0f}}});
    return s;
}

/// Version 6: the look of showcase.look.json and .bin, which
/// look_sparks.emitter.json and .bin name by path.
inline render::RenderDesc sample_look() {
    render::RenderDesc look;
    look.shape = render::ParticleShape::sphere;
    look.size.scale = vec3(0.5f, 0.5f, 1.0f);
    look.color.base = vec3(1.0f, 0.6f, 0.2f);
    look.opacity.curve.keys = {{0.0f, 1.0f}, {1.0f, 0.0f}};
    look.blending = render::Blending::alpha;
    return look;
}
inline constexpr const char* kSampleLookPath = "showcase.look.json";

/// The snapshot sample: the scene after this many 1/60 s frames of play.
inline constexpr int kSampleSnapshotFrames = 60;
/// Version 4: just before the snapshot the host moved the post (collider 1)
/// here (World::set_collider_transform); the snapshot keeps it there.
inline const Transform kSampleMovedPost{{1.5f, 1.0f, -0.5f}, {1.0f, 0.0f, 0.0f, 0.0f}};

}  // namespace mote::io::testing
