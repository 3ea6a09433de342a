// The fused pass's kernel, included by free_update.cpp once per instruction
// set (KERNEL_ATTR: the target attribute; KERNEL_NAME: the suffix), so the
// same source is compiled for SSE2 and AVX2 and picked at run time. Every
// lane does the same IEEE operations in either: the same bits.

// One axis of a box: reflect (scaled by e) if crossing while moving out, else clamp.
KERNEL_ATTR inline void KERNEL_NAME(box_axis)(float& p, float& v, float lo, float hi, float restitution,
                                              float threshold, std::uint32_t& hit) {
    const bool below = p<lo, above = p> hi;
    const bool out_moving = (below & (v < 0.0f)) | (above & (v > 0.0f));
    const float e = std::abs(v) < threshold ? 0.0f : restitution;
    const float wall = below ? lo : hi;
    const float depth = lesser(std::abs(p - wall), hi - lo);
    const float mirrored = below ? lo + e * depth : hi - e * depth;
    p = out_moving ? mirrored : (below ? lo : (above ? hi : p));
    v = out_moving ? -e * v : v;
    hit |= static_cast<std::uint32_t>(below | above);
}

// Friction after a bounce off a wall of inward normal n whose normal
// velocity changed by `change` (friction.hpp): the tangential velocity u_t
// loses its share, and the update's motion along the wall (u_t dt) as much.
KERNEL_ATTR inline void KERNEL_NAME(rub)(float& px, float& py, float& pz, float& ux, float& uy, float& uz, float nx,
                                         float ny, float nz, float change, float dt, float mu_s, float mu_d) {
    const float un = ux * nx + uy * ny + uz * nz;
    const float tx = ux - un * nx, ty = uy - un * ny, tz = uz - un * nz;
    const float cut = friction_scale(std::sqrt(tx * tx + ty * ty + tz * tz), change, mu_s, mu_d);
    ux -= tx * cut, uy -= ty * cut, uz -= tz * cut;
    px -= tx * cut * dt, py -= ty * cut * dt, pz -= tz * cut * dt;
}

template <BoundaryType Shape, bool Kill, bool Friction, bool Ages, bool RadiusColumn, bool LifetimeColumn, bool Measure>
KERNEL_ATTR void KERNEL_NAME(range_pass)(ParticlePool& pool, const FreeUpdate& u, std::uint8_t* __restrict dead,
                                         std::uint32_t begin, std::uint32_t end, RangeOut& out) {
    float* __restrict x = pool.x.data();
    float* __restrict y = pool.y.data();
    float* __restrict z = pool.z.data();
    float* __restrict vx = pool.vx.data();
    float* __restrict vy = pool.vy.data();
    float* __restrict vz = pool.vz.data();
    const float* __restrict birth = pool.birth_time.data();
    const float* __restrict radius = u.radius.data;
    const float* __restrict lifetime = u.lifetime.data;
    const float dvx = u.acceleration.x * u.dt, dvy = u.acceleration.y * u.dt, dvz = u.acceleration.z * u.dt;
    const float dt = u.dt, now = u.now, threshold = u.restitution_threshold;
    const float lifetime_constant = u.lifetime.constant, radius_constant = u.radius.constant;
    const Boundary b = Shape == BoundaryType::none ? Boundary{} : *u.boundary;
    const float e = b.restitution;
    const float mu_s = u.static_friction, mu_d = u.dynamic_friction;
    const vec3 n = plane_unit_normal(b);
    const vec3 o = u.origin;

    std::uint32_t expired = 0, hits = 0;
    float d2max = 0.0f, s2max = 0.0f;
    constexpr float inf = std::numeric_limits<float>::infinity();
    float lox = inf, loy = inf, loz = inf, hix = -inf, hiy = -inf, hiz = -inf;

    // min, max and + reductions are exact in any order, so vectorising them
    // changes no result; the pragma lets the compiler do so without fast-math.
#pragma omp simd reduction(+ : expired, hits) reduction(max : d2max, s2max, hix, hiy, hiz) reduction(min : lox, loy, loz)
    for (std::size_t i = begin; i < end; ++i) {
        float px = x[i], py = y[i], pz = z[i];
        float ux = vx[i] + dvx, uy = vy[i] + dvy, uz = vz[i] + dvz;
        px += ux * dt, py += uy * dt, pz += uz * dt;

        std::uint32_t gone = 0;
        if constexpr (Ages) {
            const float life = LifetimeColumn ? lifetime[i] : lifetime_constant;
            gone = static_cast<std::uint32_t>(now - birth[i] >= life);
            expired += gone;
        }
        const float r = RadiusColumn ? radius[i] : radius_constant;
        std::uint32_t hit = 0;
        if constexpr (Shape == BoundaryType::plane) {
            const float s = plane_clearance(n, b.plane_distance, px, py, pz, r);
            const float vn = n.x * ux + n.y * uy + n.z * uz;
            const bool inside = s >= 0.0f;
            hit = static_cast<std::uint32_t>(!inside);
            if constexpr (!Kill) {
                const bool into = (!inside) & (vn < 0.0f);
                const float ev = -vn < threshold ? 0.0f : e;
                const float push = inside ? 0.0f : (into ? -(1.0f + ev) * s : -s);
                const float dv = into ? -(1.0f + ev) * vn : 0.0f;
                px += push * n.x, py += push * n.y, pz += push * n.z;
                ux += dv * n.x, uy += dv * n.y, uz += dv * n.z;
                if constexpr (Friction) KERNEL_NAME(rub)(px, py, pz, ux, uy, uz, n.x, n.y, n.z, dv, dt, mu_s, mu_d);
            }
        } else if constexpr (Shape == BoundaryType::sphere) {
            const float room = sphere_room(b, r);
            const float dx = px - b.sphere_center.x, dy = py - b.sphere_center.y, dz = pz - b.sphere_center.z;
            const float dd = dx * dx + dy * dy + dz * dz;
            const bool inside = dd <= room * room;
            hit = static_cast<std::uint32_t>(!inside);
            if constexpr (!Kill) {
                const float d = std::sqrt(dd);
                const float inv = d > 0.0f ? 1.0f / d : 0.0f;
                const float nx = -dx * inv, ny = -dy * inv, nz = -dz * inv;  // inward
                const float vn = nx * ux + ny * uy + nz * uz;
                const bool into = (!inside) & (vn < 0.0f);
                const float ev = -vn < threshold ? 0.0f : e;
                const float target = into ? room - lesser(ev * (d - room), room) : room;
                const float scale = inside ? 1.0f : target * inv;
                px = b.sphere_center.x + dx * scale, py = b.sphere_center.y + dy * scale,
                pz = b.sphere_center.z + dz * scale;
                const float dv = into ? -(1.0f + ev) * vn : 0.0f;
                ux += dv * nx, uy += dv * ny, uz += dv * nz;
                if constexpr (Friction) KERNEL_NAME(rub)(px, py, pz, ux, uy, uz, nx, ny, nz, dv, dt, mu_s, mu_d);
            }
        } else if constexpr (Shape == BoundaryType::box) {
            const AxisRange ax = box_axis_range(b.box_min.x, b.box_max.x, r);
            const AxisRange ay = box_axis_range(b.box_min.y, b.box_max.y, r);
            const AxisRange az = box_axis_range(b.box_min.z, b.box_max.z, r);
            const float lx = ax.lo, ly = ay.lo, lz = az.lo, hx = ax.hi, hy = ay.hi, hz = az.hi;
            if constexpr (Kill) {
                hit = static_cast<std::uint32_t>((px < lx) | (px > hx) | (py < ly) | (py > hy) | (pz < lz) | (pz > hz));
            } else {
                const float bx = ux, by = uy, bz = uz;
                KERNEL_NAME(box_axis)(px, ux, lx, hx, e, threshold, hit);
                KERNEL_NAME(box_axis)(py, uy, ly, hy, e, threshold, hit);
                KERNEL_NAME(box_axis)(pz, uz, lz, hz, e, threshold, hit);
                if constexpr (Friction) {  // each wall's bounce rubs the motion along it, the x walls first
                    KERNEL_NAME(rub)(px, py, pz, ux, uy, uz, 1.0f, 0.0f, 0.0f, std::abs(ux - bx), dt, mu_s, mu_d);
                    KERNEL_NAME(rub)(px, py, pz, ux, uy, uz, 0.0f, 1.0f, 0.0f, std::abs(uy - by), dt, mu_s, mu_d);
                    KERNEL_NAME(rub)(px, py, pz, ux, uy, uz, 0.0f, 0.0f, 1.0f, std::abs(uz - bz), dt, mu_s, mu_d);
                }
            }
        }
        if constexpr (Shape != BoundaryType::none) {
            if constexpr (Ages) hit &= 1u - gone;  // the dead take no part in the boundary
            hits += hit;
            if constexpr (Kill) gone |= hit;
        }
        if constexpr (Ages || Kill) dead[i] = static_cast<std::uint8_t>(gone);
        x[i] = px, y[i] = py, z[i] = pz;
        vx[i] = ux, vy[i] = uy, vz[i] = uz;
        if constexpr (Measure) {  // the dead are left out
            const bool live = gone == 0;
            const float ox = px - o.x, oy = py - o.y, oz = pz - o.z;
            d2max = greater(d2max, live ? ox * ox + oy * oy + oz * oz : 0.0f);
            s2max = greater(s2max, live ? ux * ux + uy * uy + uz * uz : 0.0f);
            lox = lesser(lox, live ? px : inf), loy = lesser(loy, live ? py : inf), loz = lesser(loz, live ? pz : inf);
            hix = greater(hix, live ? px : -inf), hiy = greater(hiy, live ? py : -inf),
            hiz = greater(hiz, live ? pz : -inf);
        }
    }
    out.expired = expired, out.hits = hits, out.d2 = d2max, out.s2 = s2max;
    out.lo[0] = lox, out.lo[1] = loy, out.lo[2] = loz, out.hi[0] = hix, out.hi[1] = hiy, out.hi[2] = hiz;
}
