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
#include "solvers/pair_constraints.hpp"
#include "solvers/pair_lists.hpp"
#include "solvers/row_grid.hpp"
#include "solvers/solver.hpp"

namespace mote::detail {
namespace {

constexpr std::uint32_t kParticlesPerRange = 16384;

float contact_distance(const CollisionParticles& p) { return 2.0f * p.max_radius + p.contact_margin; }

class GridSolver final : public Solver {
public:
    SolverKind kind() const override { return SolverKind::grid; }

    void find_contacts(const CollisionParticles& p, std::vector<Contact>& contacts, TaskSystem& tasks) override {
        contacts.clear();
        const float cell = contact_distance(p);
        if (!(cell > 0.0f) || p.count < 2) return;
        // Sorted copies of the positions and radii, so the pool is left as it is.
        Aabb bounds = live_bounds(p);
        grid_.build(p, bounds, cell, tasks);
        const std::span<const std::uint32_t> order = grid_.order();
        const auto live = static_cast<std::uint32_t>(order.size());
        sorted_.assign(4 * std::size_t{live}, 0.0f);
        float* sx = sorted_.data();
        float* sy = sx + live;
        float* sz = sy + live;
        float* sr = sz + live;
        for (std::uint32_t k = 0; k < live; ++k) {
            sx[k] = p.x[order[k]], sy[k] = p.y[order[k]], sz[k] = p.z[order[k]], sr[k] = p.radius[order[k]];
        }
        CollisionParticles s = p;
        s.count = live;
        s.x = sx, s.y = sy, s.z = sz;
        s.radius = {p.radius.data != nullptr ? sr : nullptr, p.radius.constant};
        lists_.build(s, grid_, 0.0f, tasks);
        for (std::uint32_t layer = 0; layer < lists_.layers(); ++layer) {
            for (const Pair& pair : lists_.pairs(layer)) {
                const std::uint32_t a = order[pair.a], b = order[pair.b];
                contacts.push_back({std::min(a, b), std::max(a, b)});
            }
        }
        std::sort(contacts.begin(), contacts.end());
    }

    std::uint32_t build(PoolColumns& columns, PoolReorder& reorder, const CollisionParticles& p, const Aabb& bounds,
                        float skin, TaskSystem& tasks) override {
        const std::uint32_t before = columns.pool.size;
        const float cell = contact_distance(p) + skin;
        enabled_ = cell > 0.0f;
        if (!enabled_) return reorder.remove_dead(columns, tasks);
        grid_.build(p, bounds, cell, tasks);
        reorder.permute(columns, grid_.order(), tasks);
        const std::uint32_t live = columns.pool.size;
        anchor_[0].assign(columns.pool.x.begin(), columns.pool.x.begin() + live);
        anchor_[1].assign(columns.pool.y.begin(), columns.pool.y.begin() + live);
        anchor_[2].assign(columns.pool.z.begin(), columns.pool.z.begin() + live);
        CollisionParticles sorted = p;
        sorted.count = live;
        sorted.x = columns.pool.x.data(), sorted.y = columns.pool.y.data(), sorted.z = columns.pool.z.data();
        sorted.radius = column_ref(columns.pool.radius, p.radius.constant);
        lists_.build(sorted, grid_, skin, tasks);
        return before - live;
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
                const std::vector<Pair>& pairs = lists_.pairs(layer);
                float* incoming = lists_.incoming(layer).data();
                std::uint32_t touching = 0;
                const auto n = static_cast<std::uint32_t>(pairs.size());
                if (first) {
                    for (std::uint32_t k = 0; k < n; ++k) touching += solve_pair_position<T, true>(p, pairs[k].a, pairs[k].b, incoming[k]);
                } else {
                    for (std::uint32_t k = 0; k < n; ++k) touching += solve_pair_position<T, false>(p, pairs[k].a, pairs[k].b, incoming[k]);
                }
                return touching;
            });
        });
    }

    void solve_velocities(CollisionParticles& p, TaskSystem& tasks) override {
        if (!enabled_) return;
        with_pair_traits(p, [&](auto traits) {
            using T = decltype(traits);
            each_layer(tasks, [&](std::uint32_t layer) {
                const std::vector<Pair>& pairs = lists_.pairs(layer);
                const float* incoming = lists_.incoming(layer).data();
                const auto n = static_cast<std::uint32_t>(pairs.size());
                for (std::uint32_t k = 0; k < n; ++k) solve_pair_velocity<T>(p, pairs[k].a, pairs[k].b, incoming[k]);
                return 0u;
            });
        });
    }

private:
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
        layer_result_.assign(layers, 0);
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
        contacts_.assign(n, 0);
        for (auto* a : {&dx_, &dy_, &dz_}) a->assign(n, 0.0f);
        const std::uint32_t touching = each_layer(tasks, [&](std::uint32_t layer) {
            const std::vector<Pair>& pairs = lists_.pairs(layer);
            float* incoming = lists_.incoming(layer).data();
            std::uint32_t count = 0;
            for (std::size_t k = 0; k < pairs.size(); ++k) {
                const std::uint32_t a = pairs[k].a, b = pairs[k].b;
                bool touches = false;
                PairPush c;
                if (!(T::may_die && (p.dead[a] | p.dead[b]))) pair_push<T>(p, a, b, touches, c);
                if (!touches) {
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
            for (const Pair& pair : lists_.pairs(layer)) {
                const std::uint32_t a = pair.a, b = pair.b;
                if (T::may_die && (p.dead[a] | p.dead[b])) continue;
                bool touches = false;
                PairPush c;
                if (!pair_push<T>(p, a, b, touches, c)) continue;
                const float share = 1.0f / float(std::max(contacts_[a], contacts_[b]));
                const float sa = c.push * c.ka * share, sb = c.push * c.kb * share;
                dx_[a] += c.nx * sa, dy_[a] += c.ny * sa, dz_[a] += c.nz * sa;
                dx_[b] -= c.nx * sb, dy_[b] -= c.ny * sb, dz_[b] -= c.nz * sb;
            }
            return 0u;
        });
        const std::uint32_t ranges = (n + kParticlesPerRange - 1) / kParticlesPerRange;
        tasks.for_each_range(ranges, [&](std::uint32_t range, std::uint32_t) {
            const std::uint32_t begin = range * kParticlesPerRange, end = std::min(n, begin + kParticlesPerRange);
            for (std::uint32_t i = begin; i < end; ++i) {
                p.x[i] += dx_[i], p.y[i] += dy_[i], p.z[i] += dz_[i];
                p.mx[i] += dx_[i], p.my[i] += dy_[i], p.mz[i] += dz_[i];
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
    std::vector<std::uint32_t> layer_result_;
    std::vector<std::uint32_t> contacts_;
    std::vector<float> dx_, dy_, dz_;
};

}  // namespace

std::unique_ptr<Solver> make_grid_solver() { return std::make_unique<GridSolver>(); }

}  // namespace mote::detail
