#pragma once
// `mote bench emitters`: many small effects in one world. K copies of a
// scene's emitter instances (the fountain), each its own instance on a square
// grid 5 m apart, stepped together; ms per frame and particles on 1 thread
// and on N, and the state hash of both, which must be the same.

#include <cstdint>
#include <optional>
#include <string>

namespace mote::bench {

struct EmittersOptions {
    std::string scene;                    // the scene whose instances are copied (scenes/fountain.scene.json)
    std::optional<std::uint32_t> copies;  // default 400, --quick 16
    std::uint32_t threads = 2;
    std::optional<std::uint32_t> warmup;  // frames before timing; default 180, --quick 30
    std::optional<std::uint32_t> frames;  // timed frames; default 60, --quick 10
    std::string json_path;
    bool quick = false;  // a small world, for smoke tests
};

/// 0 when the runs agree, 1 when the scene cannot be read, the state hashes
/// of 1 and N threads differ or a copy's particles leave its square of the grid.
int run_emitters(const EmittersOptions& options);

}  // namespace mote::bench
