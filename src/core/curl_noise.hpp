#pragma once
// Deterministic curl noise (Bridson et al. 2007, "Curl-noise for procedural
// fluid flow"): the curl of a vector potential whose three components are
// independent gradient-noise fields. A curl has no divergence, so particles
// moved by it swirl without bunching up or thinning out.
//
// Written for a later GLSL port: pure float and 32-bit unsigned integer
// arithmetic (an integer hash instead of a permutation table, one fixed
// table of gradients, no library call but floor), the same bits on every
// platform that does IEEE float without contraction (the project builds
// with -ffp-contract=off).

#include <cmath>
#include <cstdint>

#include "mote/math.hpp"

namespace mote::detail::noise {

/// A 32-bit hash of a lattice point and a seed (a variant of the murmur3 finaliser).
inline std::uint32_t hash(std::int32_t x, std::int32_t y, std::int32_t z, std::uint32_t seed) {
    std::uint32_t h = seed * 0x9E3779B9u;
    h ^= static_cast<std::uint32_t>(x) * 0x85EBCA6Bu;
    h = (h ^ (h >> 15)) * 0x2C1B3C6Du;
    h ^= static_cast<std::uint32_t>(y) * 0xC2B2AE35u;
    h = (h ^ (h >> 12)) * 0x297A2D39u;
    h ^= static_cast<std::uint32_t>(z) * 0x27D4EB2Fu;
    h = (h ^ (h >> 15)) * 0x85EBCA6Bu;
    return h ^ (h >> 16);
}

/// Perlin's twelve edge gradients, four of them twice to make sixteen
/// (his "improved noise"): one fixed table, indexed by the hash's top bits
/// without a branch or a division.
inline constexpr float kGradients[16][3] = {{1, 1, 0},  {-1, 1, 0},  {1, -1, 0}, {-1, -1, 0}, {1, 0, 1},  {-1, 0, 1},
                                            {1, 0, -1}, {-1, 0, -1}, {0, 1, 1},  {0, -1, 1},  {0, 1, -1}, {0, -1, -1},
                                            {1, 1, 0},  {0, -1, 1},  {-1, 1, 0}, {0, -1, -1}};

inline vec3 gradient(std::uint32_t h) {
    const float* g = kGradients[h >> 28];
    return {g[0], g[1], g[2]};
}

/// Gradient noise at p with its analytic gradient (quintic fade, Inigo
/// Quilez's formulation): value in about [-1, 1] and d value / d p.
struct Sample {
    float value;
    vec3 gradient;
};

inline Sample gradient_noise(vec3 p, std::uint32_t seed) {
    const vec3 cell{std::floor(p.x), std::floor(p.y), std::floor(p.z)};
    const auto ix = static_cast<std::int32_t>(cell.x), iy = static_cast<std::int32_t>(cell.y),
               iz = static_cast<std::int32_t>(cell.z);
    const vec3 f = p - cell;
    const vec3 u = f * f * f * (f * (f * 6.0f - 15.0f) + 10.0f);
    const vec3 du = 30.0f * f * f * (f * (f - 2.0f) + 1.0f);
    const vec3 ga = gradient(hash(ix, iy, iz, seed)), gb = gradient(hash(ix + 1, iy, iz, seed));
    const vec3 gc = gradient(hash(ix, iy + 1, iz, seed)), gd = gradient(hash(ix + 1, iy + 1, iz, seed));
    const vec3 ge = gradient(hash(ix, iy, iz + 1, seed)), gf = gradient(hash(ix + 1, iy, iz + 1, seed));
    const vec3 gg = gradient(hash(ix, iy + 1, iz + 1, seed)), gh = gradient(hash(ix + 1, iy + 1, iz + 1, seed));
    const float va = glm::dot(ga, f), vb = glm::dot(gb, f - vec3{1, 0, 0});
    const float vc = glm::dot(gc, f - vec3{0, 1, 0}), vd = glm::dot(gd, f - vec3{1, 1, 0});
    const float ve = glm::dot(ge, f - vec3{0, 0, 1}), vf = glm::dot(gf, f - vec3{1, 0, 1});
    const float vg = glm::dot(gg, f - vec3{0, 1, 1}), vh = glm::dot(gh, f - vec3{1, 1, 1});
    const float k1 = vb - va, k2 = vc - va, k3 = ve - va;
    const float k4 = va - vb - vc + vd, k5 = va - vc - ve + vg, k6 = va - vb - ve + vf;
    const float k7 = -va + vb + vc - vd + ve - vf - vg + vh;
    Sample s;
    s.value =
        va + u.x * k1 + u.y * k2 + u.z * k3 + u.x * u.y * k4 + u.y * u.z * k5 + u.z * u.x * k6 + u.x * u.y * u.z * k7;
    const vec3 g = ga + u.x * (gb - ga) + u.y * (gc - ga) + u.z * (ge - ga) + u.x * u.y * (ga - gb - gc + gd) +
                   u.y * u.z * (ga - gc - ge + gg) + u.z * u.x * (ga - gb - ge + gf) +
                   u.x * u.y * u.z * (-ga + gb + gc - gd + ge - gf - gg + gh);
    const vec3 d{k1 + u.y * k4 + u.z * k6 + u.y * u.z * k7, k2 + u.z * k5 + u.x * k4 + u.z * u.x * k7,
                 k3 + u.x * k6 + u.y * k5 + u.x * u.y * k7};
    s.gradient = g + du * d;
    return s;
}

/// The curl of the potential (N0, N1, N2) at p, N_k gradient noise of seed
/// `seed` + k, summed over `octaves`: each doubles the frequency and halves
/// the amplitude. Octave o adds 0.5^o times the curl of N(2^o p) / 2^o (the
/// curl in the octave's own coordinates, so every octave has speeds of the
/// same order before its amplitude); each term is the curl of a field, so
/// the sum has no divergence.
inline vec3 curl(vec3 p, std::uint32_t seed, std::uint32_t octaves) {
    vec3 sum{0.0f};
    float scale = 1.0f, amplitude = 1.0f;
    for (std::uint32_t o = 0; o < octaves; ++o) {
        const vec3 q = p * scale;
        const vec3 a = gradient_noise(q, seed).gradient;
        const vec3 b = gradient_noise(q + vec3{31.416f, 47.853f, 12.679f}, seed + 1u).gradient;
        const vec3 c = gradient_noise(q + vec3{-19.1f, 63.7f, -41.3f}, seed + 2u).gradient;
        // curl (A, B, C) = (dC/dy - dB/dz, dA/dz - dC/dx, dB/dx - dA/dy)
        sum += amplitude * vec3{c.y - b.z, a.z - c.x, b.x - a.y};
        scale *= 2.0f;
        amplitude *= 0.5f;
    }
    return sum;
}

}  // namespace mote::detail::noise
