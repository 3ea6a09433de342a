// validate(EmitterDesc): every problem, with the field's path in the file
// format (docs/file-format.md), the rule and the value found. Finiteness is
// checked on every float; ranges only on the fields the chosen modes use, so
// a hidden field the editor cannot show never blocks a desc.

#include "mote/validate.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "mote/checker.hpp"
#include "mote/format_value.hpp"
#include "mote/world.hpp"

#include "event_log.hpp"
#include "material_rules.hpp"
#include "validate_motion.hpp"

namespace mote {
namespace {

template <typename T>
std::string format(const T& v) {
    return format_value(v);
}

constexpr float kMinBurstPeriod = 1e-4f;
constexpr std::size_t kMaxCustomDurations = 1024;

void check_playback(Checker& c, const Playback& p) {
    c.positive("playback.duration", p.duration);
    if (std::isfinite(p.duration) && p.duration > kMaxDuration) {
        c.fail("playback.duration", "must be <= " + format(kMaxDuration), format(p.duration));
    }
    c.non_negative("playback.start_delay", p.start_delay);
    c.in_range("playback.time_multiplier", p.time_multiplier, 0.0f, kMaxTimeMultiplier);
}

void check_spawning(Checker& c, const Spawning& s) {
    if (s.max_particles < 1 || s.max_particles > kMaxParticlesLimit) {
        c.fail("spawning.max_particles", "must be in [1, " + std::to_string(kMaxParticlesLimit) + "]",
               std::to_string(s.max_particles));
    }
    c.finite("spawning.rate", s.rate);
    c.finite("spawning.burst_period", s.burst_period);
    if (s.mode == SpawnMode::flow) {
        c.in_range("spawning.rate", s.rate, 0.0f, 1e9f);
    } else {
        if (s.count > kMaxParticlesLimit) {
            c.fail("spawning.count", "must be <= " + std::to_string(kMaxParticlesLimit), std::to_string(s.count));
        }
        if (s.mode == SpawnMode::burst && std::isfinite(s.burst_period) && !(s.burst_period >= kMinBurstPeriod)) {
            c.fail("spawning.burst_period", "must be >= 0.0001", format(s.burst_period));
        }
    }

    const SpawnInterval& i = s.interval;
    c.finite("spawning.interval.on", i.on);
    c.finite("spawning.interval.off", i.off);
    c.non_negative("spawning.interval.offset", i.offset);
    if (i.mode == IntervalMode::intermittent) {
        c.positive("spawning.interval.on", i.on);
        c.non_negative("spawning.interval.off", i.off);
    }
    if (i.mode == IntervalMode::custom) {
        const std::size_t n = i.durations.size();
        if (n == 0 || n % 2 != 0 || n > kMaxCustomDurations) {
            c.fail("spawning.interval.durations", "must hold an even number (2 to 1024) of on, off durations",
                   std::to_string(n) + " values");
        }
        double sum = 0.0;
        bool each_valid = true;
        for (std::size_t k = 0; k < n && k < kMaxCustomDurations; ++k) {
            const float d = i.durations[k];
            c.non_negative("spawning.interval.durations[" + std::to_string(k) + "]", d);
            each_valid = each_valid && std::isfinite(d) && d >= 0.0f;
            sum += d;
        }
        if (n > 0 && each_valid && !(sum > 0.0)) {
            c.fail("spawning.interval.durations", "must sum to > 0", format(float(sum)));
        }
    }
}

void check_instantiation(Checker& c, const Instantiation& in) {
    const Lifetime& l = in.lifetime;
    c.finite("instantiation.lifetime.value", l.value);
    c.finite("instantiation.lifetime.min", l.min);
    c.finite("instantiation.lifetime.max", l.max);
    if (l.mode == Lifetime::Mode::fixed) c.positive("instantiation.lifetime.value", l.value);
    if (l.mode == Lifetime::Mode::random) {
        c.positive("instantiation.lifetime.min", l.min);
        c.positive("instantiation.lifetime.max", l.max);
        if (std::isfinite(l.min) && std::isfinite(l.max) && l.min > l.max) {
            c.fail("instantiation.lifetime", "min must be <= max", "min " + format(l.min) + ", max " + format(l.max));
        }
    }

    const SpawnShape& s = in.shape;
    c.finite("instantiation.shape.position", s.position);
    const glm::vec4 q{s.orientation.x, s.orientation.y, s.orientation.z, s.orientation.w};
    if (!(std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z) && std::isfinite(q.w)) ||
        std::abs(glm::length(q) - 1.0f) > 1e-3f) {
        c.fail("instantiation.shape.orientation", "must be a unit quaternion",
               "[" + format(q.w) + ", " + format(q.x) + ", " + format(q.y) + ", " + format(q.z) + "]");
    }
    c.finite("instantiation.shape.radius", s.radius);
    c.finite("instantiation.shape.ring_width", s.ring_width);
    c.finite("instantiation.shape.thickness", s.thickness);
    c.finite("instantiation.shape.box_size", s.box_size);
    c.finite("instantiation.shape.normal", s.normal);
    switch (s.type) {
        case ShapeType::point: break;
        case ShapeType::circle:
            c.non_zero("instantiation.shape.normal", s.normal);
            c.positive("instantiation.shape.radius", s.radius);
            break;
        case ShapeType::ring:
            c.non_zero("instantiation.shape.normal", s.normal);
            c.positive("instantiation.shape.radius", s.radius);
            if (std::isfinite(s.radius))
                c.in_range("instantiation.shape.ring_width", s.ring_width, 0.0f, 2.0f * s.radius);
            break;
        case ShapeType::sphere: c.positive("instantiation.shape.radius", s.radius); break;
        case ShapeType::hollow_sphere:
            c.positive("instantiation.shape.radius", s.radius);
            if (std::isfinite(s.radius)) c.in_range("instantiation.shape.thickness", s.thickness, 0.0f, s.radius);
            break;
        case ShapeType::cone:
        case ShapeType::line:
        case ShapeType::mesh: break;  // validate_motion.cpp
        case ShapeType::box:
            if (std::isfinite(s.box_size.x) && std::isfinite(s.box_size.y) && std::isfinite(s.box_size.z) &&
                !(s.box_size.x >= 0.0f && s.box_size.y >= 0.0f && s.box_size.z >= 0.0f)) {
                c.fail("instantiation.shape.box_size", "must be >= 0 on every axis", format(s.box_size));
            }
            break;
    }

    const InitialVelocity& v = in.velocity;
    c.finite("instantiation.velocity.fixed", v.fixed);
    c.value("instantiation.velocity.per_axis.x", v.per_axis.x, Checker::Rule::any);
    c.value("instantiation.velocity.per_axis.y", v.per_axis.y, Checker::Rule::any);
    c.value("instantiation.velocity.per_axis.z", v.per_axis.z, Checker::Rule::any);
}

// A group shares one broad phase in world coordinates (docs/physics.md,
// "Collision groups"): its members collide with each other, and with their own.
void check_collision_group(Checker& c, const Collider& col, const Space& space) {
    if (col.collision_group == 0) return;
    const std::string field = "physics.collider.collision_group";
    const std::string value = std::to_string(col.collision_group);
    if (col.collision_group > kMaxCollisionGroup) {
        c.fail(field, "must be in [0, " + std::to_string(kMaxCollisionGroup) + "]", value);
    } else if (col.type == ColliderType::none || !col.inter_collisions) {
        c.fail(field, "needs a collider with inter_collisions on", value);
    } else if (space.space != SimulationSpace::global) {
        c.fail(field, "needs space.space global (a local emitter's particles move with it)", value);
    }
}

void check_physics(Checker& c, const Physics& p, const Space& space) {
    c.finite("space.inherit_factor", space.inherit_factor);
    c.finite("physics.forces.gravity", p.forces.gravity);  // the rest of forces: validate_motion.cpp
    c.finite("physics.forces.wind", p.forces.wind);

    const Boundary& b = p.boundary;
    c.finite("physics.boundary.restitution", b.restitution);
    c.finite("physics.boundary.plane_normal", b.plane_normal);
    c.finite("physics.boundary.plane_distance", b.plane_distance);
    c.finite("physics.boundary.sphere_center", b.sphere_center);
    c.finite("physics.boundary.sphere_radius", b.sphere_radius);
    c.finite("physics.boundary.box_min", b.box_min);
    c.finite("physics.boundary.box_max", b.box_max);
    c.finite("physics.boundary.static_friction", b.static_friction);
    c.finite("physics.boundary.dynamic_friction", b.dynamic_friction);
    if (b.type != BoundaryType::none && b.effect == BoundaryEffect::contain) {
        c.in_range("physics.boundary.restitution", b.restitution, 0.0f, 1.0f);
        detail::check_friction(c, "physics.boundary.", b.static_friction, b.dynamic_friction);
    }
    if (b.type == BoundaryType::plane) c.non_zero("physics.boundary.plane_normal", b.plane_normal);
    if (b.type == BoundaryType::sphere) c.positive("physics.boundary.sphere_radius", b.sphere_radius);
    if (b.type == BoundaryType::box &&
        !(b.box_min.x < b.box_max.x && b.box_min.y < b.box_max.y && b.box_min.z < b.box_max.z)) {
        c.fail("physics.boundary.box_max", "must be > box_min on every axis",
               format(b.box_max) + " with box_min " + format(b.box_min));
    }

    const Collider& col = p.collider;
    c.finite("physics.collider.point_contact_distance", col.point_contact_distance);
    const bool any = col.type != ColliderType::none;
    c.value("physics.collider.mass", col.mass, any ? Checker::Rule::positive : Checker::Rule::any);
    c.value("physics.collider.radius", col.radius,
            col.type == ColliderType::sphere ? Checker::Rule::positive : Checker::Rule::any);
    c.value("physics.collider.restitution", col.restitution, any ? Checker::Rule::unit_interval : Checker::Rule::any);
    if (col.type == ColliderType::point)
        c.non_negative("physics.collider.point_contact_distance", col.point_contact_distance);
    c.finite("physics.collider.static_friction", col.static_friction);
    c.finite("physics.collider.dynamic_friction", col.dynamic_friction);
    if (any) detail::check_friction(c, "physics.collider.", col.static_friction, col.dynamic_friction);
    check_collision_group(c, col, space);
}

}  // namespace

std::string Problem::message() const { return path + ": " + rule + ", got " + value; }

std::vector<Problem> validate(const EmitterDesc& desc, const std::string& prefix) {
    Checker c(prefix);
    check_playback(c, desc.playback);
    check_spawning(c, desc.spawning);
    check_instantiation(c, desc.instantiation);
    check_physics(c, desc.physics, desc.space);
    detail::check_events(c, desc.events);  // event_log.cpp
    detail::check_motion(c, desc);         // validate_motion.cpp
    return c.take();
}

std::vector<Problem> validate(const WorldDesc& desc, const std::string& prefix) {
    Checker c(prefix);
    c.positive("fixed_dt", desc.fixed_dt);
    if (std::isfinite(desc.fixed_dt) && desc.fixed_dt > 1.0f) c.fail("fixed_dt", "must be <= 1", format(desc.fixed_dt));
    c.non_negative("restitution_threshold", desc.restitution_threshold);
    c.positive("max_depenetration_speed", desc.max_depenetration_speed);
    if (desc.collision_iterations < 1 || desc.collision_iterations > 64) {
        c.fail("collision_iterations", "must be in [1, 64]", std::to_string(desc.collision_iterations));
    }
    if (desc.collision_substeps < 1 || desc.collision_substeps > 64) {
        c.fail("collision_substeps", "must be in [1, 64]", std::to_string(desc.collision_substeps));
    }
    if (desc.threads > 256) c.fail("threads", "must be in [0, 256]", std::to_string(desc.threads));
    if (desc.max_collision_substeps < 1 || desc.max_collision_substeps > 64) {
        c.fail("max_collision_substeps", "must be in [1, 64]", std::to_string(desc.max_collision_substeps));
    }
    if (desc.max_substeps < 1 || desc.max_substeps > 1000) {
        c.fail("max_substeps", "must be in [1, 1000]", std::to_string(desc.max_substeps));
    }
    return c.take();
}

}  // namespace mote
