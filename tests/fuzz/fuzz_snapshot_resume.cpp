// libFuzzer entry point for the snapshot_resume target (see fuzz_targets.hpp).
#include "fuzz_targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    mote::io::fuzz::snapshot_resume(data, size);
    return 0;
}
