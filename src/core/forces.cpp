// The force pass and the motion pass of version 7's forces (forces.hpp).
// Particles are independent here: each range writes only its own particles,
// so the result is the same bits whatever the thread count.

#include "forces.hpp"

#include <algorithm>
#include <cmath>

#include "curl_noise.hpp"
#include "select.hpp"
#include "simd.hpp"

namespace mote::detail {
namespace {

constexpr std::uint32_t kRange = 1u << 14;  // particles per task range: fixed, whatever the thread count
constexpr std::uint32_t kChunk = 256;       // particles whose accelerations sit on the stack at once

inline float falloff_weight_inline(FieldFalloff falloff, float start, float q) {
    const float ramp = lesser(greater((1.0f - q) / (1.0f - start), 0.0f), 1.0f);
    const float eased = ramp * ramp * (3.0f - 2.0f * ramp);
    const float w = falloff == FieldFalloff::none ? 1.0f : (falloff == FieldFalloff::linear ? ramp : eased);
    return q <= 1.0f ? w : 0.0f;
}

// A field's volume and falloff as plain numbers, copied out of the field
// before its loop so that the loop reads only locals (and vectorises).
struct Gate {
    float inv_radius, half_height, inv_hx, inv_hy, inv_hz, inv_span;  // reciprocals: no division per particle
    // Falloff linear: ramp 1; smooth: ramp and ease 1. Floats, not bools: GCC
    // vectorises a select on a float compare, not one on a bool.
    float ramp, ease;
};

#define MOTE_KERNEL_FILE "force_kernel.inl"
#include "kernel_variants.inl"

using ChunkFn = void (*)(const ForceTarget&, const ForcePlan&, float, std::uint32_t, std::uint32_t);

ChunkFn chunk_kernel() {
#if MOTE_HAS_AVX2_KERNELS
    if (simd() == Simd::avx2) return &force_chunk_avx2;
#endif
    return &force_chunk_sse2;
}

float age_fraction(const ForcePlan& plan, std::uint32_t i) {
    if (!plan.ages) return 0.0f;
    const float life = plan.lifetime[i];
    return life > 0.0f ? (plan.now - plan.birth[i]) / life : 0.0f;
}

// Speeds above the limit lose their excess but exp(keep_per_second dt) of it.
void limit_range(const ForceTarget& p, const ForcePlan& plan, float dt, std::uint32_t begin, std::uint32_t end) {
    const float keep = plan.limit_clamps ? 0.0f : std::exp(plan.limit_keep_per_second * dt);
    if (plan.limit_curve->keys.empty()) {  // one cap for all: a loop without branches that vectorises
        const float cap = plan.limit_speed;
        float* __restrict vx = p.vx;
        float* __restrict vy = p.vy;
        float* __restrict vz = p.vz;
#pragma omp simd
        for (std::uint32_t i = begin; i < end; ++i) {
            const float s2 = vx[i] * vx[i] + vy[i] * vy[i] + vz[i] * vz[i];
            const float speed = std::sqrt(s2);
            const float scale = s2 > cap * cap ? (cap + (speed - cap) * keep) / speed : 1.0f;
            vx[i] *= scale, vy[i] *= scale, vz[i] *= scale;
        }
        return;
    }
    for (std::uint32_t i = begin; i < end; ++i) {
        const float cap = plan.limit_speed * evaluate(*plan.limit_curve, age_fraction(plan, i));
        const float s2 = p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i];
        if (!(s2 > cap * cap)) continue;
        const float speed = std::sqrt(s2);
        const float scale = (cap + (speed - cap) * keep) / speed;
        p.vx[i] *= scale, p.vy[i] *= scale, p.vz[i] *= scale;
    }
}

}  // namespace

float falloff_weight(FieldFalloff falloff, float start, float q) { return falloff_weight_inline(falloff, start, q); }

PlacedField place_field(const ForceFieldDesc& d, vec3 position, quat orientation, float time) {
    PlacedField f;
    f.kind = d.kind, f.volume = d.volume, f.falloff = d.falloff;
    f.keep_orbit = d.keep_orbit, f.inverse_square = d.inverse_square;
    f.strength = d.strength, f.axis_pull = d.axis_pull, f.softening = d.softening, f.frequency = d.frequency;
    f.radius = d.radius, f.half_height = d.half_height, f.falloff_start = d.falloff_start;
    f.half_extents = d.half_extents;
    f.octaves = d.octaves, f.seed = d.noise_seed;
    f.origin = position;
    const glm::mat3 m = glm::mat3_cast(glm::normalize(orientation));
    for (int c = 0; c < 3; ++c) {
        for (int r = 0; r < 3; ++r) f.m[3 * c + r] = m[c][r];
    }
    const float length = glm::length(d.direction);
    const vec3 unit = length > 0.0f ? d.direction / length : vec3{0.0f, 1.0f, 0.0f};
    f.axis = m * unit;
    f.drift = d.scroll * time;
    return f;
}

bool needs_force_pass(const Forces& forces, bool world_fields) {
    return forces.drag.linear != 0.0f || forces.drag.quadratic != 0.0f || !forces.fields.empty() || world_fields ||
           forces.limit_velocity.enabled;
}

ForceTarget force_target(ParticlePool& pool) {
    return {pool.size, pool.x.data(), pool.y.data(), pool.z.data(), pool.vx.data(), pool.vy.data(), pool.vz.data()};
}

void apply_forces(const ForceTarget& p, const ForcePlan& plan, float dt, TaskSystem& tasks) {
    const std::uint32_t n = p.count;
    const std::uint32_t ranges = (n + kRange - 1) / kRange;
    const ChunkFn chunk = chunk_kernel();
    tasks.for_each_range(ranges, [&](std::uint32_t r, std::uint32_t) {
        const std::uint32_t begin = r * kRange, end = std::min(n, begin + kRange);
        for (std::uint32_t c = begin; c < end; c += kChunk) chunk(p, plan, dt, c, std::min(kChunk, end - c));
        if (plan.limit) limit_range(p, plan, dt, begin, end);
    });
}

void apply_motion(const ForceTarget& p, const ForcePlan& plan, float dt, TaskSystem& tasks) {
    const std::uint32_t n = p.count;
    const std::uint32_t ranges = (n + kRange - 1) / kRange;
    // Without curves the push is the same for all: a loop that vectorises.
    const bool constant = plan.motion_speed_curve->keys.empty() && plan.motion_linear_curve->keys.empty();
    tasks.for_each_range(ranges, [&](std::uint32_t r, std::uint32_t) {
        const std::uint32_t begin = r * kRange, end = std::min(n, begin + kRange);
        if (constant) {
            const float px = plan.motion_linear.x * dt, py = plan.motion_linear.y * dt, pz = plan.motion_linear.z * dt;
            float* __restrict x = p.x;
            float* __restrict y = p.y;
            float* __restrict z = p.z;
#pragma omp simd
            for (std::uint32_t i = begin; i < end; ++i) x[i] += px, y[i] += py, z[i] += pz;
            return;
        }
        for (std::uint32_t i = begin; i < end; ++i) {
            const float t = age_fraction(plan, i);
            const float extra = evaluate(*plan.motion_speed_curve, t) - 1.0f;
            const vec3 push = plan.motion_linear * evaluate(*plan.motion_linear_curve, t);
            p.x[i] += (extra * p.vx[i] + push.x) * dt;
            p.y[i] += (extra * p.vy[i] + push.y) * dt;
            p.z[i] += (extra * p.vz[i] + push.z) * dt;
        }
    });
}

vec3 field_acceleration(const PlacedField& field, vec3 p, vec3 v) {
    float ax = 0.0f, ay = 0.0f, az = 0.0f;
    add_any_sse2(field, &p.x, &p.y, &p.z, &v.x, &v.y, &v.z, &ax, &ay, &az, 1, 0.0f);
    return {ax, ay, az};
}

}  // namespace mote::detail
