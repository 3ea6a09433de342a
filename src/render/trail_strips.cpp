// Strip geometry for trails and ribbons. The side direction of a point is
// cross(tangent, to_eye), so the strip shows its full width to the camera;
// where the two are parallel (a trail seen end on) the last good side is
// kept, so the strip does not twist.

#include "mote/render/trail_strips.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "mote/render/curve.hpp"
#include "mote/render/particle_look.hpp"

namespace mote::render {
namespace {

constexpr float kMinSegment = 1e-6f;  // m: points closer than this to the last are one point

float life_parameter(const ParticleView& p, std::size_t i) {
    const float lifetime = p.lifetime[i];
    if (!std::isfinite(lifetime) || lifetime <= 0.0f) return 0.0f;
    return std::clamp(p.age(i) / lifetime, 0.0f, 1.0f);
}

vec3 any_perpendicular(vec3 v) {
    const vec3 helper = std::abs(v.y) < 0.9f ? vec3{0.0f, 1.0f, 0.0f} : vec3{1.0f, 0.0f, 0.0f};
    const vec3 side = glm::cross(v, helper);
    const float length = glm::length(side);
    return length > 0.0f ? side / length : vec3{1.0f, 0.0f, 0.0f};
}

vec3 to_world(const ParticleView& p, bool in_world, vec3 position) {
    if (in_world || p.space != SimulationSpace::local) return position;
    return p.transform.position + p.transform.orientation * position;
}

glm::vec4 particle_tint(const RenderDesc& look, const ParticleView& p, std::size_t i) {
    if (!look.trail.inherit_color) return glm::vec4{1.0f};
    return {color_at(look, p, i), opacity_at(look, p, i)};
}

}  // namespace

template <class T>
void TrailStrips::reserve_for(std::vector<T>& v, std::size_t n) {
    if (n > v.capacity()) {
        v.reserve(std::max(n, 2 * v.capacity()));
        ++growths_;
    }
}

void TrailStrips::add_line_point(const LinePoint& point) {
    if (!line_.empty() && glm::distance(line_.back().position, point.position) < kMinSegment) return;
    line_.push_back(point);
}

void TrailStrips::emit(const TrailDesc& trail, vec3 eye) {
    const std::size_t m = line_.size();
    if (m < 2) return;
    // 2 vertices a point, and 2 repeated ones joining this strip to the last.
    reserve_for(vertices_, vertices_.size() + 2 * m + 2);
    const bool join = !vertices_.empty();
    vec3 last_side{0.0f};
    for (std::size_t k = 0; k < m; ++k) {
        const LinePoint& q = line_[k];
        const vec3 tangent = line_[k == 0 ? 0 : k - 1].position - line_[std::min(k + 1, m - 1)].position;
        vec3 side = glm::cross(tangent, eye - q.position);
        const float length = glm::length(side);
        if (length > 1e-12f) {
            side /= length;
        } else {
            side = k == 0 ? any_perpendicular(tangent) : last_side;
        }
        last_side = side;
        const float half = 0.5f * q.width * evaluate(trail.width_over_trail, q.u);
        const vec3 rgb = vec3(q.tint) * evaluate(trail.color_over_trail, q.u);
        const float alpha = std::clamp(q.tint.w * evaluate(trail.opacity_over_trail, q.u), 0.0f, 1.0f);
        const TrailVertex a{q.position + side * half, glm::vec4{rgb, alpha}};
        const TrailVertex b{q.position - side * half, glm::vec4{rgb, alpha}};
        if (k == 0 && join) {
            const TrailVertex last = vertices_.back();
            vertices_.push_back(last);
            vertices_.push_back(a);
        }
        vertices_.push_back(a);
        vertices_.push_back(b);
    }
    ++strips_;
}

void TrailStrips::build_trails(const TrailHistory& history, const ParticleView& p, const RenderDesc& look, vec3 eye) {
    vertices_.clear();
    strips_ = 0;
    const TrailDesc& trail = look.trail;
    reserve_for(line_, std::size_t{history.ring_size()} + 2);
    const auto now = static_cast<float>(p.time);
    const bool in_world = trail.world_space;
    for (std::size_t i = 0, n = std::min(history.size(), p.size()); i < n; ++i) {
        line_.clear();
        const glm::vec4 tint = particle_tint(look, p, i);
        const float width = trail.width * evaluate(trail.width_over_lifetime, life_parameter(p, i));
        const vec3 head = in_world ? p.world_position(i) : p.position(i);
        add_line_point({to_world(p, in_world, head), 0.0f, tint, width});
        float previous_age = 0.0f;
        vec3 previous = head;
        for (std::size_t k = 0, count = history.point_count(i); k < count; ++k) {
            const TrailPoint& point = history.point(i, k);
            const float age = now - point.time;
            if (age >= trail.max_time) {
                // Cut the segment where it is max_time old: the tail's end.
                const float f = age > previous_age ? (trail.max_time - previous_age) / (age - previous_age) : 0.0f;
                add_line_point({to_world(p, in_world, previous + (point.position - previous) * f), 1.0f, tint, width});
                break;
            }
            add_line_point({to_world(p, in_world, point.position), age / trail.max_time, tint, width});
            previous_age = age;
            previous = point.position;
        }
        emit(trail, eye);
    }
}

void TrailStrips::build_ribbons(const ParticleView& p, const RenderDesc& look, vec3 eye) {
    vertices_.clear();
    strips_ = 0;
    const TrailDesc& trail = look.trail;
    const std::size_t n = p.size();
    reserve_for(order_, n);
    order_.resize(n);
    // Newest first: the ribbon's head is the particle nearest the emitter.
    for (std::size_t i = 0; i < n; ++i) order_[i] = static_cast<std::uint32_t>(n - 1 - i);
    if (!std::is_sorted(p.id.begin(), p.id.end())) {
        std::sort(order_.begin(), order_.end(), [&](std::uint32_t a, std::uint32_t b) { return p.id[a] > p.id[b]; });
    }
    reserve_for(line_, n);
    std::size_t start = 0;
    while (start < n) {
        const std::uint32_t group = trail.ribbon_split > 0 ? p.id[order_[start]] / trail.ribbon_split : 0;
        std::size_t end = start + 1;
        for (; end < n; ++end) {
            const std::uint32_t i = order_[end];
            if (trail.ribbon_split > 0 && p.id[i] / trail.ribbon_split != group) break;
            if (trail.ribbon_max_gap > 0.0f &&
                glm::distance(p.world_position(order_[end - 1]), p.world_position(i)) > trail.ribbon_max_gap) {
                break;
            }
        }
        line_.clear();
        const float last = static_cast<float>(std::max<std::size_t>(end - start, 2) - 1);
        for (std::size_t k = start; k < end; ++k) {
            const std::uint32_t i = order_[k];
            const float width = trail.width * evaluate(trail.width_over_lifetime, life_parameter(p, i));
            add_line_point(
                {p.world_position(i), static_cast<float>(k - start) / last, particle_tint(look, p, i), width});
        }
        emit(trail, eye);
        start = end;
    }
}

}  // namespace mote::render
