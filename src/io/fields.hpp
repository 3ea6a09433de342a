#pragma once
// The one list of what a file stores, field by field, in file order. Every
// encoder and decoder (JSON and binary, read and write) walks these
// describe() functions with its own visitor, so the formats cannot drift
// apart and a new field is one line here (plus docs, schema and a version).
//
// A visitor provides:
//   field(name, value)   a plain value or a nested described struct
//   angle(name, float)   radians in code, degrees in JSON files
//   since(version)       whether the fields a version added are there: always
//                        when writing and in JSON (a migration or the
//                        defaults fill them in), in binary only from that
//                        version on

#include <concepts>
#include <type_traits>

#include "mote/emitter_desc.hpp"
#include "mote/scene.hpp"

namespace mote::io::detail {

/// T is U or const U: one describe() serves readers and writers.
template <typename T, typename U>
concept Like = std::same_as<std::remove_const_t<T>, U>;

template <typename V, Like<Playback> T>
void describe(V& v, T& p) {
    v.field("loop", p.loop);
    v.field("duration", p.duration);
    v.field("start_delay", p.start_delay);
    v.field("time_multiplier", p.time_multiplier);
    v.field("start_on_play", p.start_on_play);
}

template <typename V, Like<SpawnInterval> T>
void describe(V& v, T& i) {
    v.field("mode", i.mode);
    v.field("on", i.on);
    v.field("off", i.off);
    v.field("durations", i.durations);
    v.field("offset", i.offset);
}

template <typename V, Like<Spawning> T>
void describe(V& v, T& s) {
    v.field("max_particles", s.max_particles);
    v.field("mode", s.mode);
    v.field("count", s.count);
    v.field("burst_period", s.burst_period);
    v.field("rate", s.rate);
    v.field("interval", s.interval);
}

template <typename V, Like<Lifetime> T>
void describe(V& v, T& l) {
    v.field("mode", l.mode);
    v.field("value", l.value);
    v.field("min", l.min);
    v.field("max", l.max);
}

template <typename V, Like<SpawnShape> T>
void describe(V& v, T& s) {
    v.field("type", s.type);
    v.field("position", s.position);
    v.field("orientation", s.orientation);
    v.field("normal", s.normal);
    v.field("radius", s.radius);
    v.field("ring_width", s.ring_width);
    v.field("thickness", s.thickness);
    v.field("box_size", s.box_size);
}

template <typename V, Like<Vec3Value> T>
void describe(V& v, T& value) {
    v.field("x", value.x);
    v.field("y", value.y);
    v.field("z", value.z);
}

template <typename V, Like<InitialVelocity> T>
void describe(V& v, T& i) {
    v.field("mode", i.mode);
    v.field("fixed", i.fixed);
    v.field("per_axis", i.per_axis);
}

template <typename V, Like<Instantiation> T>
void describe(V& v, T& i) {
    v.field("lifetime", i.lifetime);
    v.field("shape", i.shape);
    v.field("velocity", i.velocity);
}

template <typename V, Like<Space> T>
void describe(V& v, T& s) {
    v.field("space", s.space);
    v.field("inherit_velocity", s.inherit_velocity);
    v.field("inherit_factor", s.inherit_factor);
}

template <typename V, Like<Forces> T>
void describe(V& v, T& f) {
    v.field("mode", f.mode);
    v.field("gravity", f.gravity);
    v.field("wind", f.wind);
}

template <typename V, Like<Boundary> T>
void describe(V& v, T& b) {
    v.field("type", b.type);
    v.field("effect", b.effect);
    v.field("restitution", b.restitution);
    v.field("plane_normal", b.plane_normal);
    v.field("plane_distance", b.plane_distance);
    v.field("sphere_center", b.sphere_center);
    v.field("sphere_radius", b.sphere_radius);
    v.field("box_min", b.box_min);
    v.field("box_max", b.box_max);
    if (v.since(3)) {  // version 3: friction
        v.field("static_friction", b.static_friction);
        v.field("dynamic_friction", b.dynamic_friction);
    }
}

template <typename V, Like<Collider> T>
void describe(V& v, T& c) {
    v.field("type", c.type);
    v.field("mass", c.mass);
    v.field("radius", c.radius);
    v.field("restitution", c.restitution);
    v.field("inter_collisions", c.inter_collisions);
    v.field("point_contact_distance", c.point_contact_distance);
    if (v.since(2)) {  // version 2: world colliders
        v.field("layer_mask", c.layer_mask);
        v.field("static_friction", c.static_friction);
        v.field("dynamic_friction", c.dynamic_friction);
    }
    if (v.since(3)) {  // version 3: friction between particles
        v.field("friction_between_particles", c.friction_between_particles);
    } else {
        // Only a binary reader of an older file gets here (writers and JSON
        // readers are always at the current version): those had none.
        if constexpr (!std::is_const_v<T>) c.friction_between_particles = false;
    }
    if (v.since(4)) v.field("collision_group", c.collision_group);  // version 4: collision groups
}

template <typename V, Like<Physics> T>
void describe(V& v, T& p) {
    v.field("forces", p.forces);
    v.field("boundary", p.boundary);
    v.field("collider", p.collider);
}

template <typename V, Like<EventSettings> T>
void describe(V& v, T& e) {
    v.field("hits", e.hits);
    v.field("deaths", e.deaths);
    v.field("triggers", e.triggers);
    if (v.since(4)) v.field("contacts", e.contacts);  // version 4: particle-particle contacts
    v.field("hit_impulse_threshold", e.hit_impulse_threshold);
    v.field("capacity", e.capacity);
    v.field("volume_mask", e.volume_mask);
}

/// The emission part of an emitter file (the render part will sit beside
/// these fields under "render").
template <typename V, Like<EmitterDesc> T>
void describe(V& v, T& d) {
    v.field("playback", d.playback);
    v.field("spawning", d.spawning);
    v.field("instantiation", d.instantiation);
    v.field("space", d.space);
    v.field("physics", d.physics);
    v.field("seed", d.seed);
    if (v.since(3)) v.field("events", d.events);  // version 3: gameplay events
}

// Scenes ------------------------------------------------------------------

template <typename V, Like<SceneWorld> T>
void describe(V& v, T& w) {
    v.field("update_mode", w.update_mode);
    v.field("fixed_dt", w.fixed_dt);
    v.field("max_substeps", w.max_substeps);
    v.field("solver", w.solver);
    v.field("collision_iterations", w.collision_iterations);
    v.field("collision_substeps", w.collision_substeps);
    if (v.since(3)) {  // version 3: substeps for fast pairs
        v.field("max_collision_substeps", w.max_collision_substeps);
    } else {
        if constexpr (!std::is_const_v<T>) w.max_collision_substeps = 1;  // a binary file of before: never more
    }
    v.field("collision_scheme", w.collision_scheme);
    v.field("bounds_method", w.bounds_method);
    v.field("restitution_threshold", w.restitution_threshold);
    v.field("max_depenetration_speed", w.max_depenetration_speed);
    v.field("threads", w.threads);
}

template <typename V, Like<Transform> T>
void describe(V& v, T& t) {
    v.field("position", t.position);
    v.field("orientation", t.orientation);
}

template <typename V, Like<ParentMotion> T>
void describe(V& v, T& m) {
    v.field("type", m.type);
    v.field("center", m.center);
    v.field("radius", m.radius);
    v.angle("angular_speed", m.angular_speed);
    v.field("axis", m.axis);
    v.angle("phase", m.phase);
    v.field("from", m.from);
    v.field("to", m.to);
    v.field("period", m.period);
    v.field("ping_pong", m.ping_pong);
}

/// A world collider's shape and material, as a scene's colliders list holds them.
template <typename V, Like<ColliderDesc> T>
void describe(V& v, T& c) {
    v.field("shape", c.shape);
    v.field("radius", c.radius);
    v.field("half_height", c.half_height);
    v.field("half_extents", c.half_extents);
    v.field("kinematic", c.kinematic);
    v.field("restitution", c.restitution);
    v.field("static_friction", c.static_friction);
    v.field("dynamic_friction", c.dynamic_friction);
    v.field("layer", c.layer);
}

/// One of a scene's colliders: its name and transform, then its desc's
/// fields, then its scripted motion.
template <typename V, Like<SceneCollider> T>
void describe(V& v, T& c) {
    v.field("name", c.name);
    v.field("transform", c.transform);
    describe(v, c.collider);
    if (v.since(3)) v.field("motion", c.motion);  // version 3: scripted collider motion
}

/// A kill or trigger volume's shape, as a scene's volumes list holds them (version 3).
template <typename V, Like<VolumeDesc> T>
void describe(V& v, T& d) {
    v.field("kind", d.kind);
    v.field("shape", d.shape);
    v.field("radius", d.radius);
    v.field("half_height", d.half_height);
    v.field("half_extents", d.half_extents);
    v.field("layer", d.layer);
}

template <typename V, Like<SceneVolume> T>
void describe(V& v, T& s) {
    v.field("name", s.name);
    v.field("transform", s.transform);
    describe(v, s.volume);
}

/// A scene emitter's placement; its emitter (a path or an inline desc) is
/// stored differently by each format, after these fields.
template <typename V, Like<SceneEmitter> T>
void describe_placement(V& v, T& e) {
    v.field("name", e.name);
    v.field("transform", e.transform);
    v.field("velocity", e.velocity);
    v.field("motion", e.motion);
}

}  // namespace mote::io::detail

// The render settings' describe() must be declared before Described below:
// the concept finds overloads by ordinary lookup at this point.
#include "fields_render.hpp"

namespace mote::io::detail {

template <typename T>
concept Described = requires(T& t, int& visitor) {
    describe(visitor, t);
};

}  // namespace mote::io::detail
