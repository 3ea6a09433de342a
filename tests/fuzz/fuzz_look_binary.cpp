// libFuzzer entry point for the look_binary parser (see fuzz_targets.hpp).
#include "fuzz_targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    mote::io::fuzz::look_binary(data, size);
    return 0;
}
