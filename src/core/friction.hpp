#pragma once
// Coulomb friction as the contact passes apply it (docs/physics.md,
// "Friction"): written once here so the pairs, the boundary and the world
// colliders follow one rule, without branches so the loops vectorise.
//
// Positionally (the substeps, after Macklin et al. 2014, "Unified particle
// physics for real-time applications", eq. 24): a contact's tangential motion
// over the substep is cancelled while it is at most mu_s times its depth d
// (the normal correction, the normal impulse times the substep: it sticks),
// else cut by mu_d times d (it slides).
//
// As impulses (the fused pass, without inter-collisions): the tangential
// velocity loses at most mu_d times the normal velocity change, all of it
// while it is at most mu_s times that change; the update's motion along the
// surface is braked by as much.

#include <cmath>

#include "select.hpp"

// The kernels call these inside vectorised loops: a call there would keep
// the loop scalar (GCC leaves a rub that uses them out of line otherwise).
#if defined(__GNUC__) || defined(__clang__)
#define MOTE_FRICTION_INLINE inline __attribute__((always_inline))
#else
#define MOTE_FRICTION_INLINE inline
#endif

namespace mote::detail {

/// The fraction of a contact's tangential motion `slide` (>= 0) that
/// friction cancels for a push `push` (>= 0): all of it while sticking, else
/// mu_d x push of it. With no push, none (or all of a zero motion).
MOTE_FRICTION_INLINE float friction_scale(float slide, float push, float mu_s, float mu_d) {
    const bool moving = slide > 0.0f;
    const float sliding = moving ? lesser(1.0f, mu_d * push / (moving ? slide : 1.0f)) : 0.0f;
    return slide <= mu_s * push ? 1.0f : sliding;
}

}  // namespace mote::detail
