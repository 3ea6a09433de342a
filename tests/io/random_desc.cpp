#include "random_desc.hpp"

#include <bit>
#include <cmath>

#include "mote/io/angles.hpp"
#include "mote/validate.hpp"

namespace mote::io::testing {

float Random::any_float() {
    switch (below(5)) {
        case 0: {
            static constexpr float kSpecial[] = {0.0f, -0.0f, 1.0f, -1.0f, 0.1f, 1e-30f, 3.4e38f, -1e-45f, 16777217.0f};
            return kSpecial[below(std::size(kSpecial))];
        }
        case 1: return static_cast<float>(static_cast<int>(below(2001)) - 1000) / 10.0f;
        default: {
            float f = NAN;
            while (!std::isfinite(f)) f = std::bit_cast<float>(static_cast<std::uint32_t>(engine_()));
            return f;
        }
    }
}

float Random::positive(float hi) {
    if (coin()) return static_cast<float>(below(1000) + 1) / 1000.0f * hi;
    return std::uniform_real_distribution<float>(hi * 1e-3f, hi)(engine_);
}

float Random::unit() { return std::uniform_real_distribution<float>(0.0f, 1.0f)(engine_); }

std::uint32_t Random::below(std::uint32_t n) { return static_cast<std::uint32_t>(engine_() % n); }

float Random::degrees(float range) {
    const auto steps = static_cast<std::uint32_t>(range * 100.0f);
    return (static_cast<float>(below(2 * steps + 1)) - static_cast<float>(steps)) / 100.0f;
}

namespace {

template <typename E>
E pick(Random& r, std::uint32_t count) {
    return static_cast<E>(r.below(count));
}

vec3 any_vec3(Random& r) { return {r.any_float(), r.any_float(), r.any_float()}; }

quat any_orientation(Random& r) {
    // Pitch away from +-90 degrees, where Euler angles lose one axis.
    return quat_from_euler_degrees({r.degrees(180.0f), r.degrees(85.0f), r.degrees(180.0f)});
}

FloatValue any_value(Random& r) {
    return r.coin() ? FloatValue::fixed(r.any_float()) : FloatValue::random(r.any_float(), r.any_float());
}

FloatValue positive_value(Random& r, float hi) {
    if (r.coin()) return FloatValue::fixed(r.positive(hi));
    const float a = r.positive(hi), b = r.positive(hi);
    return FloatValue::random(std::fmin(a, b), std::fmax(a, b));
}

FloatValue unit_value(Random& r) {
    if (r.coin()) return FloatValue::fixed(r.unit());
    const float a = r.unit(), b = r.unit();
    return FloatValue::random(std::fmin(a, b), std::fmax(a, b));
}

vec3 non_zero(Random& r) {
    vec3 v{0.0f};
    while (v == vec3{0.0f}) v = {r.positive(2.0f) - 1.0f, r.positive(2.0f) - 1.0f, r.positive(2.0f) - 1.0f};
    return v;
}

Curve any_curve(Random& r, float lo, float hi) {
    Curve c;
    float t = 0.0f;
    for (std::uint32_t k = r.below(4); k > 0; --k) {
        t += r.unit();
        c.keys.push_back({t, lo + (hi - lo) * r.unit()});
    }
    return c;
}

ForceFieldDesc any_field(Random& r, bool valid) {
    ForceFieldDesc f;
    f.kind = pick<ForceFieldKind>(r, 5);
    f.strength = valid ? r.positive(10.0f) : r.any_float();
    f.direction = valid ? non_zero(r) : any_vec3(r);
    f.axis_pull = valid ? r.degrees(3.0f) : r.any_float();
    f.keep_orbit = r.coin();
    f.inverse_square = r.coin();
    f.softening = valid ? r.positive(1.0f) : r.any_float();
    f.frequency = valid ? r.positive(4.0f) : r.any_float();
    f.octaves = valid ? 1 + r.below(kMaxNoiseOctaves) : static_cast<std::uint32_t>(r.any_u64());
    f.scroll = valid ? vec3{r.degrees(1.0f), r.degrees(1.0f), 0.0f} : any_vec3(r);
    f.noise_seed = static_cast<std::uint32_t>(r.any_u64());
    f.volume = pick<FieldVolume>(r, 4);
    f.radius = valid ? r.positive(5.0f) : r.any_float();
    f.half_height = valid ? r.positive(2.0f) : r.any_float();
    f.half_extents = valid ? vec3{r.positive(2.0f), r.positive(2.0f), r.positive(2.0f)} : any_vec3(r);
    f.falloff = pick<FieldFalloff>(r, 3);
    f.falloff_start = valid ? 0.9f * r.unit() : r.any_float();
    f.layer = valid ? r.below(32) : static_cast<std::uint32_t>(r.any_u64());
    return f;
}

// Version 7's fields, anything a file may hold.
void any_motion(Random& r, EmitterDesc& d) {
    d.playback.prewarm = r.coin();
    Spawning& s = d.spawning;
    s.rate_over_distance = r.any_float();
    s.bursts.resize(r.below(4));
    for (Burst& b : s.bursts) {
        b = {r.any_float(),
             static_cast<std::uint32_t>(r.any_u64()),
             static_cast<std::uint32_t>(r.any_u64()),
             static_cast<std::uint32_t>(r.any_u64()),
             r.any_float(),
             r.any_float()};
    }
    Instantiation& in = d.instantiation;
    in.shape.type = pick<ShapeType>(r, 8);  // not mesh: its geometry comes from a file
    in.shape.emit_from = pick<EmitFrom>(r, 3);
    in.shape.cone_angle = radians_from_degrees(r.degrees(720.0f));  // radians that stay finite in degrees
    in.shape.cone_length = r.any_float();
    in.shape.line_length = r.any_float();
    in.velocity.mode = pick<InitialVelocity::Mode>(r, 4);
    in.velocity.speed = any_value(r);
    in.velocity.randomize = r.any_float();
    in.velocity.spherize = r.any_float();
    const auto angle = [&] {
        const float a = radians_from_degrees(r.degrees(720.0f)), b = radians_from_degrees(r.degrees(720.0f));
        return r.coin() ? FloatValue::fixed(a) : FloatValue::random(a, b);
    };
    in.rotation = {r.coin(), angle(), angle(), any_curve(r, -5.0f, 5.0f)};
    in.size = {r.coin(), any_value(r)};
    in.color = {r.coin(), vec4{any_vec3(r), r.any_float()}, vec4{any_vec3(r), r.any_float()}};
    Forces& f = d.physics.forces;
    f.gravity_direction = any_vec3(r);
    f.gravity_scale = r.any_float();
    f.drag = {r.any_float(), r.any_float(), r.coin()};
    f.fields.resize(r.below(3));
    for (ForceFieldDesc& field : f.fields) field = any_field(r, false);
    f.field_mask = static_cast<std::uint32_t>(r.any_u64());
    f.velocity_over_lifetime = {r.coin(), any_vec3(r), any_curve(r, -2.0f, 2.0f), r.coin(), any_curve(r, 0.0f, 2.0f)};
    f.limit_velocity = {r.coin(), r.any_float(), any_curve(r, 0.0f, 2.0f), r.any_float()};
}

// Version 7's fields, within validate()'s ranges.
void valid_motion(Random& r, EmitterDesc& d) {
    d.playback.prewarm = r.coin();
    Spawning& s = d.spawning;
    s.rate_over_distance = r.coin() ? 0.0f : r.positive(50.0f);
    s.bursts.resize(r.below(4));
    for (Burst& b : s.bursts) {
        const std::uint32_t lo = r.below(100);
        b = {r.positive(3.0f), lo, lo + r.below(50), r.below(4), r.positive(1.0f) + 0.01f, r.unit()};
    }
    Instantiation& in = d.instantiation;
    in.shape.type = pick<ShapeType>(r, 8);  // not mesh: its geometry comes from a file
    in.shape.emit_from = pick<EmitFrom>(r, 3);
    in.shape.cone_angle = radians_from_degrees(std::fabs(r.degrees(89.0f)));  // angles as a file gives them
    in.shape.cone_length = r.positive(3.0f);
    in.shape.line_length = r.positive(3.0f);
    in.velocity.mode = pick<InitialVelocity::Mode>(r, 4);
    in.velocity.speed = positive_value(r, 5.0f);
    in.velocity.randomize = r.unit();
    in.velocity.spherize = r.unit();
    const auto angle = [&] {
        const float a = radians_from_degrees(r.degrees(360.0f)), b = radians_from_degrees(r.degrees(360.0f));
        return r.coin() ? FloatValue::fixed(a) : FloatValue::random(std::fmin(a, b), std::fmax(a, b));
    };
    in.rotation = {r.coin(), angle(), angle(), any_curve(r, -2.0f, 2.0f)};
    in.size = {r.coin(), positive_value(r, 2.0f)};
    const vec4 lo{r.unit(), r.unit(), r.unit(), r.unit()};
    in.color = {r.coin(), lo, glm::max(lo, vec4{r.unit(), r.unit(), r.unit(), r.unit()})};
    Forces& f = d.physics.forces;
    f.gravity_direction = non_zero(r);
    f.gravity_scale = r.positive(2.0f);
    f.drag = {r.positive(2.0f), r.positive(1.0f), r.coin()};
    f.fields.resize(r.below(3));
    for (ForceFieldDesc& field : f.fields) field = any_field(r, true);
    f.field_mask = static_cast<std::uint32_t>(r.any_u64());
    f.velocity_over_lifetime = {r.coin(),
                                {r.degrees(2.0f), r.degrees(2.0f), 0.0f},
                                any_curve(r, -2.0f, 2.0f),
                                r.coin(),
                                any_curve(r, 0.0f, 2.0f)};
    f.limit_velocity = {r.coin(), r.positive(10.0f), any_curve(r, 0.0f, 2.0f), r.unit()};
}

}  // namespace

EmitterDesc any_emitter(Random& r) {
    EmitterDesc d;
    d.playback = {r.coin(), r.any_float(), r.any_float(), r.any_float(), r.coin()};
    Spawning& s = d.spawning;
    s.max_particles = static_cast<std::uint32_t>(r.any_u64());
    s.mode = pick<SpawnMode>(r, 3);
    s.count = static_cast<std::uint32_t>(r.any_u64());
    s.burst_period = r.any_float();
    s.rate = r.any_float();
    s.interval.mode = pick<IntervalMode>(r, 3);
    s.interval.on = r.any_float();
    s.interval.off = r.any_float();
    s.interval.durations.resize(r.below(9));
    for (float& v : s.interval.durations) v = r.any_float();
    s.interval.offset = r.any_float();

    Instantiation& in = d.instantiation;
    in.lifetime = {pick<Lifetime::Mode>(r, 3), r.any_float(), r.any_float(), r.any_float()};
    in.shape.type = pick<ShapeType>(r, 6);
    in.shape.position = any_vec3(r);
    in.shape.orientation = any_orientation(r);
    in.shape.normal = any_vec3(r);
    in.shape.radius = r.any_float();
    in.shape.ring_width = r.any_float();
    in.shape.thickness = r.any_float();
    in.shape.box_size = any_vec3(r);
    in.velocity.mode = pick<InitialVelocity::Mode>(r, 3);
    in.velocity.fixed = any_vec3(r);
    in.velocity.per_axis = {any_value(r), any_value(r), any_value(r)};

    d.space = {pick<SimulationSpace>(r, 2), r.coin(), r.any_float()};
    Physics& p = d.physics;
    p.forces.mode = pick<ForceMode>(r, 4);
    p.forces.gravity = r.any_float();
    p.forces.wind = any_vec3(r);
    p.boundary = {pick<BoundaryType>(r, 4),
                  pick<BoundaryEffect>(r, 2),
                  r.any_float(),
                  any_vec3(r),
                  r.any_float(),
                  any_vec3(r),
                  r.any_float(),
                  any_vec3(r),
                  any_vec3(r)};
    p.collider = {pick<ColliderType>(r, 3),
                  any_value(r),
                  any_value(r),
                  any_value(r),
                  r.coin(),
                  r.any_float(),
                  static_cast<std::uint32_t>(r.any_u64()),
                  r.any_float(),
                  r.any_float()};
    d.seed = r.any_u64();
    any_motion(r, d);
    return d;
}

EmitterDesc valid_emitter(Random& r) {
    EmitterDesc d;
    d.playback = {r.coin(), r.positive(10.0f), r.positive(2.0f), r.positive(3.0f), r.coin()};
    Spawning& s = d.spawning;
    s.max_particles = 1 + r.below(100'000);
    s.mode = pick<SpawnMode>(r, 3);
    s.count = r.below(1000);
    s.burst_period = r.positive(5.0f) + 0.001f;
    s.rate = r.positive(1000.0f);
    s.interval.mode = pick<IntervalMode>(r, 3);
    s.interval.on = r.positive(2.0f);
    s.interval.off = r.positive(2.0f);
    s.interval.durations.resize(2 * (1 + r.below(4)));
    for (float& v : s.interval.durations) v = r.positive(1.0f);
    s.interval.offset = r.positive(1.0f);

    Instantiation& in = d.instantiation;
    const float lo = r.positive(2.0f), hi = r.positive(2.0f);
    in.lifetime = {pick<Lifetime::Mode>(r, 3), r.positive(5.0f), std::fmin(lo, hi), std::fmax(lo, hi)};
    in.shape.type = pick<ShapeType>(r, 6);
    in.shape.position = {r.degrees(10.0f), r.degrees(10.0f), r.degrees(10.0f)};
    in.shape.orientation = any_orientation(r);
    in.shape.normal = non_zero(r);
    in.shape.radius = r.positive(5.0f);
    in.shape.ring_width = r.unit() * in.shape.radius;
    in.shape.thickness = r.unit() * in.shape.radius;
    in.shape.box_size = {r.positive(3.0f), r.positive(3.0f), r.positive(3.0f)};
    in.velocity.mode = pick<InitialVelocity::Mode>(r, 3);
    in.velocity.fixed = {r.degrees(5.0f), r.degrees(5.0f), r.degrees(5.0f)};
    in.velocity.per_axis = {positive_value(r, 3.0f), positive_value(r, 3.0f), positive_value(r, 3.0f)};

    d.space = {pick<SimulationSpace>(r, 2), r.coin(), r.unit()};
    Physics& p = d.physics;
    p.forces.mode = pick<ForceMode>(r, 4);
    p.forces.gravity = r.positive(20.0f);
    p.forces.wind = {r.degrees(2.0f), 0.0f, r.degrees(2.0f)};
    const vec3 box_min{-r.positive(10.0f), -r.positive(10.0f), -r.positive(10.0f)};
    p.boundary = {pick<BoundaryType>(r, 4),
                  pick<BoundaryEffect>(r, 2),
                  r.unit(),
                  non_zero(r),
                  r.degrees(3.0f),
                  {r.degrees(3.0f), r.degrees(3.0f), r.degrees(3.0f)},
                  r.positive(20.0f),
                  box_min,
                  box_min + vec3{r.positive(10.0f), r.positive(10.0f), r.positive(10.0f)}};
    const float friction = r.positive(1.0f);
    p.collider = {pick<ColliderType>(r, 3),
                  positive_value(r, 5.0f),
                  positive_value(r, 0.5f),
                  unit_value(r),
                  r.coin(),
                  r.positive(0.01f),
                  static_cast<std::uint32_t>(r.any_u64()),
                  friction,
                  r.unit() * friction};
    d.seed = r.any_u64();
    valid_motion(r, d);
    return d;
}

SceneDesc any_scene(Random& r, bool valid, int count, int emitters, bool with_paths) {
    SceneDesc scene;
    SceneWorld& w = scene.world;
    w.update_mode = pick<UpdateMode>(r, 3);
    w.fixed_dt = valid ? r.positive(0.1f) : r.any_float();
    w.max_substeps = valid ? 1 + r.below(1000) : static_cast<std::uint32_t>(r.any_u64());
    w.solver = pick<SolverKind>(r, 2);
    w.collision_iterations = valid ? 1 + r.below(64) : static_cast<std::uint32_t>(r.any_u64());
    w.collision_substeps = valid ? 1 + r.below(64) : static_cast<std::uint32_t>(r.any_u64());
    w.collision_scheme = pick<CollisionScheme>(r, 2);
    w.bounds_method = pick<BoundsMethod>(r, 2);
    w.restitution_threshold = valid ? r.positive(1.0f) : r.any_float();
    w.max_depenetration_speed = valid ? r.positive(20.0f) : r.any_float();
    if (r.coin()) w.threads = valid ? r.below(257) : static_cast<std::uint32_t>(r.any_u64());

    std::vector<std::shared_ptr<EmitterDesc>> descs;
    for (int k = 0; k < emitters; ++k) {
        descs.push_back(std::make_shared<EmitterDesc>(valid ? valid_emitter(r) : any_emitter(r)));
    }
    for (int k = 0; k < count; ++k) {
        SceneEmitter e;
        e.name = r.coin() ? "emitter " + std::to_string(k) : "fumée \"" + std::to_string(k) + "\" \\ \u00e9\u4e2d";
        e.transform.position = valid ? vec3{r.degrees(10.0f), r.degrees(10.0f), r.degrees(10.0f)} : any_vec3(r);
        e.transform.orientation = any_orientation(r);
        e.velocity = valid ? vec3{r.degrees(3.0f), 0.0f, r.degrees(3.0f)} : any_vec3(r);
        e.motion = any_motion(r, valid);
        const std::uint32_t which = r.below(static_cast<std::uint32_t>(descs.size()));
        e.emitter = descs[which];
        if (with_paths && which % 2 == 0) e.emitter_path = "fx/emitter_" + std::to_string(which) + ".emitter.json";
        scene.emitters.push_back(std::move(e));
    }
    for (std::uint32_t k = 0, n = r.below(4); k < n; ++k) scene.colliders.push_back(any_collider(r, valid));
    return scene;
}

ParentMotion any_motion(Random& r, bool valid) {
    ParentMotion m;
    m.type = pick<ParentMotion::Type>(r, 3);
    m.center = valid ? vec3{r.degrees(5.0f), 1.0f, 0.0f} : any_vec3(r);
    m.radius = valid ? r.positive(5.0f) : r.any_float();
    m.angular_speed = radians_from_degrees(r.degrees(360.0f));
    m.axis = valid ? non_zero(r) : any_vec3(r);
    m.phase = radians_from_degrees(r.degrees(180.0f));
    m.from = valid ? vec3{r.degrees(5.0f), 0.0f, 0.0f} : any_vec3(r);
    m.to = valid ? vec3{0.0f, r.degrees(5.0f), 1.0f} : any_vec3(r);
    m.period = valid ? r.positive(4.0f) : r.any_float();
    m.ping_pong = r.coin();
    return m;
}

SceneCollider any_collider(Random& r, bool valid) {
    SceneCollider s;
    s.name = r.coin() ? "" : "collider " + std::to_string(r.below(100));
    s.transform.position = valid ? vec3{r.degrees(10.0f), r.degrees(10.0f), r.degrees(10.0f)} : any_vec3(r);
    s.transform.orientation = any_orientation(r);
    ColliderDesc& c = s.collider;
    c.shape = pick<ColliderShape>(r, 5);  // every shape but the mesh, which needs a mesh file
    if (c.shape == ColliderShape::heightfield || r.below(8) == 0) {  // sometimes a grid the shape ignores
        const std::uint32_t columns = 2 + r.below(5), rows = 2 + r.below(5);
        std::vector<float> heights(std::size_t(columns) * rows);
        for (float& h : heights) h = r.degrees(3.0f);
        c.heightfield = make_heightfield(columns, rows, r.positive(2.0f), r.positive(2.0f), heights);
    }
    c.radius = valid ? r.positive(2.0f) : r.any_float();
    c.half_height = valid ? r.positive(2.0f) : r.any_float();
    c.half_extents = valid ? vec3{r.positive(2.0f), r.positive(2.0f), r.positive(2.0f)} : any_vec3(r);
    c.kinematic = r.coin();
    c.restitution = valid ? r.unit() : r.any_float();
    c.static_friction = valid ? r.positive(1.0f) : r.any_float();
    c.dynamic_friction = valid ? r.unit() * c.static_friction : r.any_float();
    c.layer = valid ? r.below(32) : static_cast<std::uint32_t>(r.any_u64());
    s.motion = any_motion(r, valid);                                      // version 3
    if (valid && !c.kinematic) s.motion.type = ParentMotion::Type::none;  // only kinematic ones move
    return s;
}

}  // namespace mote::io::testing
