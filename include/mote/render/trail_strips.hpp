#pragma once
/// Trails and ribbons as camera-facing triangle strips: two vertices a point,
/// offset by half the width either way along cross(tangent, towards the eye),
/// every strip of an emitter joined into one by repeated (degenerate) vertices
/// so that one draw call draws them all. GL-free: the renderer uploads
/// `vertices()`; tests read them.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "mote/math.hpp"
#include "mote/particles.hpp"
#include "mote/render/render_desc.hpp"
#include "mote/render/trail_history.hpp"

namespace mote::render {

struct TrailVertex {
    vec3 position{0.0f};    ///< in the world
    glm::vec4 color{1.0f};  ///< linear RGB and opacity
};

class TrailStrips {
public:
    /// A strip per particle of `history` (updated from `particles` this frame):
    /// the particle's position, then its points newest first, the oldest cut
    /// where it is max_time old.
    void build_trails(const TrailHistory& history, const ParticleView& particles, const RenderDesc& look, vec3 eye);
    /// Strips through the particles in spawn-id order, newest first, split
    /// every `ribbon_split` spawn ids and where neighbours are more than
    /// `ribbon_max_gap` apart.
    void build_ribbons(const ParticleView& particles, const RenderDesc& look, vec3 eye);

    /// The last build's vertices, one GL_TRIANGLE_STRIP.
    std::span<const TrailVertex> vertices() const { return vertices_; }
    /// Strips in the last build (polylines of at least two points).
    std::size_t strips() const { return strips_; }
    /// Times a buffer grew since these strips were made.
    std::uint64_t growths() const { return growths_; }

private:
    struct LinePoint {
        vec3 position;
        float u;         ///< 0 head .. 1 tail
        glm::vec4 tint;  ///< the particle's colour and opacity (or white)
        float width;     ///< before width_over_trail (unit: m)
    };
    /// Appends the polyline in line_ as one more strip.
    void emit(const TrailDesc& trail, vec3 eye);
    void add_line_point(const LinePoint& point);
    template <class T>
    void reserve_for(std::vector<T>& v, std::size_t n);

    std::vector<LinePoint> line_;
    std::vector<TrailVertex> vertices_;
    std::vector<std::uint32_t> order_;
    std::size_t strips_ = 0;
    std::uint64_t growths_ = 0;
};

}  // namespace mote::render
