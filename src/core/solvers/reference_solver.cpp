// The thesis's inter-collision loop (5.2.1 and 5.2.2, Figures 18 and 19):
// every pair i < j once, resolved in place in index order, so later pairs see
// the corrections of earlier ones (Gauss-Seidel). O(n^2): it is kept small and
// obviously right, as the oracle that faster solvers are tested against.
//
// Per touching pair: push the two apart along the line between their centres
// by the minimum translation distance, shared by inverse mass; then, only if
// they are approaching, apply the Newton restitution impulse
//   j = -(1 + e) (v_rel . n) / (1/m_a + 1/m_b).

#include <algorithm>
#include <cmath>

#include "solvers/solver.hpp"

namespace mote::detail {
namespace {

class ReferenceSolver final : public Solver {
public:
    SolverKind kind() const override { return SolverKind::reference; }

    void find_contacts(const CollisionParticles& p, std::vector<Contact>& contacts) override {
        contacts.clear();
        for (std::uint32_t i = 0; i < p.count; ++i) {
            if (p.dead[i]) continue;
            for (std::uint32_t j = i + 1; j < p.count; ++j) {
                if (p.dead[j]) continue;
                const float reach = p.radius[i] + p.radius[j] + p.contact_margin;
                const float dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j], dz = p.z[i] - p.z[j];
                if (dx * dx + dy * dy + dz * dz < reach * reach) contacts.push_back({i, j});
            }
        }
    }

    std::uint32_t resolve(CollisionParticles& p, TaskSystem&) override {
        std::uint32_t touching = 0;
        for (std::uint32_t i = 0; i < p.count; ++i) {
            // The thesis checked only the first particle of a pair for death;
            // both are checked here, so the dead never collide.
            if (p.dead[i]) continue;
            for (std::uint32_t j = i + 1; j < p.count; ++j) {
                if (p.dead[j]) continue;
                touching += resolve_pair(p, i, j);
            }
        }
        return touching;
    }

private:
    static std::uint32_t resolve_pair(CollisionParticles& p, std::uint32_t a, std::uint32_t b) {
        const float reach = p.radius[a] + p.radius[b] + p.contact_margin;
        const float dx = p.x[a] - p.x[b], dy = p.y[a] - p.y[b], dz = p.z[a] - p.z[b];
        const float d2 = dx * dx + dy * dy + dz * dz;
        if (!(d2 < reach * reach)) return 0;

        const float dist = std::sqrt(d2);
        // Normal from b to a; coincident particles separate along +y, a on top.
        const float inv = dist > 0.0f ? 1.0f / dist : 0.0f;
        const float nx = dist > 0.0f ? dx * inv : 0.0f;
        const float ny = dist > 0.0f ? dy * inv : 1.0f;
        const float nz = dist > 0.0f ? dz * inv : 0.0f;

        const float wa = p.inv_mass[a], wb = p.inv_mass[b];
        const float w = wa + wb;
        if (!(w > 0.0f)) return 1;

        // Minimum translation distance, shared by inverse mass.
        const float depth = reach - dist;
        const float sa = depth * wa / w, sb = depth * wb / w;
        p.x[a] += nx * sa, p.y[a] += ny * sa, p.z[a] += nz * sa;
        p.x[b] -= nx * sb, p.y[b] -= ny * sb, p.z[b] -= nz * sb;

        // Impulse only if approaching along the normal.
        const float vn = (p.vx[a] - p.vx[b]) * nx + (p.vy[a] - p.vy[b]) * ny + (p.vz[a] - p.vz[b]) * nz;
        if (vn < 0.0f) {
            const float e = -vn < p.restitution_threshold ? 0.0f : combine_restitution(p.restitution[a], p.restitution[b]);
            const float j = -(1.0f + e) * vn / w;
            p.vx[a] += nx * j * wa, p.vy[a] += ny * j * wa, p.vz[a] += nz * j * wa;
            p.vx[b] -= nx * j * wb, p.vy[b] -= ny * j * wb, p.vz[b] -= nz * j * wb;
        }
        return 1;
    }
};

}  // namespace

std::unique_ptr<Solver> make_solver(SolverKind kind) {
    switch (kind) {
        case SolverKind::reference: return std::make_unique<ReferenceSolver>();
    }
    return std::make_unique<ReferenceSolver>();
}

}  // namespace mote::detail
