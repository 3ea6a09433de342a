#pragma once
// The one list of what a file stores, field by field, in file order. Every
// encoder and decoder (JSON and binary, read and write) walks these
// describe() functions with its own visitor, so the formats cannot drift
// apart and a new field is one line here (plus docs, schema and a version).
//
// A visitor provides:
//   field(name, value)   a plain value or a nested described struct
//   angle(name, float)   radians in code, degrees in JSON files (a FloatValue too)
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

template <typename V, Like<CurveKey> T>
void describe(V& v, T& k) {
    v.field("t", k.t);
    v.field("value", k.value);
}

template <typename V, Like<Curve> T>
void describe(V& v, T& c) {
    v.field("keys", c.keys);
}

template <typename V, Like<GradientKey> T>
void describe(V& v, T& k) {
    v.field("t", k.t);
    v.field("color", k.color);
}

template <typename V, Like<Gradient> T>
void describe(V& v, T& g) {
    v.field("keys", g.keys);
}

template <typename V, Like<Playback> T>
void describe(V& v, T& p) {
    v.field("loop", p.loop);
    v.field("duration", p.duration);
    v.field("start_delay", p.start_delay);
    v.field("time_multiplier", p.time_multiplier);
    v.field("start_on_play", p.start_on_play);
    if (v.since(7)) v.field("prewarm", p.prewarm);  // version 7
}

template <typename V, Like<SpawnInterval> T>
void describe(V& v, T& i) {
    v.field("mode", i.mode);
    v.field("on", i.on);
    v.field("off", i.off);
    v.field("durations", i.durations);
    v.field("offset", i.offset);
}

template <typename V, Like<Burst> T>
void describe(V& v, T& b) {
    v.field("time", b.time);
    v.field("count_min", b.count_min);
    v.field("count_max", b.count_max);
    v.field("cycles", b.cycles);
    v.field("interval", b.interval);
    v.field("probability", b.probability);
}

template <typename V, Like<Spawning> T>
void describe(V& v, T& s) {
    v.field("max_particles", s.max_particles);
    v.field("mode", s.mode);
    v.field("count", s.count);
    v.field("burst_period", s.burst_period);
    v.field("rate", s.rate);
    v.field("interval", s.interval);
    if (v.since(7)) {  // version 7: rate over distance, burst lists
        v.field("rate_over_distance", s.rate_over_distance);
        v.field("bursts", s.bursts);
    }
}

template <typename V, Like<Lifetime> T>
void describe(V& v, T& l) {
    v.field("mode", l.mode);
    v.field("value", l.value);
    v.field("min", l.min);
    v.field("max", l.max);
}

/// A mesh spawn shape's file and scale; the binary formats also store its
/// triangles (describe(SpawnShape), spawn_mesh_io.cpp), JSON files name the file only.
template <typename V, Like<MeshShape> T>
void describe(V& v, T& m) {
    v.field("path", m.path);
    v.field("scale", m.scale);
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
    if (v.since(7)) {  // version 7: cone, line and mesh, emit from
        v.field("emit_from", s.emit_from);
        v.angle("cone_angle", s.cone_angle);
        v.field("cone_length", s.cone_length);
        v.field("line_length", s.line_length);
        v.field("mesh", s.mesh);
        // Binary files carry a mesh shape's triangles after it (spawn_mesh_io.cpp);
        // other shapes' bytes are as before, and JSON names the file only.
        if constexpr (requires { v.spawn_mesh(s.mesh.geometry); }) {
            if (s.type == ShapeType::mesh) v.spawn_mesh(s.mesh.geometry);
        }
    }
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
    if (v.since(7)) {  // version 7: along the shape, randomize and spherize
        v.field("speed", i.speed);
        v.field("randomize", i.randomize);
        v.field("spherize", i.spherize);
    }
}

template <typename V, Like<Rotation> T>
void describe(V& v, T& r) {
    v.field("enabled", r.enabled);
    v.angle("angle", r.angle);  // FloatValues of angles: degrees in JSON
    v.angle("angular_velocity", r.angular_velocity);
    v.field("over_lifetime", r.over_lifetime);
}

template <typename V, Like<InitialSize> T>
void describe(V& v, T& s) {
    v.field("enabled", s.enabled);
    v.field("value", s.value);
}

template <typename V, Like<InitialColor> T>
void describe(V& v, T& c) {
    v.field("enabled", c.enabled);
    v.field("min", c.min);
    v.field("max", c.max);
}

template <typename V, Like<Instantiation> T>
void describe(V& v, T& i) {
    v.field("lifetime", i.lifetime);
    v.field("shape", i.shape);
    v.field("velocity", i.velocity);
    if (v.since(7)) {  // version 7: initial rotation, size and colour
        v.field("rotation", i.rotation);
        v.field("size", i.size);
        v.field("color", i.color);
    }
}

template <typename V, Like<Space> T>
void describe(V& v, T& s) {
    v.field("space", s.space);
    v.field("inherit_velocity", s.inherit_velocity);
    v.field("inherit_factor", s.inherit_factor);
}

template <typename V, Like<Drag> T>
void describe(V& v, T& d) {
    v.field("linear", d.linear);
    v.field("quadratic", d.quadratic);
    v.field("by_radius", d.by_radius);
}

template <typename V, Like<ForceFieldDesc> T>
void describe(V& v, T& f) {
    v.field("kind", f.kind);
    v.field("strength", f.strength);
    v.field("direction", f.direction);
    v.field("axis_pull", f.axis_pull);
    v.field("keep_orbit", f.keep_orbit);
    v.field("inverse_square", f.inverse_square);
    v.field("softening", f.softening);
    v.field("frequency", f.frequency);
    v.field("octaves", f.octaves);
    v.field("scroll", f.scroll);
    v.field("noise_seed", f.noise_seed);
    v.field("volume", f.volume);
    v.field("radius", f.radius);
    v.field("half_height", f.half_height);
    v.field("half_extents", f.half_extents);
    v.field("falloff", f.falloff);
    v.field("falloff_start", f.falloff_start);
    v.field("layer", f.layer);
}

template <typename V, Like<VelocityOverLifetime> T>
void describe(V& v, T& m) {
    v.field("enabled", m.enabled);
    v.field("linear", m.linear);
    v.field("linear_curve", m.linear_curve);
    v.field("local", m.local);
    v.field("speed_modifier", m.speed_modifier);
}

template <typename V, Like<LimitVelocity> T>
void describe(V& v, T& m) {
    v.field("enabled", m.enabled);
    v.field("speed", m.speed);
    v.field("over_lifetime", m.over_lifetime);
    v.field("dampen", m.dampen);
}

template <typename V, Like<Forces> T>
void describe(V& v, T& f) {
    v.field("mode", f.mode);
    v.field("gravity", f.gravity);
    v.field("wind", f.wind);
    if (v.since(7)) {  // version 7: motion authoring
        v.field("gravity_direction", f.gravity_direction);
        v.field("gravity_scale", f.gravity_scale);
        v.field("drag", f.drag);
        v.field("fields", f.fields);
        v.field("field_mask", f.field_mask);
        v.field("velocity_over_lifetime", f.velocity_over_lifetime);
        v.field("limit_velocity", f.limit_velocity);
    }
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

/// A world force field of a scene (version 7).
template <typename V, Like<SceneForceField> T>
void describe(V& v, T& f) {
    v.field("name", f.name);
    v.field("transform", f.transform);
    describe(v, f.field);
}

template <typename V, Like<SubEmitterDesc> T>
void describe(V& v, T& s) {
    v.field("trigger", s.trigger);
    v.field("count_min", s.count_min);
    v.field("count_max", s.count_max);
    v.field("probability", s.probability);
    v.field("inherit_velocity", s.inherit_velocity);
    v.field("inherit_color", s.inherit_color);
    v.field("inherit_size", s.inherit_size);
    v.field("inherit_rotation", s.inherit_rotation);
    v.field("max_per_parent", s.max_per_parent);
}

/// A scene emitter's link to a child (version 7): the child's name, then the settings.
template <typename V, Like<SceneSubEmitter> T>
void describe(V& v, T& s) {
    v.field("emitter", s.emitter);
    describe(v, s.settings);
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
    if (v.since(7)) v.field("sub_emitters", e.sub_emitters);  // version 7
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
