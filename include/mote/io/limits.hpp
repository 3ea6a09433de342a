#pragma once
/// What a file may hold at most. Readers check every length and count against
/// these and against the bytes left in the file before allocating anything,
/// so a hostile or damaged file costs at most memory proportional to its size.

#include <cstddef>
#include <cstdint>

#include "mote/emitter_desc.hpp"

namespace mote::io {

inline constexpr std::uint64_t kMaxJsonBytes = 64ull << 20;    ///< a JSON file's size (64 MiB)
inline constexpr std::uint32_t kMaxJsonDepth = 64;             ///< nesting of arrays and objects
inline constexpr std::uint64_t kMaxJsonValues = 8'000'000;     ///< values (numbers, strings, arrays...) in a JSON file
inline constexpr std::uint64_t kMaxBinaryBytes = 64ull << 30;  ///< a binary file's size (64 GiB)
inline constexpr std::uint32_t kMaxStringBytes = 4096;         ///< a name or a path, in bytes of UTF-8
inline constexpr std::uint32_t kMaxDurations = 1024;           ///< spawning.interval.durations (as validate())
inline constexpr std::uint32_t kMaxCurveKeysRead =
    1024;  ///< keys of a curve or gradient as read (validate() allows 16)
inline constexpr std::uint32_t kMaxSceneEmitters = 100'000;         ///< emitter instances in a scene or snapshot
inline constexpr std::uint32_t kMaxSceneColliders = 100'000;        ///< world colliders in a scene or snapshot
inline constexpr std::uint32_t kMaxSceneVolumes = 100'000;          ///< kill and trigger volumes in a scene or snapshot
inline constexpr std::uint32_t kMaxParticles = kMaxParticlesLimit;  ///< particles of one emitter in a snapshot
inline constexpr std::size_t kMaxDiagnostics = 1000;  ///< reported per file; one more says how many were left out

}  // namespace mote::io
