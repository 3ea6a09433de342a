// The per-particle kernels of a substep, included by contact_passes.cpp once
// per instruction set (KERNEL_ATTR: the target attribute; KERNEL_NAME: the
// suffix), so the same source is compiled for SSE2 and AVX2 and picked at run
// time. Every lane does the same IEEE operations in either: the same bits.

template <bool First, bool Ages, bool LifetimeColumn, bool RadiusColumn, bool Anchored>
KERNEL_ATTR void KERNEL_NAME(predict_range)(CollisionParticles& p, std::uint8_t* __restrict dead,
                                            std::uint32_t* __restrict hits, const PredictPass& u, std::uint32_t begin,
                                            std::uint32_t end, PredictOut& out) {
    float* __restrict x = p.x;
    float* __restrict y = p.y;
    float* __restrict z = p.z;
    float* __restrict vx = p.vx;
    float* __restrict vy = p.vy;
    float* __restrict vz = p.vz;
    float* __restrict sx = p.sx;
    float* __restrict sy = p.sy;
    float* __restrict sz = p.sz;
    float* __restrict tx = p.tx;
    float* __restrict ty = p.ty;
    float* __restrict tz = p.tz;
    const float* __restrict birth = u.birth_time;
    const float* __restrict lifetime = u.lifetime.data;
    const float* __restrict radius = p.radius.data;
    const float* __restrict ax = u.anchor[0];
    const float* __restrict ay = u.anchor[1];
    const float* __restrict az = u.anchor[2];
    const float h = p.dt, now = u.now, life_constant = u.lifetime.constant;
    const float dvx = u.acceleration.x * h, dvy = u.acceleration.y * h, dvz = u.acceleration.z * h;
    float lox = kInf, loy = kInf, loz = kInf, hix = -kInf, hiy = -kInf, hiz = -kInf;
    float max_radius = 0.0f, displacement2 = 0.0f, speed2 = 0.0f;
#pragma omp simd reduction(min : lox, loy, loz) reduction(max : hix, hiy, hiz, max_radius, displacement2, speed2)
    for (std::size_t i = begin; i < end; ++i) {
        const float ux = vx[i] + dvx, uy = vy[i] + dvy, uz = vz[i] + dvz;
        const float nx = x[i] + ux * h, ny = y[i] + uy * h, nz = z[i] + uz * h;
        x[i] = nx, y[i] = ny, z[i] = nz;
        sx[i] = nx, sy[i] = ny, sz[i] = nz;
        tx[i] = 0.0f, ty[i] = 0.0f, tz[i] = 0.0f;
        vx[i] = ux, vy[i] = uy, vz[i] = uz;
        hits[i] = 0;
        // Only the first substep's particles may be dead here (the expired,
        // until the broad phase removes them); a kill boundary's later deaths
        // may count in the bounds and the displacement, which only makes them
        // larger.
        bool live = true;
        if constexpr (First) {
            if constexpr (Ages) {
                const float life = LifetimeColumn ? lifetime[i] : life_constant;
                live = now - birth[i] < life;
            }
            dead[i] = live ? 0 : 1;
        }
        lox = lesser(lox, live ? nx : kInf), loy = lesser(loy, live ? ny : kInf), loz = lesser(loz, live ? nz : kInf);
        hix = greater(hix, live ? nx : -kInf), hiy = greater(hiy, live ? ny : -kInf),
        hiz = greater(hiz, live ? nz : -kInf);
        speed2 = greater(speed2, live ? ux * ux + uy * uy + uz * uz : 0.0f);
        if constexpr (RadiusColumn) max_radius = greater(max_radius, live ? radius[i] : 0.0f);
        if constexpr (Anchored) {
            const float ex = nx - ax[i], ey = ny - ay[i], ez = nz - az[i];
            displacement2 = greater(displacement2, live ? ex * ex + ey * ey + ez * ez : 0.0f);
        }
    }
    // Counted apart: a count in the loop above keeps it from vectorising.
    std::uint32_t expired = 0;
    if constexpr (First && Ages) {
        for (std::size_t i = begin; i < end; ++i) expired += dead[i];
    }
    out.expired = expired;
    out.lo[0] = lox, out.lo[1] = loy, out.lo[2] = loz, out.hi[0] = hix, out.hi[1] = hiy, out.hi[2] = hiz;
    out.max_radius = max_radius, out.displacement2 = displacement2, out.speed2 = speed2;
}

template <BoundaryType Shape, bool Kill, bool Friction, bool RadiusColumn>
KERNEL_ATTR void KERNEL_NAME(project_range)(CollisionParticles& p, std::uint8_t* __restrict dead,
                                            std::uint32_t* __restrict hits, const Walls& w, std::uint32_t begin,
                                            std::uint32_t end, std::uint32_t& out) {
    float* __restrict x = p.x;
    float* __restrict y = p.y;
    float* __restrict z = p.z;
    float* __restrict tx = p.tx;
    float* __restrict ty = p.ty;
    float* __restrict tz = p.tz;
    const float* __restrict vx = p.vx;
    const float* __restrict vy = p.vy;
    const float* __restrict vz = p.vz;
    const float* __restrict sx = p.sx;
    const float* __restrict sy = p.sy;
    const float* __restrict sz = p.sz;
    const float* __restrict radius = p.radius.data;
    const float radius_constant = p.radius.constant;
    std::uint32_t count = 0;
#pragma omp simd reduction(+ : count)
    for (std::size_t i = begin; i < end; ++i) {
        const bool live = Kill ? dead[i] == 0 : true;
        Moving m{x[i], y[i], z[i], tx[i], ty[i], tz[i], vx[i], vy[i], vz[i], hits[i]};
        if constexpr (Friction) m.sx = sx[i], m.sy = sy[i], m.sz = sz[i];
        const float r = RadiusColumn ? radius[i] : radius_constant;
        const std::uint32_t touched = project<Shape, Kill, Friction>(w, r, m);
        count += (live & ((touched & kWallBits) != 0)) ? 1u : 0u;
        if constexpr (Kill) {
            dead[i] = static_cast<std::uint8_t>(dead[i] | static_cast<std::uint8_t>(touched != 0));
        } else {
            x[i] = m.qx, y[i] = m.qy, z[i] = m.qz;
            tx[i] = m.tx, ty[i] = m.ty, tz[i] = m.tz;
            hits[i] = hits[i] | touched;
        }
    }
    out = count;
}

template <BoundaryType Shape, bool Kill, bool Friction, bool RadiusColumn, bool Measure>
KERNEL_ATTR void KERNEL_NAME(derive_range)(CollisionParticles& p, std::uint8_t* __restrict dead,
                                           std::uint32_t* __restrict hits, const Walls& w, vec3 origin,
                                           std::uint32_t begin, std::uint32_t end, DeriveOut& out) {
    float* __restrict x = p.x;
    float* __restrict y = p.y;
    float* __restrict z = p.z;
    float* __restrict vx = p.vx;
    float* __restrict vy = p.vy;
    float* __restrict vz = p.vz;
    const float* __restrict sx = p.sx;
    const float* __restrict sy = p.sy;
    const float* __restrict sz = p.sz;
    const float* __restrict tx = p.tx;
    const float* __restrict ty = p.ty;
    const float* __restrict tz = p.tz;
    const float* __restrict radius = p.radius.data;
    const float radius_constant = p.radius.constant;
    const float inverse_dt = p.dt > 0.0f ? 1.0f / p.dt : 0.0f;
    float d2 = 0.0f, s2 = 0.0f;
    float lox = kInf, loy = kInf, loz = kInf, hix = -kInf, hiy = -kInf, hiz = -kInf;
#pragma omp simd reduction(max : d2, s2, hix, hiy, hiz) reduction(min : lox, loy, loz)
    for (std::size_t i = begin; i < end; ++i) {
        const float bx = vx[i], by = vy[i], bz = vz[i];
        Moving m{x[i], y[i], z[i], tx[i], ty[i], tz[i], bx, by, bz, hits[i], sx[i], sy[i], sz[i]};
        const float r = RadiusColumn ? radius[i] : radius_constant;
        const std::uint32_t now_touched = project<Shape, Kill, Friction>(w, r, m);
        bool live = Kill ? dead[i] == 0 : true;  // see project_range
        const float qx = m.qx, qy = m.qy, qz = m.qz;
        // The motion the contacts made: all they moved it by, but the moves that were no motion.
        float ux = bx + (qx - sx[i] - m.tx) * inverse_dt, uy = by + (qy - sy[i] - m.ty) * inverse_dt,
              uz = bz + (qz - sz[i] - m.tz) * inverse_dt;
        if constexpr (Kill) {
            dead[i] = static_cast<std::uint8_t>(dead[i] | static_cast<std::uint8_t>(now_touched != 0));
            hits[i] = (live & (now_touched != 0)) ? 1u : 0u;  // killed now
            live = live & (now_touched == 0);
        } else {
            const std::uint32_t touched = hits[i] | now_touched;
            hits[i] = touched;
            bounce<Shape>(w, touched, qx, qy, qz, bx, by, bz, ux, uy, uz);
        }
        x[i] = live ? qx : x[i], y[i] = live ? qy : y[i], z[i] = live ? qz : z[i];
        vx[i] = live ? ux : bx, vy[i] = live ? uy : by, vz[i] = live ? uz : bz;
        if constexpr (Measure) {
            const float ox = qx - origin.x, oy = qy - origin.y, oz = qz - origin.z;
            d2 = greater(d2, live ? ox * ox + oy * oy + oz * oz : 0.0f);
            s2 = greater(s2, live ? ux * ux + uy * uy + uz * uz : 0.0f);
            lox = lesser(lox, live ? qx : kInf), loy = lesser(loy, live ? qy : kInf),
            loz = lesser(loz, live ? qz : kInf);
            hix = greater(hix, live ? qx : -kInf), hiy = greater(hiy, live ? qy : -kInf),
            hiz = greater(hiz, live ? qz : -kInf);
        }
    }
    // Counted apart: a count in the loop above keeps it from vectorising.
    std::uint32_t count = 0;
    for (std::size_t i = begin; i < end; ++i) count += (hits[i] & kWallBits) != 0 ? 1u : 0u;
    out.hits = count, out.d2 = d2, out.s2 = s2;
    out.lo[0] = lox, out.lo[1] = loy, out.lo[2] = loz, out.hi[0] = hix, out.hi[1] = hiy, out.hi[2] = hiz;
}
