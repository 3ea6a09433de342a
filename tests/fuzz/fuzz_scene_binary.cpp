// libFuzzer entry point for the scene_binary parser (see fuzz_targets.hpp).
#include "fuzz_targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    mote::io::fuzz::scene_binary(data, size);
    return 0;
}
