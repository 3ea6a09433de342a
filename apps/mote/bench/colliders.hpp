#pragma once
// `mote bench colliders`: what world colliders cost. One emitter of sphere
// particles (no inter-collisions) rains onto a floor (its boundary) among 0,
// 10, 100 and 1,000 colliders scattered over 40 m x 40 m (spheres, boxes and
// capsules), on 1 thread and on N; ms per frame after a warm-up, each count
// against none, and the state hash of both thread counts, which must agree.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace mote::bench {

struct CollidersOptions {
    std::optional<std::uint32_t> particles;  // default 200,000, --quick 20,000
    std::vector<std::uint32_t> counts;       // colliders per run; default 0, 10, 100, 1000
    std::uint32_t threads = 2;
    std::optional<std::uint32_t> warmup;  // frames before timing; default 60, --quick 10
    std::optional<std::uint32_t> frames;  // timed frames; default 60, --quick 5
    bool inter = false;                   // the particles collide with each other too (default quality)
    std::string json_path;
    bool quick = false;
};

/// 0 when every run's 1 and N thread state hashes agree, 1 otherwise.
int run_colliders(const CollidersOptions& options);

}  // namespace mote::bench
