// libFuzzer entry point for the emitter_binary parser (see fuzz_targets.hpp).
#include "fuzz_targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    mote::io::fuzz::emitter_binary(data, size);
    return 0;
}
