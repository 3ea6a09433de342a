#pragma once
// One fuzz target per parser. Each reads arbitrary bytes and, when they are
// accepted, checks that writing the result and reading it again gives the
// same thing; a broken promise traps, so the fuzzer reports it as a crash.
// The libFuzzer entry points (fuzz_*.cpp) and the regression test that
// replays the corpus (tests/io/fuzz_corpus_test.cpp) share these.

#include <cstddef>
#include <cstdint>
#include <span>

namespace mote::io::fuzz {

struct Target {
    const char* name;  ///< also the folder of its corpus: tests/fuzz/corpus/<name>/
    void (*run)(const std::uint8_t* data, std::size_t size);
};

void emitter_json(const std::uint8_t* data, std::size_t size);
void scene_json(const std::uint8_t* data, std::size_t size);
void emitter_binary(const std::uint8_t* data, std::size_t size);
void scene_binary(const std::uint8_t* data, std::size_t size);
void snapshot_binary(const std::uint8_t* data, std::size_t size);
void look_json(const std::uint8_t* data, std::size_t size);
void look_binary(const std::uint8_t* data, std::size_t size);
/// A snapshot read with validation and, when accepted, resumed for a few
/// frames (small ones only): resume must take whatever validation accepts,
/// and no particle column may turn NaN.
void snapshot_resume(const std::uint8_t* data, std::size_t size);

std::span<const Target> targets();

}  // namespace mote::io::fuzz
