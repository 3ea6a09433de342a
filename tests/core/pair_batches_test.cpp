// The batched pair passes: a batch solved in SIMD lanes gives the bits of its
// pairs solved one at a time, for every column layout, with either
// instruction set.

#include "solvers/pair_batches.hpp"

#include <cstring>
#include <random>

#include <gtest/gtest.h>

#include "simd.hpp"
#include "solvers/pair_constraints.hpp"

namespace mote::detail {
namespace {

constexpr std::uint32_t kParticles = 96;

// A chain of overlapping particles (each touches the next two), some
// coincident, some dead, some immovable, some approaching fast enough to be
// impacts, some already moved by an impact (teleported).
struct Chain {
    std::vector<float> x, y, z, vx, vy, vz, sx, sy, sz, tx, ty, tz, radius, inv_mass, restitution;
    std::vector<std::uint32_t> flags;
    std::vector<std::uint8_t> dead;

    explicit Chain(unsigned seed) {
        std::mt19937 rng(seed);
        std::uniform_real_distribution<float> unit(0.0f, 1.0f);
        for (std::uint32_t i = 0; i < kParticles; ++i) {
            const bool coincident = i % 17 == 5;
            const float along = coincident ? x.back() : 0.07f * float(i) + 0.01f * unit(rng);
            x.push_back(along), y.push_back(coincident ? y.back() : 0.02f * unit(rng)), z.push_back(0.02f * unit(rng));
            vx.push_back(4.0f * (unit(rng) - 0.5f)), vy.push_back(unit(rng) - 0.5f), vz.push_back(unit(rng) - 0.5f);
            // The substep's start: some pairs were apart, some already overlapping.
            sx.push_back(x.back() + 0.004f * (unit(rng) - 0.5f)), sy.push_back(y.back()), sz.push_back(z.back());
            tx.push_back(0.0f), ty.push_back(0.0f), tz.push_back(0.0f);
            radius.push_back(0.04f + 0.02f * unit(rng));
            inv_mass.push_back(i % 11 == 3 || i % 11 == 4 ? 0.0f : 0.5f + unit(rng));
            restitution.push_back(unit(rng));
            flags.push_back(i % 7 == 2 ? kTeleported : 0u);
            dead.push_back(i % 13 == 9 ? 1 : 0);
        }
    }

    CollisionParticles view(bool radius_column, bool mass_column) {
        CollisionParticles p;
        p.count = kParticles;
        p.x = x.data(), p.y = y.data(), p.z = z.data();
        p.vx = vx.data(), p.vy = vy.data(), p.vz = vz.data();
        p.sx = sx.data(), p.sy = sy.data(), p.sz = sz.data();
        p.tx = tx.data(), p.ty = ty.data(), p.tz = tz.data();
        p.flags = flags.data();
        p.radius = {radius_column ? radius.data() : nullptr, 0.05f};
        p.inv_mass = {mass_column ? inv_mass.data() : nullptr, 1.0f};
        p.restitution = {restitution.data(), 0.5f};
        p.dead = dead.data();
        p.restitution_threshold = 0.25f;
        p.dt = 1.0f / 480.0f;
        p.max_depenetration_speed = 10.0f;
        p.max_radius = 0.06f;
        return p;
    }

    bool operator==(const Chain& o) const {
        auto same = [](const auto& a, const auto& b) {
            return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(a[0])) == 0;
        };
        return same(x, o.x) && same(y, o.y) && same(z, o.z) && same(vx, o.vx) && same(vy, o.vy) && same(vz, o.vz) &&
               same(tx, o.tx) && same(ty, o.ty) && same(tz, o.tz) && same(flags, o.flags);
    }
};

// Batches of pairs (i, i + 1) and (i, i + 2) along the chain, no particle
// twice in a batch, and one batch with holes at the end.
std::vector<Pair> chain_pairs() {
    std::vector<Pair> pairs;
    for (std::uint32_t step : {1u, 2u}) {
        for (std::uint32_t start = 0; start < 2 * step; ++start) {
            for (std::uint32_t i = start; i + step < kParticles; i += 2 * step) pairs.push_back({i, i + step});
        }
    }
    std::vector<Pair> batched;
    std::vector<Pair> open;
    for (const Pair& p : pairs) {
        bool clash = false;
        for (const Pair& q : open) clash |= p.a == q.a || p.a == q.b || p.b == q.a || p.b == q.b;
        if (clash) continue;  // dropped: the test only needs batches that are whole
        open.push_back(p);
        if (open.size() == kBatch) batched.insert(batched.end(), open.begin(), open.end()), open.clear();
    }
    batched.insert(batched.end(), open.begin(), open.end());
    while (batched.size() % kBatch != 0) batched.push_back({kNoParticle, kNoParticle});
    return batched;
}

template <class T>
void run_passes(Chain& c, const std::vector<Pair>& pairs, bool lanes, std::uint32_t& touching) {
    std::vector<std::uint8_t> whole(pairs.size() / kBatch, lanes ? 1 : 0);  // the last has holes
    const LayerPairs l{pairs.data(), whole.data(), static_cast<std::uint32_t>(whole.size())};
    std::vector<float> incoming(pairs.size());
    CollisionParticles p = c.view(T::radius_column, T::mass_column);
    p.may_die = T::may_die;
    touching = solve_batched_positions<T, true>(p, l, incoming.data());
    touching += solve_batched_positions<T, false>(p, l, incoming.data());
    solve_batched_velocities<T>(p, l, incoming.data());
}

template <class T>
void expect_lanes_match_pairs(const char* what) {
    const std::vector<Pair> pairs = chain_pairs();
    for (unsigned seed : {1u, 2u, 3u}) {
        Chain one_by_one(seed), in_lanes(seed);
        std::uint32_t touching_one = 0, touching_lanes = 0;
        run_passes<T>(one_by_one, pairs, false, touching_one);
        run_passes<T>(in_lanes, pairs, true, touching_lanes);
        EXPECT_GT(touching_one, 20u) << what;  // the chain really collides
        EXPECT_EQ(touching_lanes, touching_one) << what;
        EXPECT_TRUE(in_lanes == one_by_one) << what << ", seed " << seed;
        EXPECT_FALSE(in_lanes == Chain(seed)) << what;  // something moved
    }
}

void expect_every_layout() {
    expect_lanes_match_pairs<PairTraits<false, false, false>>("constant radius and mass");
    expect_lanes_match_pairs<PairTraits<true, false, false>>("radius column");
    expect_lanes_match_pairs<PairTraits<false, true, false>>("mass column");
    expect_lanes_match_pairs<PairTraits<true, true, false>>("radius and mass columns");
    expect_lanes_match_pairs<PairTraits<true, true, true>>("columns, may die");
    expect_lanes_match_pairs<PairTraits<false, false, true>>("constants, may die");
}

TEST(PairBatches, LanesGiveTheBitsOfPairsOneAtATime) { expect_every_layout(); }

TEST(PairBatches, Sse2LanesGiveTheSameBits) {
    force_simd(Simd::sse2);
    expect_every_layout();
    force_simd(std::nullopt);
}

}  // namespace
}  // namespace mote::detail
