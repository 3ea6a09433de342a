#pragma once
// `mote bench forces`: what each of version 7's force modules costs. N
// points in free fall in a box boundary (the scaling benchmark's free-fall
// row), once with gravity alone and once more with each module on: drag,
// a vortex, an attractor, turbulence, velocity over lifetime, limit velocity
// and a world force field. ms per step on 1 thread and on N, side by side,
// and each row's cost over the plain row's; the state hash on 1 and N
// threads, which must agree.

#include <cstdint>
#include <string>

namespace mote::bench {

struct ForcesOptions {
    std::uint32_t particles = 1'000'000;
    std::uint32_t threads = 2;
    std::uint32_t steps = 30;  // timed steps per row, after 5 untimed
    std::string json_path;
    bool quick = false;  // 50,000 particles, 5 steps
};

/// 0 when every row's 1 and N thread state hashes agree, 1 otherwise.
int run_forces(const ForcesOptions& options);

}  // namespace mote::bench
