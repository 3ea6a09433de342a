#pragma once
// GLSL 3.30 core sources of the renderer's programs (shader_sources.cpp).

namespace mote::render::shaders {

/// Attribute locations shared by the particle and collider programs and the
/// vertex arrays that feed them. Per-instance columns come straight from the
/// simulation's arrays, one float each.
namespace location {
inline constexpr unsigned vertex = 0;
inline constexpr unsigned normal = 1;
inline constexpr unsigned uv = 2;
/// then y, z, vx, vy, vz, birth, lifetime, radius, id, and version 7's
/// rotation, size multiplier and packed tint
inline constexpr unsigned x = 3;
inline constexpr unsigned first_column = x;
inline constexpr unsigned column_count = 13;
inline constexpr unsigned id = first_column + 9;     ///< the spawn id: an unsigned integer attribute
inline constexpr unsigned tint = first_column + 12;  ///< RGBA8, red in the low byte: an unsigned integer attribute
}  // namespace location

extern const char* const particle_vertex;
extern const char* const particle_fragment;
/// lit_surface(): appended to the fragment shaders of lit surfaces.
extern const char* const lighting;
extern const char* const collider_vertex;
extern const char* const line_vertex;
extern const char* const line_fragment;
extern const char* const ground_vertex;
extern const char* const ground_fragment;
extern const char* const output_vertex;
extern const char* const output_fragment;
extern const char* const trail_vertex;
extern const char* const trail_fragment;

}  // namespace mote::render::shaders
