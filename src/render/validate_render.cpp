// validate(RenderDesc), validate(ViewDesc) and the curve checks. Like the
// core's validate(): finiteness on every float, ranges only on the fields the
// chosen modes use, so a hidden field the editor cannot show never blocks a desc.

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <utility>

#include "mote/checker.hpp"
#include "mote/format_value.hpp"
#include "mote/render/render_desc.hpp"
#include "mote/render/view_desc.hpp"

namespace mote::render {
namespace {

template <typename T>
std::string format(const T& v) {
    return format_value(v);
}

constexpr float kUnbounded = std::numeric_limits<float>::infinity();

void check_range(Checker& c, const std::string& field, const DriverRange& range) {
    const bool from_ok = c.finite(field + ".from", range.from);
    const bool to_ok = c.finite(field + ".to", range.to);
    if (from_ok && to_ok && range.from == range.to) c.fail(field, "from must differ from to", format(range.from));
}

bool uses_range(Driver d) { return d == Driver::distance || d == Driver::speed; }

void check_color(Checker& c, const ColorDesc& color) {
    c.each_non_negative("color.base", color.base);
    if (color.driver == Driver::constant) return;
    if (color.source == ColorSource::gradient) {
        c.append(validate(color.gradient, c.path("color.gradient")));
    } else {
        c.append(validate(color.curve, 0.0f, kUnbounded, c.path("color.curve")));
    }
    if (uses_range(color.driver)) check_range(c, "color.range", color.range);
}

void check_opacity(Checker& c, const OpacityDesc& opacity) {
    c.in_range("opacity.base", opacity.base, 0.0f, 1.0f);
    if (opacity.driver == Driver::constant) return;
    c.append(validate(opacity.curve, 0.0f, 1.0f, c.path("opacity.curve")));
    if (uses_range(opacity.driver)) check_range(c, "opacity.range", opacity.range);
}

void check_light(Checker& c, const LightDesc& light) {
    if (light.mode == LightMode::none) return;
    c.each_non_negative("light.color", light.color);
    c.non_negative("light.intensity", light.intensity);
    const Attenuation& a = light.attenuation;
    c.non_negative("light.attenuation.constant", a.constant);
    c.non_negative("light.attenuation.linear", a.linear);
    c.non_negative("light.attenuation.quadratic", a.quadratic);
    if (a.constant == 0.0f && a.linear == 0.0f && a.quadratic == 0.0f) {
        c.fail("light.attenuation", "must not be all zero", "0, 0, 0");
    }
    if (light.mode == LightMode::emitter) c.finite("light.offset", light.offset);
    c.non_negative("light.specular", light.specular);
    if (c.finite("light.shininess", light.shininess) && !(light.shininess >= 1.0f && light.shininess <= 4096.0f)) {
        c.fail("light.shininess", "must be in [1, 4096]", format(light.shininess));
    }
    if (light.mode == LightMode::per_particle) {
        c.each_non_negative("light.color_max", light.color_max);
        if (light.random_intensity && c.finite("light.intensity_max", light.intensity_max) &&
            !(light.intensity_max >= light.intensity)) {
            c.fail("light.intensity_max", "must be >= intensity (" + format(light.intensity) + ")",
                   format(light.intensity_max));
        }
    }
    if ((light.mode == LightMode::per_particle || light.mode == LightMode::unique) && light.subsample > kMaxLights) {
        c.fail("light.subsample", "must be in [0, " + std::to_string(kMaxLights) + "] (0: every particle)",
               std::to_string(light.subsample));
    }
}

void check_mesh(Checker& c, const MeshDesc& mesh) {
    if (mesh.path.empty() && mesh.geometry == nullptr) {
        c.fail("mesh.path", "must name a mesh file (OBJ, PLY, glTF)", "\"\"");
    }
}

void check_flipbook(Checker& c, const FlipbookDesc& f) {
    bool tiles_ok = true;
    for (const auto& [field, count] :
         {std::pair{"texture.flipbook.columns", f.columns}, {"texture.flipbook.rows", f.rows}}) {
        if (count >= 1 && count <= kMaxFlipbookTiles) continue;
        c.fail(field, "must be in [1, " + std::to_string(kMaxFlipbookTiles) + "]", std::to_string(count));
        tiles_ok = false;
    }
    if (!tiles_ok) return;
    const std::uint32_t tiles = f.columns * f.rows;
    if (f.frame_count > tiles) {
        c.fail("texture.flipbook.frame_count", "must be at most columns x rows (" + std::to_string(tiles) + ")",
               std::to_string(f.frame_count));
    }
    const std::uint32_t frames = f.frame_count == 0 ? tiles : std::min(f.frame_count, tiles);
    if (f.start_frame >= frames) {
        c.fail("texture.flipbook.start_frame", "must be below the frames used (" + std::to_string(frames) + ")",
               std::to_string(f.start_frame));
    }
    if (f.mode == FlipbookMode::lifetime) c.positive("texture.flipbook.cycles", f.cycles);
    if (f.mode == FlipbookMode::fps) c.positive("texture.flipbook.fps", f.fps);
    if (f.mode == FlipbookMode::speed) check_range(c, "texture.flipbook.range", f.range);
}

void check_trail(Checker& c, const TrailDesc& trail) {
    if (trail.mode == TrailMode::none) return;
    if (trail.mode == TrailMode::trail) {
        if (trail.max_points < 2 || trail.max_points > kMaxTrailPoints) {
            c.fail("trail.max_points", "must be in [2, " + std::to_string(kMaxTrailPoints) + "]",
                   std::to_string(trail.max_points));
        }
        c.positive("trail.max_time", trail.max_time);
        c.non_negative("trail.min_distance", trail.min_distance);
    }
    c.positive("trail.width", trail.width);
    c.append(validate(trail.width_over_trail, 0.0f, kUnbounded, c.path("trail.width_over_trail")));
    c.append(validate(trail.width_over_lifetime, 0.0f, kUnbounded, c.path("trail.width_over_lifetime")));
    c.append(validate(trail.color_over_trail, c.path("trail.color_over_trail")));
    c.append(validate(trail.opacity_over_trail, 0.0f, 1.0f, c.path("trail.opacity_over_trail")));
    if (trail.mode == TrailMode::ribbon) c.non_negative("trail.ribbon_max_gap", trail.ribbon_max_gap);
}

}  // namespace

std::vector<Problem> validate(const RenderDesc& desc, const std::string& prefix) {
    Checker c(prefix);
    c.each_positive("size.scale", desc.size.scale);
    c.append(validate(desc.size.over_lifetime, 0.0f, kUnbounded, c.path("size.over_lifetime")));
    // Version 7: size per axis and by speed, the meshes' spin axis.
    c.append(validate(desc.size.over_lifetime_x, 0.0f, kUnbounded, c.path("size.over_lifetime_x")));
    c.append(validate(desc.size.over_lifetime_y, 0.0f, kUnbounded, c.path("size.over_lifetime_y")));
    c.append(validate(desc.size.over_lifetime_z, 0.0f, kUnbounded, c.path("size.over_lifetime_z")));
    c.append(validate(desc.size.by_speed, 0.0f, kUnbounded, c.path("size.by_speed")));
    if (!desc.size.by_speed.keys.empty()) check_range(c, "size.speed_range", desc.size.speed_range);
    if (!desc.orientation.random_spin_axis) c.non_zero("orientation.spin_axis", desc.orientation.spin_axis);
    if (desc.orientation.mode == Orientation::custom) c.non_zero("orientation.direction", desc.orientation.direction);
    if (desc.orientation.mode == Orientation::velocity) c.non_negative("orientation.stretch", desc.orientation.stretch);
    check_color(c, desc.color);
    check_opacity(c, desc.opacity);
    if (desc.shape == ParticleShape::quad && desc.texture.kind == TextureDesc::Kind::png && desc.texture.path.empty()) {
        c.fail("texture.path", "must name a PNG file", "\"\"");
    }
    check_flipbook(c, desc.texture.flipbook);  // whatever the shape, as the schema states it
    c.positive("soft.distance", desc.soft.distance);
    if (desc.shape == ParticleShape::mesh) check_mesh(c, desc.mesh);
    check_light(c, desc.light);
    check_trail(c, desc.trail);
    return c.take();
}

std::vector<Problem> validate(const ViewDesc& view, const std::string& prefix) {
    Checker c(prefix);
    const OrbitCamera& cam = view.camera;
    constexpr float half_pi = 0.5f * std::numbers::pi_v<float>;
    c.finite("camera.target", cam.target);
    c.positive("camera.distance", cam.distance);
    c.finite("camera.yaw", cam.yaw);
    if (c.finite("camera.pitch", cam.pitch) && !(std::abs(cam.pitch) < half_pi)) {
        c.fail("camera.pitch", "must be strictly inside (-pi/2, pi/2)", format(cam.pitch));
    }
    if (c.finite("camera.fov_y", cam.fov_y) && !(cam.fov_y > 0.0f && cam.fov_y < std::numbers::pi_v<float>)) {
        c.fail("camera.fov_y", "must be in (0, pi)", format(cam.fov_y));
    }
    c.positive("camera.near_plane", cam.near_plane);
    if (c.finite("camera.far_plane", cam.far_plane) && !(cam.far_plane > cam.near_plane)) {
        c.fail("camera.far_plane", "must be > near_plane (" + format(cam.near_plane) + ")", format(cam.far_plane));
    }
    c.each_in_range("background", view.background, 0.0f, 1.0f);
    c.finite("ground.height", view.ground.height);
    c.positive("ground.half_size", view.ground.half_size);
    c.each_in_range("ground.color", view.ground.color, 0.0f, 1.0f);
    c.in_range("ground.ambient", view.ground.ambient, 0.0f, 1.0f);
    const DebugDrawDesc& d = view.debug;
    c.positive("debug.grid_spacing", d.grid_spacing);
    c.positive("debug.grid_half_size", d.grid_half_size);
    if (std::isfinite(d.grid_spacing) && std::isfinite(d.grid_half_size) && d.grid_spacing > 0.0f &&
        d.grid_half_size / d.grid_spacing > 500.0f) {
        c.fail("debug.grid_half_size", "must be at most 500 grid_spacing (1000 lines)", format(d.grid_half_size));
    }
    c.positive("debug.axes_length", d.axes_length);
    c.positive("debug.plane_patch_half_size", d.plane_patch_half_size);
    c.positive("output.exposure", view.output.exposure);
    return c.take();
}

}  // namespace mote::render
