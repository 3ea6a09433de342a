// The checks of version 7's motion authoring: forces and force fields,
// spawning's bursts and rate over distance, the new shapes and directions,
// the initial rotation, size and colour, and sub-emitter links. As in
// validate.cpp, every float is checked finite and ranges only where the
// chosen modes use them.

#include "validate_motion.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "mote/force_field.hpp"
#include "mote/format_value.hpp"
#include "mote/sub_emitter.hpp"

namespace mote {
namespace {

template <typename T>
std::string format(const T& v) {
    return format_value(v);
}

std::string index_path(const std::string& list, std::size_t k) { return list + "[" + std::to_string(k) + "]"; }

void check_field(Checker& c, const ForceFieldDesc& f, bool world) {
    c.finite("strength", f.strength);
    c.finite("direction", f.direction);
    c.finite("axis_pull", f.axis_pull);
    c.finite("softening", f.softening);
    c.finite("frequency", f.frequency);
    c.finite("scroll", f.scroll);
    c.finite("radius", f.radius);
    c.finite("half_height", f.half_height);
    c.finite("half_extents", f.half_extents);
    c.finite("falloff_start", f.falloff_start);
    switch (f.kind) {
        case ForceFieldKind::directional:
        case ForceFieldKind::vortex: c.non_zero("direction", f.direction); break;
        case ForceFieldKind::attractor: c.positive("softening", f.softening); break;
        case ForceFieldKind::turbulence:
            c.positive("frequency", f.frequency);
            if (f.octaves < 1 || f.octaves > kMaxNoiseOctaves) {
                c.fail("octaves", "must be in [1, " + std::to_string(kMaxNoiseOctaves) + "]",
                       std::to_string(f.octaves));
            }
            break;
        case ForceFieldKind::drag: c.non_negative("strength", f.strength); break;
    }
    switch (f.volume) {
        case FieldVolume::everywhere: break;
        case FieldVolume::sphere: c.positive("radius", f.radius); break;
        case FieldVolume::capsule:
            c.positive("radius", f.radius);
            c.non_negative("half_height", f.half_height);
            break;
        case FieldVolume::box: c.each_positive("half_extents", f.half_extents); break;
    }
    if (f.falloff != FieldFalloff::none && std::isfinite(f.falloff_start) &&
        !(f.falloff_start >= 0.0f && f.falloff_start < 1.0f)) {
        c.fail("falloff_start", "must be in [0, 1)", format(f.falloff_start));
    }
    if (world && f.layer > 31) c.fail("layer", "must be in [0, 31]", std::to_string(f.layer));
}

void check_forces(Checker& c, const Forces& f) {
    c.finite("physics.forces.gravity_direction", f.gravity_direction);
    c.finite("physics.forces.gravity_scale", f.gravity_scale);
    if (f.mode == ForceMode::gravity || f.mode == ForceMode::gravity_and_wind) {
        c.non_zero("physics.forces.gravity_direction", f.gravity_direction);
    }
    c.non_negative("physics.forces.drag.linear", f.drag.linear);
    c.non_negative("physics.forces.drag.quadratic", f.drag.quadratic);
    if (f.fields.size() > kMaxEmitterFields) {
        c.fail("physics.forces.fields", "must hold at most " + std::to_string(kMaxEmitterFields) + " fields",
               std::to_string(f.fields.size()));
    }
    for (std::size_t k = 0; k < f.fields.size() && k < kMaxEmitterFields; ++k) {
        Checker field(c.path(index_path("physics.forces.fields", k)));
        check_field(field, f.fields[k], false);
        c.append(field.take());
    }
    const VelocityOverLifetime& v = f.velocity_over_lifetime;
    c.finite("physics.forces.velocity_over_lifetime.linear", v.linear);
    constexpr float inf = std::numeric_limits<float>::infinity();
    c.append(validate(v.linear_curve, -inf, inf, c.path("physics.forces.velocity_over_lifetime.linear_curve")));
    c.append(validate(v.speed_modifier, -inf, inf, c.path("physics.forces.velocity_over_lifetime.speed_modifier")));
    const LimitVelocity& l = f.limit_velocity;
    c.finite("physics.forces.limit_velocity.speed", l.speed);
    c.finite("physics.forces.limit_velocity.dampen", l.dampen);
    if (l.enabled) {
        c.non_negative("physics.forces.limit_velocity.speed", l.speed);
        c.in_range("physics.forces.limit_velocity.dampen", l.dampen, 0.0f, 1.0f);
    }
    c.append(validate(l.over_lifetime, 0.0f, inf, c.path("physics.forces.limit_velocity.over_lifetime")));
}

void check_bursts(Checker& c, const Spawning& s) {
    c.finite("spawning.rate_over_distance", s.rate_over_distance);
    c.in_range("spawning.rate_over_distance", s.rate_over_distance, 0.0f, 1e6f);
    if (s.bursts.size() > kMaxBursts) {
        c.fail("spawning.bursts", "must hold at most " + std::to_string(kMaxBursts) + " bursts",
               std::to_string(s.bursts.size()));
    }
    for (std::size_t k = 0; k < s.bursts.size() && k < kMaxBursts; ++k) {
        const Burst& b = s.bursts[k];
        const std::string path = index_path("spawning.bursts", k);
        c.non_negative(path + ".time", b.time);
        if (b.count_max > kMaxParticlesLimit) {
            c.fail(path + ".count_max", "must be <= " + std::to_string(kMaxParticlesLimit),
                   std::to_string(b.count_max));
        }
        if (b.count_min > b.count_max) {
            c.fail(path + ".count_min", "must be <= count_max (" + std::to_string(b.count_max) + ")",
                   std::to_string(b.count_min));
        }
        c.finite(path + ".interval", b.interval);
        if (std::isfinite(b.interval) && !(b.interval >= 1e-4f)) {
            c.fail(path + ".interval", "must be >= 0.0001", format(b.interval));
        }
        c.in_range(path + ".probability", b.probability, 0.0f, 1.0f);
    }
}

void check_new_shapes(Checker& c, const SpawnShape& s) {
    c.finite("instantiation.shape.cone_angle", s.cone_angle);
    c.finite("instantiation.shape.cone_length", s.cone_length);
    c.finite("instantiation.shape.line_length", s.line_length);
    c.positive("instantiation.shape.mesh.scale", s.mesh.scale);
    switch (s.type) {
        case ShapeType::cone:
            c.positive("instantiation.shape.radius", s.radius);
            if (std::isfinite(s.cone_angle) &&
                !(s.cone_angle >= 0.0f && s.cone_angle < 0.5f * std::numbers::pi_v<float>)) {
                c.fail("instantiation.shape.cone_angle", "must be in [0, 90) degrees",
                       format(s.cone_angle * 180.0f / std::numbers::pi_v<float>));
            }
            c.non_negative("instantiation.shape.cone_length", s.cone_length);
            break;
        case ShapeType::line: c.non_negative("instantiation.shape.line_length", s.line_length); break;
        case ShapeType::mesh: {
            const SpawnMesh* m = s.mesh.geometry.get();
            if (m == nullptr || m->indices.size() < 3) {
                c.fail("instantiation.shape.mesh", "must have at least one triangle",
                       s.mesh.path.empty() ? "no geometry" : "no geometry from " + s.mesh.path);
            } else if (m->indices.size() % 3 != 0 || m->indices.size() / 3 > kMaxSpawnMeshTriangles) {
                c.fail("instantiation.shape.mesh",
                       "must hold whole triangles, at most " + std::to_string(kMaxSpawnMeshTriangles),
                       std::to_string(m->indices.size()) + " indices");
            } else {
                for (std::uint32_t index : m->indices) {
                    if (index >= m->vertices.size()) {
                        c.fail("instantiation.shape.mesh",
                               "must index its " + std::to_string(m->vertices.size()) + " vertices",
                               std::to_string(index));
                        break;
                    }
                }
            }
            break;
        }
        default: break;
    }
}

void check_initial_values(Checker& c, const Instantiation& in) {
    const InitialVelocity& v = in.velocity;
    c.value("instantiation.velocity.speed", v.speed, Checker::Rule::any);
    c.in_range("instantiation.velocity.randomize", v.randomize, 0.0f, 1.0f);
    c.in_range("instantiation.velocity.spherize", v.spherize, 0.0f, 1.0f);
    c.value("instantiation.rotation.angle", in.rotation.angle, Checker::Rule::any);
    c.value("instantiation.rotation.angular_velocity", in.rotation.angular_velocity, Checker::Rule::any);
    constexpr float inf = std::numeric_limits<float>::infinity();
    c.append(validate(in.rotation.over_lifetime, -inf, inf, c.path("instantiation.rotation.over_lifetime")));
    c.value("instantiation.size.value", in.size.value, in.size.enabled ? Checker::Rule::positive : Checker::Rule::any);
    if (in.color.enabled) {
        c.each_in_range("instantiation.color.min", vec3{in.color.min}, 0.0f, 1.0f);
        c.in_range("instantiation.color.min", in.color.min.w, 0.0f, 1.0f);
        c.each_in_range("instantiation.color.max", vec3{in.color.max}, 0.0f, 1.0f);
        c.in_range("instantiation.color.max", in.color.max.w, 0.0f, 1.0f);
    }
}

}  // namespace

namespace detail {

void check_motion(Checker& c, const EmitterDesc& desc) {
    check_bursts(c, desc.spawning);
    check_new_shapes(c, desc.instantiation.shape);
    check_initial_values(c, desc.instantiation);
    check_forces(c, desc.physics.forces);
}

}  // namespace detail

std::vector<Problem> validate(const ForceFieldDesc& desc, const std::string& prefix) {
    Checker c(prefix);
    check_field(c, desc, true);
    return c.take();
}

std::vector<Problem> validate(const SceneForceField& field, const std::string& prefix) {
    Checker c(prefix);
    c.append(validate(field.field, prefix));
    c.transform("transform", field.transform);
    return c.take();
}

std::vector<Problem> validate(const SubEmitterDesc& desc, const std::string& prefix) {
    Checker c(prefix);
    if (desc.count_max > kMaxSubEmitterCount) {
        c.fail("count_max", "must be <= " + std::to_string(kMaxSubEmitterCount), std::to_string(desc.count_max));
    }
    if (desc.count_min > desc.count_max) {
        c.fail("count_min", "must be <= count_max (" + std::to_string(desc.count_max) + ")",
               std::to_string(desc.count_min));
    }
    c.in_range("probability", desc.probability, 0.0f, 1.0f);
    c.finite("inherit_velocity", desc.inherit_velocity);
    return c.take();
}

std::string_view to_string(ForceFieldKind kind) {
    switch (kind) {
        case ForceFieldKind::directional: return "directional";
        case ForceFieldKind::vortex: return "vortex";
        case ForceFieldKind::attractor: return "attractor";
        case ForceFieldKind::turbulence: return "turbulence";
        case ForceFieldKind::drag: return "drag";
    }
    return "unknown";
}

std::string_view to_string(FieldVolume volume) {
    switch (volume) {
        case FieldVolume::everywhere: return "everywhere";
        case FieldVolume::sphere: return "sphere";
        case FieldVolume::box: return "box";
        case FieldVolume::capsule: return "capsule";
    }
    return "unknown";
}

std::string_view to_string(FieldFalloff falloff) {
    switch (falloff) {
        case FieldFalloff::none: return "none";
        case FieldFalloff::linear: return "linear";
        case FieldFalloff::smooth: return "smooth";
    }
    return "unknown";
}

std::string_view to_string(SubEmitterTrigger trigger) {
    switch (trigger) {
        case SubEmitterTrigger::birth: return "birth";
        case SubEmitterTrigger::death: return "death";
        case SubEmitterTrigger::collision: return "collision";
    }
    return "unknown";
}

}  // namespace mote
