// The force pass's kernels, included by forces.cpp once per instruction set
// (kernel_variants.inl), so the same source is compiled for SSE2 and AVX2 and
// picked at run time. Each field is a loop over a chunk of particles with the
// field's numbers constant (specialised on its kind and volume): straight
// line code the compiler vectorises. Every lane does the same IEEE
// operations in either set: the same bits.

// The weight of a field at local point l: its volume's gate times its falloff.
template <FieldVolume Volume>
KERNEL_ATTR inline float KERNEL_NAME(weight)(const Gate& g, float lx, float ly, float lz) {
    if constexpr (Volume == FieldVolume::everywhere) {
        return 1.0f;
    } else {
        float q = 0.0f;
        if constexpr (Volume == FieldVolume::sphere) {
            q = std::sqrt(lx * lx + ly * ly + lz * lz) * g.inv_radius;
        } else if constexpr (Volume == FieldVolume::box) {
            q = greater(greater(std::abs(lx) * g.inv_hx, std::abs(ly) * g.inv_hy), std::abs(lz) * g.inv_hz);
        } else {
            const float cy = lesser(greater(ly, -g.half_height), g.half_height);
            const float dy = ly - cy;
            q = std::sqrt(lx * lx + dy * dy + lz * lz) * g.inv_radius;
        }
        const float ramp = lesser(greater((1.0f - q) * g.inv_span, 0.0f), 1.0f);
        const float eased = ramp * ramp * (3.0f - 2.0f * ramp);
        const float w = g.ramp != 0.0f ? (g.ease != 0.0f ? eased : ramp) : 1.0f;
        return q <= 1.0f ? w : 0.0f;
    }
}

// Adds field f's acceleration, weighted, to a[] for particles [0, n) of the chunk.
// Not inlined: inlined into the switches below, GCC leaves the loop scalar.
template <ForceFieldKind Kind, FieldVolume Volume>
KERNEL_ATTR __attribute__((noinline)) void KERNEL_NAME(add_field)(
    const PlacedField& f, const float* __restrict x, const float* __restrict y, const float* __restrict z,
    const float* __restrict vx, const float* __restrict vy, const float* __restrict vz, float* __restrict ax,
    float* __restrict ay, float* __restrict az, std::uint32_t n, float dt) {
    const Gate gate{1.0f / f.radius,
                    f.half_height,
                    1.0f / f.half_extents.x,
                    1.0f / f.half_extents.y,
                    1.0f / f.half_extents.z,
                    1.0f / (1.0f - f.falloff_start),
                    f.falloff != FieldFalloff::none ? 1.0f : 0.0f,
                    f.falloff == FieldFalloff::smooth ? 1.0f : 0.0f};
    const float inv_softening = 1.0f / f.softening;
    const float m0 = f.m[0], m1 = f.m[1], m2 = f.m[2], m3 = f.m[3], m4 = f.m[4], m5 = f.m[5], m6 = f.m[6], m7 = f.m[7],
                m8 = f.m[8];
    const float ox = f.origin.x, oy = f.origin.y, oz = f.origin.z;
    const float kx = f.axis.x, ky = f.axis.y, kz = f.axis.z;
    const float strength = f.strength, softening = f.softening, axis_pull = f.axis_pull;
    const float inverse_square = f.inverse_square ? 1.0f : 0.0f, keep_orbit = f.keep_orbit ? 1.0f : 0.0f;
    const float frequency = f.frequency;
    const vec3 drift = f.drift;
    const std::uint32_t seed = f.seed, octaves = f.octaves;
#pragma omp simd
    for (std::uint32_t i = 0; i < n; ++i) {
        const float dx = x[i] - ox, dy = y[i] - oy, dz = z[i] - oz;
        // The field frame's coordinates (rows of the transpose).
        const float lx = m0 * dx + m1 * dy + m2 * dz;
        const float ly = m3 * dx + m4 * dy + m5 * dz;
        const float lz = m6 * dx + m7 * dy + m8 * dz;
        const float w = KERNEL_NAME(weight)<Volume>(gate, lx, ly, lz);
        float gx = 0.0f, gy = 0.0f, gz = 0.0f;
        if constexpr (Kind == ForceFieldKind::directional) {
            gx = strength * kx, gy = strength * ky, gz = strength * kz;
        } else if constexpr (Kind == ForceFieldKind::drag) {
            gx = -strength * vx[i], gy = -strength * vy[i], gz = -strength * vz[i];
        } else if constexpr (Kind == ForceFieldKind::attractor) {
            const float d = std::sqrt(dx * dx + dy * dy + dz * dz);
            const float inv = 1.0f / greater(d, 1e-30f);
            const float far = greater(d, softening);
            const float base = inverse_square != 0.0f ? 1.0f / (far * far) : 1.0f;
            const float pull = d > 0.0f ? strength * base * lesser(d * inv_softening, 1.0f) : 0.0f;
            gx = -dx * inv * pull, gy = -dy * inv * pull, gz = -dz * inv * pull;
        } else if constexpr (Kind == ForceFieldKind::vortex) {
            const float along = dx * kx + dy * ky + dz * kz;
            const float rx = dx - along * kx, ry = dy - along * ky, rz = dz - along * kz;
            const float d = std::sqrt(rx * rx + ry * ry + rz * rz);
            const float inv = d > 0.0f ? 1.0f / greater(d, 1e-30f) : 0.0f;
            const float nx = rx * inv, ny = ry * inv, nz = rz * inv;                             // outward
            const float tx = ky * nz - kz * ny, ty = kz * nx - kx * nz, tz = kx * ny - ky * nx;  // axis x out
            // The tangential speed at mid-step, after half the push: with the
            // speed at the step's start the orbit would widen by (v dt / d)^2 / 2 a step.
            const float vt = vx[i] * tx + vy[i] * ty + vz[i] * tz + 0.5f * w * strength * dt;
            const float inward = axis_pull + (keep_orbit != 0.0f ? vt * vt * inv : 0.0f);
            gx = strength * tx - inward * nx, gy = strength * ty - inward * ny, gz = strength * tz - inward * nz;
        } else {  // turbulence: curl noise in the field's frame, turned back (scalar: the octaves loop)
            const vec3 p{(lx - drift.x) * frequency, (ly - drift.y) * frequency, (lz - drift.z) * frequency};
            const vec3 c = noise::curl(p, seed, octaves) * strength;
            gx = m0 * c.x + m3 * c.y + m6 * c.z;
            gy = m1 * c.x + m4 * c.y + m7 * c.z;
            gz = m2 * c.x + m5 * c.y + m8 * c.z;
        }
        ax[i] += w * gx, ay[i] += w * gy, az[i] += w * gz;
    }
}

template <FieldVolume Volume>
KERNEL_ATTR void KERNEL_NAME(add_kind)(const PlacedField& f, const float* x, const float* y, const float* z,
                                       const float* vx, const float* vy, const float* vz, float* ax, float* ay,
                                       float* az, std::uint32_t n, float dt) {
    switch (f.kind) {
        case ForceFieldKind::directional:
            return KERNEL_NAME(add_field)<ForceFieldKind::directional, Volume>(f, x, y, z, vx, vy, vz, ax, ay, az, n,
                                                                               dt);
        case ForceFieldKind::vortex:
            return KERNEL_NAME(add_field)<ForceFieldKind::vortex, Volume>(f, x, y, z, vx, vy, vz, ax, ay, az, n, dt);
        case ForceFieldKind::attractor:
            return KERNEL_NAME(add_field)<ForceFieldKind::attractor, Volume>(f, x, y, z, vx, vy, vz, ax, ay, az, n, dt);
        case ForceFieldKind::turbulence:
            return KERNEL_NAME(add_field)<ForceFieldKind::turbulence, Volume>(f, x, y, z, vx, vy, vz, ax, ay, az, n,
                                                                              dt);
        case ForceFieldKind::drag:
            return KERNEL_NAME(add_field)<ForceFieldKind::drag, Volume>(f, x, y, z, vx, vy, vz, ax, ay, az, n, dt);
    }
}

KERNEL_ATTR inline void KERNEL_NAME(add_any)(const PlacedField& f, const float* x, const float* y, const float* z,
                                             const float* vx, const float* vy, const float* vz, float* ax, float* ay,
                                             float* az, std::uint32_t n, float dt) {
    switch (f.volume) {
        case FieldVolume::everywhere:
            return KERNEL_NAME(add_kind)<FieldVolume::everywhere>(f, x, y, z, vx, vy, vz, ax, ay, az, n, dt);
        case FieldVolume::sphere:
            return KERNEL_NAME(add_kind)<FieldVolume::sphere>(f, x, y, z, vx, vy, vz, ax, ay, az, n, dt);
        case FieldVolume::box:
            return KERNEL_NAME(add_kind)<FieldVolume::box>(f, x, y, z, vx, vy, vz, ax, ay, az, n, dt);
        case FieldVolume::capsule:
            return KERNEL_NAME(add_kind)<FieldVolume::capsule>(f, x, y, z, vx, vy, vz, ax, ay, az, n, dt);
    }
}

// Gravity and wind, the fields, then the velocity: drag implicitly
// (v' = (v + a dt) / (1 + k dt), stable for any k dt, and its fixed point is
// exactly the terminal velocity a / k).
KERNEL_ATTR void KERNEL_NAME(force_chunk)(const ForceTarget& p, const ForcePlan& plan, float dt, std::uint32_t begin,
                                          std::uint32_t n) {
    float ax[kChunk], ay[kChunk], az[kChunk];
    float* __restrict vx = p.vx + begin;
    float* __restrict vy = p.vy + begin;
    float* __restrict vz = p.vz + begin;
    const float* x = p.x + begin;
    const float* y = p.y + begin;
    const float* z = p.z + begin;
    const float gx = plan.acceleration.x, gy = plan.acceleration.y, gz = plan.acceleration.z;
    for (std::uint32_t i = 0; i < n; ++i) ax[i] = gx, ay[i] = gy, az[i] = gz;
    for (std::uint32_t k = 0; k < plan.field_count; ++k) {
        KERNEL_NAME(add_any)(plan.fields[k], x, y, z, vx, vy, vz, ax, ay, az, n, dt);
    }
    const float lin = plan.drag_linear, quad = plan.drag_quadratic;
    float k[kChunk];
#pragma omp simd
    for (std::uint32_t i = 0; i < n; ++i) k[i] = lin + quad * std::sqrt(vx[i] * vx[i] + vy[i] * vy[i] + vz[i] * vz[i]);
    if (plan.drag_by_radius) {  // times pi r^2 / m, from the columns where they are stored
        constexpr float pi = 3.14159265358979f;
        const float* __restrict r = plan.radius.data != nullptr ? plan.radius.data + begin : nullptr;
        const float* __restrict im = plan.inv_mass.data != nullptr ? plan.inv_mass.data + begin : nullptr;
        const float rc = plan.radius.constant, imc = plan.inv_mass.constant;
        if (r != nullptr) {
#pragma omp simd
            for (std::uint32_t i = 0; i < n; ++i) k[i] *= pi * r[i] * r[i];
        } else {
            for (std::uint32_t i = 0; i < n; ++i) k[i] *= pi * rc * rc;
        }
        if (im != nullptr) {
#pragma omp simd
            for (std::uint32_t i = 0; i < n; ++i) k[i] *= im[i];
        } else {
            for (std::uint32_t i = 0; i < n; ++i) k[i] *= imc;
        }
    }
#pragma omp simd
    for (std::uint32_t i = 0; i < n; ++i) {
        const float keep = 1.0f / (1.0f + k[i] * dt);
        vx[i] = (vx[i] + ax[i] * dt) * keep, vy[i] = (vy[i] + ay[i] * dt) * keep, vz[i] = (vz[i] + az[i] * dt) * keep;
    }
}
