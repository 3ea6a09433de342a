#pragma once
// `mote bench scaling`: milliseconds per step against particle count, and the
// speed-up of N threads over one, measured side by side in one run; first a
// STREAM-style triad gives the memory-bandwidth floor of the free-fall rows.
// `mote bench quality`: how well each collision setting settles a deep pile.

#include <cstdint>
#include <string>

namespace mote::bench {

struct ScalingOptions {
    std::uint32_t threads = 2;
    std::uint32_t iterations = 0;  // 0: WorldDesc's default
    std::uint32_t substeps = 0;    // 0: WorldDesc's default
    std::string json_path;
    bool quick = false;     // smaller counts, for smoke tests
    bool no_triad = false;  // skip the memory-bandwidth floor measured before the workloads
};

int run_scaling(const ScalingOptions& options);

struct QualityOptions {
    std::uint32_t threads = 1;
    float max_depenetration_speed = 0.0f;  // 0: WorldDesc's default
    std::string only;                      // "scheme:iterations:substeps" to run one setting
    std::string json_path;
    bool quick = false;
};

int run_quality(const QualityOptions& options);

}  // namespace mote::bench
