#pragma once
// Random descs and scenes for round-trip tests. Written field by field, by
// hand and independently of src/io/fields.hpp: a field the formats forget
// makes the round trips fail.

#include <cstdint>
#include <random>

#include "mote/emitter_desc.hpp"
#include "mote/scene.hpp"

namespace mote::io::testing {

class Random {
public:
    explicit Random(std::uint64_t seed) : engine_(seed) {}

    /// Any finite float: specials, short decimals, and arbitrary bit patterns.
    float any_float();
    /// A float in (0, hi], with a few decimals or arbitrary bits.
    float positive(float hi = 100.0f);
    float unit();  ///< in [0, 1]
    std::uint32_t below(std::uint32_t n);
    bool coin() { return below(2) == 1; }
    std::uint64_t any_u64() { return engine_(); }
    /// In [-range, range] with at most 2 decimals, as an editor gives angles.
    float degrees(float range);

private:
    std::mt19937_64 engine_;
};

/// Every field random; values anywhere (read with validate off).
EmitterDesc any_emitter(Random& r);
/// Every field random, but valid: validate() finds nothing.
EmitterDesc valid_emitter(Random& r);
/// `count` instances of random placements and motions; `emitters` distinct
/// descs shared among them; paths set on some when `with_paths`.
SceneDesc any_scene(Random& r, bool valid, int count, int emitters, bool with_paths);
/// A motion of any type; `valid`: one that validate(ParentMotion) accepts.
ParentMotion any_motion(Random& r, bool valid);
/// A world collider of a scene: any values, or valid ones (a motion only on a kinematic one).
SceneCollider any_collider(Random& r, bool valid);

}  // namespace mote::io::testing
