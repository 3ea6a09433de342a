#pragma once
/// What colour, opacity and size a RenderDesc gives one particle, evaluated
/// on the CPU exactly as the particle shader does on the GPU (same curves,
/// same drivers). The renderer uses it for particle-coloured lights; tests
/// use it to predict pixels; an editor can show it.

#include <cstddef>

#include "mote/math.hpp"
#include "mote/particles.hpp"
#include "mote/render/render_desc.hpp"

namespace mote::render {

/// The parameter t in [0, 1] that `driver` gives particle i (0 for constant).
float driver_parameter(Driver driver, const DriverRange& range, const ParticleView& particles, std::size_t i);

/// Linear RGB of particle i.
vec3 color_at(const RenderDesc& look, const ParticleView& particles, std::size_t i);
/// Opacity of particle i in [0, 1], before the texture's alpha.
float opacity_at(const RenderDesc& look, const ParticleView& particles, std::size_t i);
/// Full size of particle i along its x, y, z before velocity stretching (unit: m).
vec3 size_at(const RenderDesc& look, const ParticleView& particles, std::size_t i);

}  // namespace mote::render
