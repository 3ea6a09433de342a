// The thesis's inter-collision loop (5.2.1, 5.2.2): every pair i < j once,
// resolved in place in index order, so later pairs see the corrections of
// earlier ones (Gauss-Seidel). O(n^2): kept small and obviously right, as the
// oracle that the grid solver is tested against. The pairs that touched in a
// substep are remembered, in the order they first touched, for the velocity pass.

#include <unordered_map>

#include "solvers/pair_constraints.hpp"
#include "solvers/pair_impulses.hpp"
#include "solvers/solver.hpp"

namespace mote::detail {

std::unique_ptr<Solver> make_grid_solver();

namespace {

class ReferenceSolver final : public Solver {
public:
    SolverKind kind() const override { return SolverKind::reference; }

    void find_contacts(const CollisionParticles& p, std::vector<Contact>& contacts, TaskSystem&) override {
        contacts.clear();
        for (std::uint32_t i = 0; i < p.count; ++i) {
            if (p.dead[i]) continue;
            for (std::uint32_t j = i + 1; j < p.count; ++j) {
                if (!p.dead[j] && pair_touches(p, i, j)) contacts.push_back({i, j});
            }
        }
    }

    std::uint32_t build(PoolColumns& columns, PoolReorder& reorder, const CollisionParticles&, const BuildRequest&,
                        TaskSystem& tasks) override {
        return reorder.remove_dead(columns, tasks);
    }

    void build_in_place(const CollisionParticles&, const BuildRequest&, TaskSystem&) override {}
    std::span<const std::uint32_t> cell_order() const override { return {}; }

    const float* anchor(int) const override { return nullptr; }

    void begin_substep() override {
        touched_.clear();
        index_.clear();
    }

    std::uint32_t solve_positions(CollisionParticles& p, TaskSystem&) override {
        CollisionParticles c = p;
        c.may_die = true;  // the dead stay in place between passes: always checked
        return with_pair_traits(c, [&](auto traits) {
            using T = decltype(traits);
            std::uint32_t touching = 0;
            for (std::uint32_t i = 0; i < c.count; ++i) {
                // The thesis checked only the first particle of a pair for death;
                // both are checked here, so the dead never collide.
                if (c.dead[i]) continue;
                for (std::uint32_t j = i + 1; j < c.count; ++j) {
                    if (!pair_in_reach<T>(c, i, j)) continue;  // the pass's own test, without its work
                    float incoming = kNoContact;
                    if (solve_pair_position<T, false>(c, i, j, incoming) == 0) continue;
                    ++touching;
                    remember(i, j, incoming);
                }
            }
            return touching;
        });
    }

    void solve_velocities(CollisionParticles& p, TaskSystem&, PairImpulseLog* impulses) override {
        CollisionParticles c = p;
        c.may_die = true;
        if (impulses != nullptr) impulses->begin(1);
        with_pair_traits(c, [&](auto traits) {
            using T = decltype(traits);
            for (const Touched& t : touched_) {
                if (impulses != nullptr) {
                    record_pair_velocity<T>(c, t.a, t.b, t.incoming, *impulses, impulses->layers[0]);
                } else {
                    solve_pair_velocity<T>(c, t.a, t.b, t.incoming);
                }
            }
        });
    }

private:
    struct Touched {
        std::uint32_t a, b;
        float incoming;
    };

    void remember(std::uint32_t a, std::uint32_t b, float incoming) {
        const std::uint64_t key = std::uint64_t{a} << 32 | b;
        const auto [slot, added] = index_.try_emplace(key, static_cast<std::uint32_t>(touched_.size()));
        if (added) {
            touched_.push_back({a, b, incoming});
        } else {
            touched_[slot->second].incoming = std::min(touched_[slot->second].incoming, incoming);
        }
    }

    std::vector<Touched> touched_;
    std::unordered_map<std::uint64_t, std::uint32_t> index_;
};

}  // namespace

std::unique_ptr<Solver> make_solver(SolverKind kind) {
    switch (kind) {
        case SolverKind::reference: return std::make_unique<ReferenceSolver>();
        case SolverKind::grid: return make_grid_solver();
    }
    return std::make_unique<ReferenceSolver>();
}

}  // namespace mote::detail
