// The grid solver: the thesis's future work of a broad phase inside each
// simulation (5.4.2), with data-oriented storage and threads.
//
// prepare(): sort the live particles into a hashed grid of cells one contact
// distance wide (CellGrid) and reorder the pool by cell, so a cell's particles
// and most of its neighbours' sit together in memory; the dead go last. The
// reorder is kept: next update starts almost sorted.
// sweep(): for every occupied cell, the pairs inside it and the pairs with its
// 13 forward neighbours, so each pair is examined once. Cells are processed
// colour by colour (27 colours, see grid.hpp): within a colour no two cells
// touch the same particle, so the colour's cells are split into fixed ranges
// that any number of threads may run, with identical results.
//  - Gauss-Seidel applies each pair's correction at once (faster convergence);
//  - Jacobi accumulates every correction from the state before the pass and
//    applies their average afterwards.

#include <algorithm>

#include "mote/tasks.hpp"
#include "solvers/grid.hpp"
#include "solvers/pair_response.hpp"
#include "solvers/solver.hpp"

namespace mote::detail {
namespace {

constexpr std::uint32_t kRunsPerRange = 32;
constexpr std::uint32_t kParticlesPerRange = 4096;
constexpr std::uint32_t kNoRun = ~0u;

float cell_size(const CollisionParticles& p) { return 2.0f * p.max_radius + p.contact_margin; }

template <typename T>
void gather(std::vector<T>& column, std::vector<T>& scratch, const std::vector<std::uint32_t>& source, TaskSystem& tasks) {
    const auto n = static_cast<std::uint32_t>(source.size());
    if (scratch.size() < column.size()) scratch.resize(column.size());
    const std::uint32_t ranges = (n + kParticlesPerRange - 1) / kParticlesPerRange;
    tasks.for_each_range(ranges, [&](std::uint32_t range, std::uint32_t) {
        const std::uint32_t begin = range * kParticlesPerRange, end = std::min(n, begin + kParticlesPerRange);
        for (std::uint32_t k = begin; k < end; ++k) scratch[k] = column[source[k]];
    });
    column.swap(scratch);
}

class GridSolver final : public Solver {
public:
    SolverKind kind() const override { return SolverKind::grid; }

    void find_contacts(const CollisionParticles& p, std::vector<Contact>& contacts, TaskSystem& tasks) override {
        contacts.clear();
        const float cell = cell_size(p);
        if (!(cell > 0.0f) || p.count < 2) return;
        grid_.build(p, cell, tasks);
        const std::vector<std::uint32_t>& order = grid_.order();
        PairResponse r;
        auto add = [&](std::uint32_t a, std::uint32_t b) {
            if (pair_response(p, a, b, r)) contacts.push_back({std::min(a, b), std::max(a, b)});
        };
        for (const CellGrid::Run& run : grid_.runs()) {
            for (std::uint32_t i = run.begin; i < run.end; ++i) {
                for (std::uint32_t j = i + 1; j < run.end; ++j) add(order[i], order[j]);
            }
            for (const auto& o : CellGrid::forward_offsets()) {
                const CellGrid::Run* other = grid_.neighbour(run.key, o[0], o[1], o[2]);
                if (other == nullptr) continue;
                for (std::uint32_t i = run.begin; i < run.end; ++i) {
                    for (std::uint32_t j = other->begin; j < other->end; ++j) add(order[i], order[j]);
                }
            }
        }
        std::sort(contacts.begin(), contacts.end());
    }

    void prepare(ParticlePool& pool, std::vector<std::uint8_t>& dead, const CollisionParticles& p,
                 TaskSystem& tasks) override {
        enabled_ = cell_size(p) > 0.0f && p.count >= 2;
        if (!enabled_) return;
        grid_.build(p, cell_size(p), tasks);
        reorder(pool, dead, tasks);
        link_neighbours(tasks);
    }

    std::uint32_t sweep(CollisionParticles& p, TaskSystem& tasks) override {
        if (!enabled_) return 0;
        const bool jacobi = p.scheme == CollisionScheme::jacobi;
        if (jacobi) clear_accumulators(p.count, tasks);
        std::uint32_t touching = 0;
        for (std::uint32_t colour = 0; colour < CellGrid::kColours; ++colour) {
            const std::uint32_t first = grid_.colour_begin(colour), last = grid_.colour_begin(colour + 1);
            const std::uint32_t ranges = (last - first + kRunsPerRange - 1) / kRunsPerRange;
            range_touching_.assign(ranges, 0);
            tasks.for_each_range(ranges, [&](std::uint32_t range, std::uint32_t) {
                const std::uint32_t begin = first + range * kRunsPerRange, end = std::min(last, begin + kRunsPerRange);
                std::uint32_t count = 0;
                for (std::uint32_t k = begin; k < end; ++k) {
                    const std::uint32_t run = grid_.colour_runs()[k];
                    if (p.may_die) {
                        count += jacobi ? process_run<true, true>(p, run) : process_run<false, true>(p, run);
                    } else {
                        count += jacobi ? process_run<true, false>(p, run) : process_run<false, false>(p, run);
                    }
                }
                range_touching_[range] = count;
            });
            for (std::uint32_t c : range_touching_) touching += c;
        }
        if (jacobi) apply_accumulators(p, tasks);
        return touching;
    }

private:
    // After the reorder a cell's particles are the indices [run.begin, run.end).
    void reorder(ParticlePool& pool, std::vector<std::uint8_t>& dead, TaskSystem& tasks) {
        const std::vector<std::uint32_t>& order = grid_.order();
        source_.assign(order.begin(), order.end());
        for (std::uint32_t i = 0; i < pool.size; ++i) {
            if (dead[i]) source_.push_back(i);  // the dead last, removed after the boundary
        }
        for (auto* column : {&pool.x, &pool.y, &pool.z, &pool.vx, &pool.vy, &pool.vz, &pool.birth_time}) {
            gather(*column, scratch_floats_, source_, tasks);
        }
        gather(pool.id, scratch_ids_, source_, tasks);
        for (auto* column : {&pool.lifetime, &pool.inv_mass, &pool.radius, &pool.restitution}) {
            if (column->stored) gather(column->data, scratch_floats_, source_, tasks);
        }
        gather(dead, scratch_flags_, source_, tasks);
    }

    void link_neighbours(TaskSystem& tasks) {
        const auto& runs = grid_.runs();
        const auto count = static_cast<std::uint32_t>(runs.size());
        neighbours_.resize(std::size_t{count} * 13);
        const std::uint32_t ranges = (count + kRunsPerRange * 16 - 1) / (kRunsPerRange * 16);
        tasks.for_each_range(ranges, [&](std::uint32_t range, std::uint32_t) {
            const std::uint32_t begin = range * kRunsPerRange * 16, end = std::min(count, begin + kRunsPerRange * 16);
            for (std::uint32_t r = begin; r < end; ++r) {
                const auto& offsets = CellGrid::forward_offsets();
                for (std::size_t o = 0; o < offsets.size(); ++o) {
                    const CellGrid::Run* n = grid_.neighbour(runs[r].key, offsets[o][0], offsets[o][1], offsets[o][2]);
                    neighbours_[std::size_t{r} * 13 + o] = n != nullptr ? static_cast<std::uint32_t>(n - runs.data()) : kNoRun;
                }
            }
        });
    }

    // The dead are sorted out of the cells by prepare(); only a kill boundary
    // between two passes can add more, so only then are flags checked.
    template <bool Jacobi, bool MayDie>
    std::uint32_t process_run(CollisionParticles& p, std::uint32_t run_index) {
        const CellGrid::Run& run = grid_.runs()[run_index];
        // Most candidates are farther apart than any pair can reach: reject
        // those on the distance alone before reading radii and masses.
        const float reach = 2.0f * p.max_radius + p.contact_margin;
        const float reach2 = reach * reach;
        std::uint32_t touching = 0;
        auto candidate = [&](std::uint32_t a, std::uint32_t b) {
            if constexpr (MayDie) {
                if (p.dead[a] | p.dead[b]) return;
            }
            const float dx = p.x[a] - p.x[b], dy = p.y[a] - p.y[b], dz = p.z[a] - p.z[b];
            if (dx * dx + dy * dy + dz * dz < reach2) touching += pair<Jacobi>(p, a, b);
        };
        for (std::uint32_t a = run.begin; a < run.end; ++a) {
            for (std::uint32_t b = a + 1; b < run.end; ++b) candidate(a, b);
        }
        for (std::uint32_t o = 0; o < 13; ++o) {
            const std::uint32_t n = neighbours_[std::size_t{run_index} * 13 + o];
            if (n == kNoRun) continue;
            const CellGrid::Run& other = grid_.runs()[n];
            for (std::uint32_t a = run.begin; a < run.end; ++a) {
                for (std::uint32_t b = other.begin; b < other.end; ++b) candidate(a, b);
            }
        }
        return touching;
    }

    template <bool Jacobi>
    std::uint32_t pair(CollisionParticles& p, std::uint32_t a, std::uint32_t b) {
        if constexpr (!Jacobi) {
            return resolve_pair_in_place(p, a, b);
        } else {
            PairResponse r;
            if (!pair_response(p, a, b, r)) return 0;
            const float ja = r.impulse * r.wa + r.push_a * r.velocity_from_push;
            const float jb = r.impulse * r.wb + r.push_b * r.velocity_from_push;
            Accumulator& A = acc_[a];
            Accumulator& B = acc_[b];
            A.dx += r.nx * r.push_a, A.dy += r.ny * r.push_a, A.dz += r.nz * r.push_a;
            B.dx -= r.nx * r.push_b, B.dy -= r.ny * r.push_b, B.dz -= r.nz * r.push_b;
            A.dvx += r.nx * ja, A.dvy += r.ny * ja, A.dvz += r.nz * ja;
            B.dvx -= r.nx * jb, B.dvy -= r.ny * jb, B.dvz -= r.nz * jb;
            A.contacts += 1.0f;
            B.contacts += 1.0f;
            return 1;
        }
    }

    struct Accumulator {
        float dx, dy, dz, dvx, dvy, dvz, contacts;
    };

    void clear_accumulators(std::uint32_t n, TaskSystem&) { acc_.assign(n, Accumulator{}); }

    void apply_accumulators(CollisionParticles& p, TaskSystem& tasks) {
        const std::uint32_t n = p.count;
        const std::uint32_t ranges = (n + kParticlesPerRange - 1) / kParticlesPerRange;
        tasks.for_each_range(ranges, [&](std::uint32_t range, std::uint32_t) {
            const std::uint32_t begin = range * kParticlesPerRange, end = std::min(n, begin + kParticlesPerRange);
            for (std::uint32_t i = begin; i < end; ++i) {
                const Accumulator& a = acc_[i];
                const float share = 1.0f / std::max(a.contacts, 1.0f);  // average, so corrections never overshoot
                p.x[i] += a.dx * share, p.y[i] += a.dy * share, p.z[i] += a.dz * share;
                p.vx[i] += a.dvx * share, p.vy[i] += a.dvy * share, p.vz[i] += a.dvz * share;
            }
        });
    }

    CellGrid grid_;
    bool enabled_ = false;
    std::vector<std::uint32_t> source_;
    std::vector<float> scratch_floats_;
    std::vector<std::uint32_t> scratch_ids_;
    std::vector<std::uint8_t> scratch_flags_;
    std::vector<std::uint32_t> neighbours_;
    std::vector<std::uint32_t> range_touching_;
    std::vector<Accumulator> acc_;
};

}  // namespace

std::unique_ptr<Solver> make_grid_solver() { return std::make_unique<GridSolver>(); }

}  // namespace mote::detail
