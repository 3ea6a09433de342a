// The batched pair passes, included by pair_batches.cpp once per instruction
// set: KERNEL_ATTR (the target attribute), KERNEL_NAME (the suffix) and
// KERNEL_LANES (the lane pack, lanes.hpp). A batch of kBatch pairs with no
// particle in common (holes allowed) is computed in lanes, kBatch / width packs one after the
// other; any other batch pair by pair with the scalar functions of
// pair_constraints.hpp, which do the same operations. Either way a batch
// gives what its pairs give one at a time, in order, to the bit.

template <class T>
KERNEL_ATTR inline std::uint32_t KERNEL_NAME(either_dead)(const CollisionParticles& p, std::uint32_t a,
                                                          std::uint32_t b) {
    return static_cast<std::uint32_t>(p.dead[a] | p.dead[b]);
}

/// Lanes of `pairs`: the shares of a and b; false in the mask where neither moves.
template <class T>
KERNEL_ATTR inline typename KERNEL_LANES::V KERNEL_NAME(lane_shares)(const CollisionParticles& p,
                                                                     const std::uint32_t* ia, const std::uint32_t* ib,
                                                                     typename KERNEL_LANES::V& ka,
                                                                     typename KERNEL_LANES::V& kb) {
    using L = KERNEL_LANES;
    if constexpr (T::mass_column) {
        const typename L::V wa = L::gather(p.inv_mass.data, ia), wb = L::gather(p.inv_mass.data, ib);
        const typename L::V w = L::add(wa, wb);
        const typename L::V moves = L::gt(w, L::set(0.0f));
        const typename L::V divisor = L::select(moves, w, L::set(1.0f));
        ka = L::select(moves, L::div(wa, divisor), L::set(0.0f));
        kb = L::select(moves, L::div(wb, divisor), L::set(0.0f));
        return moves;
    } else {
        const bool moves = p.inv_mass.constant > 0.0f;
        ka = kb = L::set(moves ? 0.5f : 0.0f);
        return moves ? L::all() : L::none();
    }
}

/// Lanes that take part: no hole, and (if particles may die) neither dead.
/// Holes read particle 0 (`ia`, `ib` are set so) and are masked here.
template <class T>
KERNEL_ATTR inline typename KERNEL_LANES::V KERNEL_NAME(lane_live)(const CollisionParticles& p, const Pair* pairs,
                                                                   std::uint32_t* ia, std::uint32_t* ib) {
    using L = KERNEL_LANES;
    std::uint32_t blocked[L::width];
    for (int i = 0; i < L::width; ++i) {
        const bool hole = pairs[i].a == kNoParticle;
        ia[i] = hole ? 0u : pairs[i].a, ib[i] = hole ? 0u : pairs[i].b;
        blocked[i] = hole ? 1u : 0u;
        if constexpr (T::may_die) blocked[i] |= KERNEL_NAME(either_dead)<T>(p, ia[i], ib[i]);
    }
    return L::zero(blocked);
}

/// One pack of a whole batch's position pass: pair_push() and
/// solve_pair_position() lane by lane.
template <class T, bool First>
KERNEL_ATTR inline std::uint32_t KERNEL_NAME(position_lanes)(CollisionParticles& p, const Pair* pairs,
                                                             float* incoming) {
    using L = KERNEL_LANES;
    using V = typename L::V;
    constexpr int W = L::width;
    std::uint32_t ia[W], ib[W];
    const V live = KERNEL_NAME(lane_live)<T>(p, pairs, ia, ib);
    V reach;
    if constexpr (T::radius_column) {
        reach = L::add(L::add(L::gather(p.radius.data, ia), L::gather(p.radius.data, ib)), L::set(p.contact_margin));
    } else {
        reach = L::set(p.radius.constant + p.radius.constant + p.contact_margin);
    }
    const V xa = L::gather(p.x, ia), ya = L::gather(p.y, ia), za = L::gather(p.z, ia);
    const V dx = L::sub(xa, L::gather(p.x, ib)), dy = L::sub(ya, L::gather(p.y, ib)),
            dz = L::sub(za, L::gather(p.z, ib));
    const V d2 = L::add(L::add(L::mul(dx, dx), L::mul(dy, dy)), L::mul(dz, dz));
    const V touching = L::both(live, L::lt(d2, L::mul(reach, reach)));
    V ka, kb;
    const V moves = L::both(KERNEL_NAME(lane_shares) < T > (p, ia, ib, ka, kb), touching);
    const V dist = L::sqrt(d2);
    const V zero = L::set(0.0f), one = L::set(1.0f);
    const V vxa = L::gather(p.vx, ia), vya = L::gather(p.vy, ia), vza = L::gather(p.vz, ia);
    const V vxb = L::gather(p.vx, ib), vyb = L::gather(p.vy, ib), vzb = L::gather(p.vz, ib);
    const V h = L::set(p.dt);
    const V sx = L::sub(L::sub(L::gather(p.sx, ia), L::mul(vxa, h)), L::sub(L::gather(p.sx, ib), L::mul(vxb, h)));
    const V sy = L::sub(L::sub(L::gather(p.sy, ia), L::mul(vya, h)), L::sub(L::gather(p.sy, ib), L::mul(vyb, h)));
    const V sz = L::sub(L::sub(L::gather(p.sz, ia), L::mul(vza, h)), L::sub(L::gather(p.sz, ib), L::mul(vzb, h)));
    const V start = L::sqrt(L::add(L::add(L::mul(sx, sx), L::mul(sy, sy)), L::mul(sz, sz)));
    const V crossed = L::both(L::lt(L::add(L::add(L::mul(dx, sx), L::mul(dy, sy)), L::mul(dz, sz)), zero),
                              L::gt(start, zero));  // see pair_push()
    const V apart = L::gt(dist, zero);
    const V inv = L::div(one, L::select(apart, dist, one));
    const V from = L::div(one, L::select(crossed, start, one));
    const V nx = L::select(crossed, L::mul(sx, from), L::select(apart, L::mul(dx, inv), zero));
    const V ny = L::select(crossed, L::mul(sy, from), L::select(apart, L::mul(dy, inv), one));
    const V nz = L::select(crossed, L::mul(sz, from), L::select(apart, L::mul(dz, inv), zero));
    const V along = L::select(crossed, L::add(L::add(L::mul(dx, nx), L::mul(dy, ny)), L::mul(dz, nz)), dist);
    const V vn =
        L::add(L::add(L::mul(L::sub(vxa, vxb), nx), L::mul(L::sub(vya, vyb), ny)), L::mul(L::sub(vza, vzb), nz));
    const V gap = L::sub(start, reach);
    const V depth = L::sub(reach, along);
    const V old = L::greater(L::neg(gap), zero);
    const V made = L::greater(L::sub(depth, old), zero);
    const V push = L::lesser(depth, L::add(made, L::set(p.max_depenetration_speed * p.dt)));
    const V impact = L::lt(vn, L::set(-p.restitution_threshold));
    std::uint32_t flags[W];
    for (int i = 0; i < W; ++i) flags[i] = p.flags[ia[i]] | p.flags[ib[i]];
    const V carried = L::both(L::top_bit(flags), L::gt(gap, L::mul(L::set(kApartSlop), reach)));
    const V motion = L::select(L::le(old, L::mul(L::set(kOverlapSlop), reach)), push, L::lesser(push, made));
    const V teleport = L::select(moves, L::select(L::either(impact, carried), push, L::sub(push, motion)), zero);
    const V moved = L::select(moves, push, zero);

    const V before = First ? L::set(kNoContact) : L::load(incoming);
    L::store(incoming, L::select(touching, L::lesser(before, vn), before));

    // Friction, as pair_push(): a's motion relative to b along the contact plane.
    V fx = zero, fy = zero, fz = zero;
    if (p.static_friction > 0.0f) {
        V mu_s = L::set(p.static_friction), mu_d = L::set(p.dynamic_friction);
        if (p.particle_static_friction != nullptr) {  // combine_friction, lane by lane
            const V sa = L::gather(p.particle_static_friction, ia), sb = L::gather(p.particle_static_friction, ib);
            const V da = L::gather(p.particle_dynamic_friction, ia), db = L::gather(p.particle_dynamic_friction, ib);
            mu_s = L::select(L::eq(sa, sb), sa, L::sqrt(L::mul(sa, sb)));
            mu_d = L::select(L::eq(da, db), da, L::sqrt(L::mul(da, db)));
        }
        const V rx = L::sub(dx, sx), ry = L::sub(dy, sy), rz = L::sub(dz, sz);
        const V rn = L::add(L::add(L::mul(rx, nx), L::mul(ry, ny)), L::mul(rz, nz));
        const V ux = L::sub(rx, L::mul(rn, nx)), uy = L::sub(ry, L::mul(rn, ny)), uz = L::sub(rz, L::mul(rn, nz));
        const V slide = L::sqrt(L::add(L::add(L::mul(ux, ux), L::mul(uy, uy)), L::mul(uz, uz)));
        const V sliding_any = L::gt(slide, zero);
        const V pressed = L::select(moves, depth, zero);
        const V sliding = L::select(
            sliding_any,
            L::lesser(L::set(1.0f), L::div(L::mul(mu_d, pressed), L::select(sliding_any, slide, L::set(1.0f)))), zero);
        const V scale = L::select(L::le(slide, L::mul(mu_s, pressed)), L::set(1.0f), sliding);
        fx = L::select(moves, L::mul(ux, scale), zero), fy = L::select(moves, L::mul(uy, scale), zero);
        fz = L::select(moves, L::mul(uz, scale), zero);
    }

    // Write back the lanes that move, one after the other (their particles
    // differ): a loop over the set bits, not a store per lane.
    const V sa = L::mul(moved, ka), sb = L::mul(moved, kb);
    alignas(32) float ax[W], ay[W], az[W], bx[W], by[W], bz[W];
    L::store(ax, L::sub(L::mul(nx, sa), L::mul(fx, ka))), L::store(ay, L::sub(L::mul(ny, sa), L::mul(fy, ka)));
    L::store(az, L::sub(L::mul(nz, sa), L::mul(fz, ka)));
    L::store(bx, L::sub(L::mul(fx, kb), L::mul(nx, sb))), L::store(by, L::sub(L::mul(fy, kb), L::mul(ny, sb)));
    L::store(bz, L::sub(L::mul(fz, kb), L::mul(nz, sb)));
    for (unsigned m = L::bits(moves); m != 0; m &= m - 1) {
        const int i = std::countr_zero(m);
        const std::uint32_t a = ia[i], b = ib[i];
        p.x[a] += ax[i], p.y[a] += ay[i], p.z[a] += az[i];
        p.x[b] += bx[i], p.y[b] += by[i], p.z[b] += bz[i];
    }
    const unsigned teleported = L::bits(L::gt(teleport, zero));
    if (teleported != 0) {
        const V ta = L::mul(teleport, ka), tb = L::mul(teleport, kb);
        L::store(ax, L::mul(nx, ta)), L::store(ay, L::mul(ny, ta)), L::store(az, L::mul(nz, ta));
        L::store(bx, L::mul(nx, tb)), L::store(by, L::mul(ny, tb)), L::store(bz, L::mul(nz, tb));
        for (unsigned m = teleported; m != 0; m &= m - 1) {
            const int i = std::countr_zero(m);
            const std::uint32_t a = ia[i], b = ib[i];
            p.tx[a] += ax[i], p.ty[a] += ay[i], p.tz[a] += az[i];
            p.tx[b] -= bx[i], p.ty[b] -= by[i], p.tz[b] -= bz[i];
            p.flags[a] |= kTeleported, p.flags[b] |= kTeleported;
        }
    }
    return static_cast<std::uint32_t>(std::popcount(L::bits(touching)));
}

/// One pack of a whole batch's velocity pass: solve_pair_velocity() lane by lane.
template <class T>
KERNEL_ATTR inline void KERNEL_NAME(velocity_lanes)(CollisionParticles& p, const Pair* pairs, const float* incoming) {
    using L = KERNEL_LANES;
    using V = typename L::V;
    constexpr int W = L::width;
    const V before = L::load(incoming);
    const V touched_any = L::lt(before, L::set(kNoContact));
    if (L::bits(touched_any) == 0) return;  // common: pairs in the skin that never touched
    std::uint32_t ia[W], ib[W];
    const V touched = L::both(touched_any, KERNEL_NAME(lane_live) < T > (p, pairs, ia, ib));
    const V dx = L::sub(L::gather(p.x, ia), L::gather(p.x, ib));
    const V dy = L::sub(L::gather(p.y, ia), L::gather(p.y, ib));
    const V dz = L::sub(L::gather(p.z, ia), L::gather(p.z, ib));
    const V d2 = L::add(L::add(L::mul(dx, dx), L::mul(dy, dy)), L::mul(dz, dz));
    const V dist = L::sqrt(d2);
    const V apart = L::gt(dist, L::set(0.0f));
    const V inv = L::div(L::set(1.0f), L::select(apart, dist, L::set(1.0f)));
    const V nx = L::select(apart, L::mul(dx, inv), L::set(0.0f));
    const V ny = L::select(apart, L::mul(dy, inv), L::set(1.0f));
    const V nz = L::select(apart, L::mul(dz, inv), L::set(0.0f));
    const V vn = L::add(L::add(L::mul(L::sub(L::gather(p.vx, ia), L::gather(p.vx, ib)), nx),
                               L::mul(L::sub(L::gather(p.vy, ia), L::gather(p.vy, ib)), ny)),
                        L::mul(L::sub(L::gather(p.vz, ia), L::gather(p.vz, ib)), nz));
    const V ea = p.restitution.data != nullptr ? L::gather(p.restitution.data, ia) : L::set(p.restitution.constant);
    const V eb = p.restitution.data != nullptr ? L::gather(p.restitution.data, ib) : L::set(p.restitution.constant);
    const V zero = L::set(0.0f);
    const V e = L::lesser(L::greater(L::mul(L::set(0.5f), L::add(ea, eb)), zero), L::set(1.0f));  // combine_restitution
    const V kept = L::lesser(L::greater(vn, zero), L::greater(before, zero));
    const V target = L::select(L::lt(vn, L::set(-p.restitution_threshold)), L::mul(L::neg(e), vn), kept);
    V ka, kb;
    const V moves = L::both(KERNEL_NAME(lane_shares) < T > (p, ia, ib, ka, kb), touched);
    const V dv = L::sub(target, vn);
    const V ja = L::mul(dv, ka), jb = L::mul(dv, kb);
    alignas(32) float ax[W], ay[W], az[W], bx[W], by[W], bz[W];
    L::store(ax, L::mul(nx, ja)), L::store(ay, L::mul(ny, ja)), L::store(az, L::mul(nz, ja));
    L::store(bx, L::mul(nx, jb)), L::store(by, L::mul(ny, jb)), L::store(bz, L::mul(nz, jb));
    for (unsigned m = L::bits(moves); m != 0; m &= m - 1) {
        const int i = std::countr_zero(m);
        const std::uint32_t a = ia[i], b = ib[i];
        p.vx[a] += ax[i], p.vy[a] += ay[i], p.vz[a] += az[i];
        p.vx[b] -= bx[i], p.vy[b] -= by[i], p.vz[b] -= bz[i];
    }
}

template <class T, bool First>
KERNEL_ATTR std::uint32_t KERNEL_NAME(position_batches)(CollisionParticles& p, const LayerPairs& l, float* incoming) {
    std::uint32_t touching = 0;
    for (std::uint32_t batch = 0; batch < l.batches; ++batch) {
        const Pair* pairs = l.pairs + std::size_t{batch} * kBatch;
        float* in = incoming + std::size_t{batch} * kBatch;
        if (l.whole[batch]) {
            for (std::uint32_t k = 0; k < kBatch; k += KERNEL_LANES::width) {
                touching += KERNEL_NAME(position_lanes)<T, First>(p, pairs + k, in + k);
            }
        } else {
            for (std::uint32_t k = 0; k < kBatch; ++k) {
                if (pairs[k].a != kNoParticle)
                    touching += solve_pair_position<T, First>(p, pairs[k].a, pairs[k].b, in[k]);
            }
        }
    }
    return touching;
}

template <class T>
KERNEL_ATTR void KERNEL_NAME(velocity_batches)(CollisionParticles& p, const LayerPairs& l, const float* incoming) {
    for (std::uint32_t batch = 0; batch < l.batches; ++batch) {
        const Pair* pairs = l.pairs + std::size_t{batch} * kBatch;
        const float* in = incoming + std::size_t{batch} * kBatch;
        if (l.whole[batch]) {
            for (std::uint32_t k = 0; k < kBatch; k += KERNEL_LANES::width) {
                KERNEL_NAME(velocity_lanes)<T>(p, pairs + k, in + k);
            }
        } else {
            for (std::uint32_t k = 0; k < kBatch; ++k) {
                if (pairs[k].a != kNoParticle) solve_pair_velocity<T>(p, pairs[k].a, pairs[k].b, in[k]);
            }
        }
    }
}
