// libFuzzer entry point for the scene_json parser (see fuzz_targets.hpp).
#include "fuzz_targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    mote::io::fuzz::scene_json(data, size);
    return 0;
}
