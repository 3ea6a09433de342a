// The thesis's inter-collision loop (5.2.1, 5.2.2): every pair i < j once,
// resolved in place in index order, so later pairs see the corrections of
// earlier ones (Gauss-Seidel). O(n^2): kept small and obviously right, as the
// oracle that the grid solver is tested against.

#include "solvers/pair_response.hpp"
#include "solvers/solver.hpp"

namespace mote::detail {

std::unique_ptr<Solver> make_grid_solver();

namespace {

class ReferenceSolver final : public Solver {
public:
    SolverKind kind() const override { return SolverKind::reference; }

    void find_contacts(const CollisionParticles& p, std::vector<Contact>& contacts, TaskSystem&) override {
        contacts.clear();
        PairResponse r;
        for (std::uint32_t i = 0; i < p.count; ++i) {
            if (p.dead[i]) continue;
            for (std::uint32_t j = i + 1; j < p.count; ++j) {
                if (!p.dead[j] && pair_response(p, i, j, r)) contacts.push_back({i, j});
            }
        }
    }

    void prepare(ParticlePool&, std::vector<std::uint8_t>&, const CollisionParticles&, TaskSystem&) override {}

    std::uint32_t sweep(CollisionParticles& p, TaskSystem&) override {
        std::uint32_t touching = 0;
        for (std::uint32_t i = 0; i < p.count; ++i) {
            // The thesis checked only the first particle of a pair for death;
            // both are checked here, so the dead never collide.
            if (p.dead[i]) continue;
            for (std::uint32_t j = i + 1; j < p.count; ++j) {
                if (!p.dead[j]) touching += resolve_pair_in_place(p, i, j);
            }
        }
        return touching;
    }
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
