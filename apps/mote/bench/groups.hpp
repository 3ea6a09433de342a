#pragma once
// `mote bench groups`: what a collision group costs. Two emitters of N
// sphere grains each fall into one box and pile up, with inter-collisions
// at the default quality: alone (each meets only its own grains), in one
// collision group (they meet each other's too), and as one emitter of 2 N.
// ms per frame after a warm-up for each N, and ns per particle, so the
// group's cost can be read against the particle count; the group's state
// hash on 1 thread and on N, which must agree.

#include <cstdint>
#include <string>
#include <vector>

namespace mote::bench {

struct GroupsOptions {
    std::vector<std::uint32_t> sizes;  // grains per emitter; default 2000, 8000, 32000 (--quick 1000)
    std::uint32_t threads = 2;
    std::uint32_t warmup = 90;  // frames before timing: the grains land and start to pile
    std::uint32_t frames = 30;
    std::string json_path;
    bool quick = false;
};

/// 0 when every group's 1 and N thread state hashes agree, 1 otherwise.
int run_groups(const GroupsOptions& options);

}  // namespace mote::bench
