// The grid solver: the thesis's future work of a broad phase inside each
// simulation (5.4.2), with data-oriented storage and threads.
//
// build(): sort the live particles into a grid of rows (RowGrid), reorder the
// pool by cell so a cell's particles and most of its neighbours' sit together
// in memory (the dead are dropped on the way), and list every pair within its
// contact distance plus the skin (PairLists). The reorder is kept: the next
// build starts almost sorted. The lists serve every pass until a particle has
// moved half the skin.
// solve_positions() / solve_velocities(): the pairs of the even layers, then
// of the odd ones (pair_lists.hpp), each layer a range any thread may run.
//  - Gauss-Seidel applies each pair's correction at once (faster convergence);
//  - Jacobi computes every pair from the state before the pass and applies the
//    corrections afterwards, each pair's scaled by 1 / the larger of its two
//    particles' contact counts: the same scale for both, so momentum is kept.
// The velocity pass is Gauss-Seidel in both schemes.

#include <algorithm>

#include "mote/tasks.hpp"

#include "refill.hpp"
#include "solvers/pair_batches.hpp"
#include "solvers/pair_constraints.hpp"
#include "solvers/pair_impulses.hpp"
#include "solvers/pair_lists.hpp"
#include "solvers/row_grid.hpp"
#include "solvers/solver.hpp"

namespace mote::detail {
namespace {

constexpr std::uint32_t kParticlesPerRange = 16384;
// Emitters with at least this many particles are reordered by cell at the
// first build of an update; smaller ones fit in the cache, and later builds
// move few particles, so they are only sorted through an index. From the size
// at which the world lets an emitter's passes share the threads (world_update.cpp)
// the reorder also keeps the layers that threads solve side by side in
// different cache lines: unordered, they shared lines, and 10,000 spheres
// took 3x longer on 2 threads than on 1.
constexpr std::uint32_t kReorderFrom = 4096;
// ...unless at most one in this many particles is out of the grid's order.
constexpr std::uint32_t kDisplacedShare = 16;

float contact_distance(const CollisionParticles& p) { return 2.0f * p.max_radius + p.contact_margin; }

class GridSolver final : public Solver {
public:
    SolverKind kind() const override { return SolverKind::grid; }

    void find_contacts(const CollisionParticles& p, std::vector<Contact>& contacts, TaskSystem& tasks) override {
        contacts.clear();
        const float cell = contact_distance(p);
        if (!(cell > 0.0f) || p.count < 2) return;
        grid_.build(p, live_bounds(p), cell, tasks);
        lists_.build(sorted_copies(p, grid_.order(), true), grid_, 0.0f, tasks);
        for (std::uint32_t layer = 0; layer < lists_.layers(); ++layer) {
            const LayerPairs pairs = lists_.pairs(layer);
            for (std::uint32_t k = 0; k < pairs.size(); ++k) {
                const Pair pair = pairs.pairs[k];
                if (pair.a != kNoParticle) contacts.push_back({std::min(pair.a, pair.b), std::max(pair.a, pair.b)});
            }
        }
        std::sort(contacts.begin(), contacts.end());
    }

    std::uint32_t build(PoolColumns& columns, PoolReorder& reorder, const CollisionParticles& p,
                        const BuildRequest& request, TaskSystem& tasks) override {
        const float skin = request.skin;
        const float cell = contact_distance(p) + skin;
        enabled_ = cell > 0.0f;
        if (!enabled_) return reorder.remove_dead(columns, tasks);
        grid_.build(p, request.bounds, cell, tasks);
        std::uint32_t removed = 0;
        bool indexed = true;
        if (request.reorder && p.count >= kReorderFrom && !mostly_in_order(p)) {
            // Large emitters are kept in grid order, so the passes read
            // neighbours from nearby memory; the dead are dropped on the way.
            removed = p.count - grid_.live();
            reorder.permute(columns, grid_.order(), tasks);
            indexed = false;
        } else {
            // remove_dead() moves the columns (p's pointers go stale): map the
            // grid's order to the indices after it first.
            remap_order(p);
            removed = reorder.remove_dead(columns, tasks);
        }
        const ParticlePool& pool = columns.pool;
        const std::uint32_t n = pool.size;
        for (int a = 0; a < 3; ++a) {
            const std::vector<float>& column = a == 0 ? pool.x : (a == 1 ? pool.y : pool.z);
            refill_from(anchor_[a], column.begin(), column.begin() + n);
        }
        CollisionParticles now = p;
        now.count = n;
        now.x = columns.pool.x.data(), now.y = columns.pool.y.data(), now.z = columns.pool.z.data();
        now.radius = column_ref(columns.pool.radius, p.radius.constant);
        lists_.build(sorted_copies(now, indexed ? std::span<const std::uint32_t>(order_) : grid_.order(), indexed),
                     grid_, skin, tasks);
        return removed;
    }

    void build_in_place(const CollisionParticles& p, const BuildRequest& request, TaskSystem& tasks) override {
        const float cell = contact_distance(p) + request.skin;
        enabled_ = cell > 0.0f;
        if (!enabled_) return;
        grid_.build(p, request.bounds, cell, tasks);
        const float* column[3] = {p.x, p.y, p.z};
        for (int a = 0; a < 3; ++a) refill_from(anchor_[a], column[a], column[a] + p.count);
        lists_.build(sorted_copies(p, grid_.order(), true), grid_, request.skin, tasks);
    }

    std::span<const std::uint32_t> cell_order() const override {
        return enabled_ ? grid_.order() : std::span<const std::uint32_t>{};
    }

    const float* anchor(int axis) const override { return enabled_ ? anchor_[axis].data() : nullptr; }

    void begin_substep() override { first_ = true; }

    std::uint32_t solve_positions(CollisionParticles& p, TaskSystem& tasks) override {
        if (!enabled_) return 0;
        const bool first = first_;
        first_ = false;
        return with_pair_traits(p, [&](auto traits) {
            using T = decltype(traits);
            if (p.scheme == CollisionScheme::jacobi) return jacobi_pass<T>(p, first, tasks);
            return each_layer(tasks, [&](std::uint32_t layer) {
                const LayerPairs pairs = lists_.pairs(layer);
                float* incoming = lists_.incoming(layer);
                return first ? solve_batched_positions<T, true>(p, pairs, incoming)
                             : solve_batched_positions<T, false>(p, pairs, incoming);
            });
        });
    }

    void solve_velocities(CollisionParticles& p, TaskSystem& tasks, PairImpulseLog* impulses) override {
        if (impulses != nullptr) impulses->begin(enabled_ ? lists_.layers() : 0);
        if (!enabled_) return;
        with_pair_traits(p, [&](auto traits) {
            using T = decltype(traits);
            each_layer(tasks, [&](std::uint32_t layer) {
                if (impulses == nullptr) {
                    solve_batched_velocities<T>(p, lists_.pairs(layer), lists_.incoming(layer));
                    return 0u;
                }
                // Pair by pair, in the batches' order: the lanes' bits.
                const LayerPairs pairs = lists_.pairs(layer);
                const float* incoming = lists_.incoming(layer);
                PairImpulseLog::Layer& kept = impulses->layers[layer];
                for (std::uint32_t k = 0; k < pairs.size(); ++k) {
                    const Pair pair = pairs.pairs[k];
                    if (pair.a != kNoParticle) record_pair_velocity<T>(p, pair.a, pair.b, incoming[k], *impulses, kept);
                }
                return 0u;
            });
        });
    }

private:
    // Positions and radii in grid order, padded for the lister (pair_lists.hpp).
    SortedParticles sorted_copies(const CollisionParticles& p, std::span<const std::uint32_t> order, bool indexed) {
        const auto n = static_cast<std::uint32_t>(order.size());
        const std::size_t stride = std::size_t{n} + kSortedPadding;
        sorted_.resize(4 * stride);
        float* sx = sorted_.data();
        float* sy = sx + stride;
        float* sz = sy + stride;
        float* sr = sz + stride;
        const bool radii = p.radius.data != nullptr;
        for (std::uint32_t k = 0; k < n; ++k) {
            const std::uint32_t i = indexed ? order[k] : k;
            sx[k] = p.x[i], sy[k] = p.y[i], sz[k] = p.z[i];
            if (radii) sr[k] = p.radius.data[i];
        }
        for (std::size_t k = n; k < stride; ++k) sx[k] = sy[k] = sz[k] = sr[k] = 0.0f;
        SortedParticles s;
        s.x = sx, s.y = sy, s.z = sz;
        s.radius = radii ? sr : nullptr;
        s.radius_constant = p.radius.constant;
        s.contact_margin = p.contact_margin;
        s.index = indexed ? order.data() : nullptr;
        s.particles = p.count;
        return s;
    }

    // Whether the pool is in the grid's order but for a few particles (a pile
    // that barely moved since the last reorder): then sorting it again would
    // move every column for little gain in locality.
    bool mostly_in_order(const CollisionParticles& p) const {
        const std::span<const std::uint32_t> order = grid_.order();
        if (order.size() != p.count) return false;  // some died: the reorder drops them
        std::uint32_t displaced = 0;
        for (std::uint32_t k = 0; k < p.count; ++k) displaced += order[k] != k ? 1u : 0u;
        return displaced <= p.count / kDisplacedShare;
    }

    // The grid's order (of live particles only) with every particle index
    // moved down past the dead before it, as remove_dead() will move them.
    void remap_order(const CollisionParticles& p) {
        const std::span<const std::uint32_t> order = grid_.order();
        shift_.resize(p.count);
        std::uint32_t dead = 0;
        for (std::uint32_t i = 0; i < p.count; ++i) {
            shift_[i] = i - dead;
            dead += p.dead[i] != 0 ? 1u : 0u;
        }
        order_.resize(order.size());
        for (std::size_t k = 0; k < order.size(); ++k) order_[k] = shift_[order[k]];
    }

    static Aabb live_bounds(const CollisionParticles& p) {
        Aabb box{vec3{0.0f}, vec3{-1.0f}};
        bool any = false;
        for (std::uint32_t i = 0; i < p.count; ++i) {
            if (p.dead[i]) continue;
            const vec3 q{p.x[i], p.y[i], p.z[i]};
            box = any ? Aabb{glm::min(box.min, q), glm::max(box.max, q)} : Aabb{q, q};
            any = true;
        }
        return box;
    }

    // Runs f(layer) over the even layers, then the odd ones; returns the sum
    // of its results, added in layer order.
    template <class F>
    std::uint32_t each_layer(TaskSystem& tasks, F&& f) {
        const std::uint32_t layers = lists_.layers();
        refill(layer_result_, layers, 0);
        for (std::uint32_t parity = 0; parity < 2; ++parity) {
            const std::uint32_t count = (layers + 1 - parity) / 2;
            tasks.for_each_range(count, [&](std::uint32_t range, std::uint32_t) {
                const std::uint32_t layer = 2 * range + parity;
                layer_result_[layer] = f(layer);
            });
        }
        std::uint32_t sum = 0;
        for (std::uint32_t r : layer_result_) sum += r;
        return sum;
    }

    // Jacobi: count each particle's contacts, accumulate every pair's
    // correction from the positions at the start of the pass, apply.
    template <class T>
    std::uint32_t jacobi_pass(CollisionParticles& p, bool first, TaskSystem& tasks) {
        const std::uint32_t n = p.count;
        refill(contacts_, n, 0);
        for (auto* a : {&dx_, &dy_, &dz_, &tx_, &ty_, &tz_}) refill(*a, n, 0.0f);
        const std::uint32_t touching = each_layer(tasks, [&](std::uint32_t layer) {
            const LayerPairs pairs = lists_.pairs(layer);
            float* incoming = lists_.incoming(layer);
            std::uint32_t count = 0;
            for (std::uint32_t k = 0; k < pairs.size(); ++k) {
                const std::uint32_t a = pairs.pairs[k].a, b = pairs.pairs[k].b;
                if (a == kNoParticle) continue;
                const PairPush c = pair_push<T>(p, a, b);
                if (!c.touching) {
                    if (first) incoming[k] = kNoContact;
                    continue;
                }
                incoming[k] = first ? c.vn : std::min(incoming[k], c.vn);
                ++contacts_[a], ++contacts_[b];
                ++count;
            }
            return count;
        });
        each_layer(tasks, [&](std::uint32_t layer) {
            const LayerPairs pairs = lists_.pairs(layer);
            for (std::uint32_t k = 0; k < pairs.size(); ++k) {
                const std::uint32_t a = pairs.pairs[k].a, b = pairs.pairs[k].b;
                if (a == kNoParticle) continue;
                const PairPush c = pair_push<T>(p, a, b);
                if (!c.moves) continue;
                const float share = 1.0f / float(std::max(contacts_[a], contacts_[b]));
                const float sa = c.push * c.ka * share, sb = c.push * c.kb * share;
                const float ta = c.teleport * c.ka * share, tb = c.teleport * c.kb * share;
                tx_[a] += c.nx * ta, ty_[a] += c.ny * ta, tz_[a] += c.nz * ta;
                tx_[b] -= c.nx * tb, ty_[b] -= c.ny * tb, tz_[b] -= c.nz * tb;
                const float fa = c.ka * share, fb = c.kb * share;
                dx_[a] += c.nx * sa - c.fx * fa, dy_[a] += c.ny * sa - c.fy * fa, dz_[a] += c.nz * sa - c.fz * fa;
                dx_[b] += c.fx * fb - c.nx * sb, dy_[b] += c.fy * fb - c.ny * sb, dz_[b] += c.fz * fb - c.nz * sb;
            }
            return 0u;
        });
        const std::uint32_t ranges = (n + kParticlesPerRange - 1) / kParticlesPerRange;
        tasks.for_each_range(ranges, [&](std::uint32_t range, std::uint32_t) {
            const std::uint32_t begin = range * kParticlesPerRange, end = std::min(n, begin + kParticlesPerRange);
            for (std::uint32_t i = begin; i < end; ++i) {
                p.x[i] += dx_[i], p.y[i] += dy_[i], p.z[i] += dz_[i];
                if (tx_[i] != 0.0f || ty_[i] != 0.0f || tz_[i] != 0.0f) add_teleport(p, i, tx_[i], ty_[i], tz_[i]);
            }
        });
        return touching;
    }

    RowGrid grid_;
    PairLists lists_;
    bool enabled_ = false;
    bool first_ = true;
    std::vector<float> anchor_[3];
    std::vector<float> sorted_;
    std::vector<std::uint32_t> order_, shift_;
    std::vector<std::uint32_t> layer_result_;
    std::vector<std::uint32_t> contacts_;
    std::vector<float> dx_, dy_, dz_, tx_, ty_, tz_;
};

}  // namespace

std::unique_ptr<Solver> make_grid_solver() { return std::make_unique<GridSolver>(); }

}  // namespace mote::detail
