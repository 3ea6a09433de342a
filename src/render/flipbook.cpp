// Which flipbook frames a particle shows. The particle vertex shader
// (shader_sources.cpp, flipbook()) does the same arithmetic in the same
// order, in 32-bit floats; tests/render/flipbook_test.cpp holds the two to it.

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "mote/render/particle_look.hpp"

namespace mote::render {

std::uint32_t flipbook_frames(const FlipbookDesc& f) {
    const std::uint32_t tiles = std::max(f.columns, 1u) * std::max(f.rows, 1u);
    return f.frame_count == 0 ? tiles : std::min(f.frame_count, tiles);
}

FlipbookFrame flipbook_frame(const FlipbookDesc& f, float life, float age, float speed, std::uint32_t id) {
    const std::uint32_t frames = flipbook_frames(f);
    const auto count = static_cast<float>(frames);
    float position = 0.0f;  // in frames from the first, before start_frame
    switch (f.mode) {
        case FlipbookMode::lifetime: position = life * f.cycles * count; break;
        case FlipbookMode::fps: position = std::max(age, 0.0f) * f.fps; break;
        case FlipbookMode::speed: {
            const float t = std::clamp((speed - f.range.from) / (f.range.to - f.range.from), 0.0f, 1.0f);
            position = t * (count - 1.0f);
            break;
        }
        case FlipbookMode::random: position = static_cast<float>(hash_id(id) % frames); break;
    }
    if (!std::isfinite(position)) position = 0.0f;
    const float whole = std::floor(position);
    // Whole frames wrap in doubles' precision of a float: fmod is exact.
    const auto index = static_cast<std::uint32_t>(std::fmod(whole, count));
    FlipbookFrame out;
    out.first = (index + f.start_frame) % frames;
    const bool blends = f.blend && f.mode != FlipbookMode::random;
    out.blend = blends ? position - whole : 0.0f;
    out.second = blends ? (out.first + 1) % frames : out.first;
    if (f.mode == FlipbookMode::speed && blends && index + 1 >= frames)
        out.second = out.first;  // no wrap past the last
    return out;
}

FlipbookFrame flipbook_frame(const RenderDesc& look, const ParticleView& p, std::size_t i) {
    const float lifetime = p.lifetime[i];
    const float age = p.age(i);
    const float life = lifetime > 0.0f && !std::isinf(lifetime) ? std::clamp(age / lifetime, 0.0f, 1.0f) : 0.0f;
    const std::uint32_t id = i < p.id.size() ? p.id[i] : 0u;
    return flipbook_frame(look.texture.flipbook, life, age, glm::length(p.velocity(i)), id);
}

}  // namespace mote::render
