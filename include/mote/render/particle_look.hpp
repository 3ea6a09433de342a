#pragma once
/// What colour, opacity and size a RenderDesc gives one particle, evaluated
/// on the CPU exactly as the particle shader does on the GPU (same curves,
/// same drivers). The renderer uses it for particle-coloured lights; tests
/// use it to predict pixels; an editor can show it.

#include <cstddef>
#include <cstdint>

#include "mote/math.hpp"
#include "mote/particles.hpp"
#include "mote/render/render_desc.hpp"

namespace mote::render {

/// The parameter t in [0, 1] that `driver` gives particle i (0 for constant).
float driver_parameter(Driver driver, const DriverRange& range, const ParticleView& particles, std::size_t i);

/// Linear RGB of particle i, times its tint (ParticleView::color) when stored.
vec3 color_at(const RenderDesc& look, const ParticleView& particles, std::size_t i);
/// Opacity of particle i in [0, 1], before the texture's alpha, times its tint's alpha when stored.
float opacity_at(const RenderDesc& look, const ParticleView& particles, std::size_t i);
/// Full size of particle i along its x, y, z before velocity stretching (unit: m):
/// scale x collider diameter (by_collider) x over_lifetime x the per-axis curves
/// x by_speed x the particle's size multiplier (ParticleView::scale).
vec3 size_at(const RenderDesc& look, const ParticleView& particles, std::size_t i);
/// The angle particle i is turned by (unit: rad): its rotation, 0 when the
/// look stretches along the velocity.
float rotation_at(const RenderDesc& look, const ParticleView& particles, std::size_t i);
/// The unit axis, in the particle's frame, it turns about: z for quads (their
/// plane), the look's spin axis or random_spin_axis(id) for meshes.
vec3 spin_axis_at(const RenderDesc& look, const ParticleView& particles, std::size_t i);
/// A direction uniform on the sphere from two hash_id()s of the spawn id.
vec3 random_spin_axis(std::uint32_t id);

/// The flipbook frames a particle shows: `first`, cross-faded into `second`
/// by `blend` (0 without blending), each in [0, frames used).
struct FlipbookFrame {
    std::uint32_t first = 0;
    std::uint32_t second = 0;
    float blend = 0.0f;
    bool operator==(const FlipbookFrame&) const = default;
};
/// The frames of a particle of `life` (age / lifetime, 0 when infinite),
/// `age` (s), `speed` (m/s) and spawn id `id`, as the particle shader picks them.
FlipbookFrame flipbook_frame(const FlipbookDesc& flipbook, float life, float age, float speed, std::uint32_t id);
FlipbookFrame flipbook_frame(const RenderDesc& look, const ParticleView& particles, std::size_t i);
/// The frames a flipbook plays: frame_count, or every tile when it is 0.
std::uint32_t flipbook_frames(const FlipbookDesc& flipbook);
/// A 32-bit integer hash (Wellons's lowbias32), the same in the shader: a
/// particle's random flipbook frame and anything else drawn per spawn id.
constexpr std::uint32_t hash_id(std::uint32_t x) {
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}

}  // namespace mote::render
