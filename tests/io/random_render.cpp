#include "random_render.hpp"

#include "mote/io/angles.hpp"

namespace mote::io::testing {
namespace {

template <typename E>
E pick(Random& r, std::uint32_t count) {
    return static_cast<E>(r.below(count));
}

vec3 any_vec3(Random& r) { return {r.any_float(), r.any_float(), r.any_float()}; }

render::Curve any_curve(Random& r) {
    render::Curve c;
    const std::uint32_t n = r.below(21);
    for (std::uint32_t k = 0; k < n; ++k) c.keys.push_back({r.any_float(), r.any_float()});
    return c;
}

render::Gradient any_gradient(Random& r) {
    render::Gradient g;
    const std::uint32_t n = r.below(21);
    for (std::uint32_t k = 0; k < n; ++k) g.keys.push_back({r.any_float(), any_vec3(r)});
    return g;
}

render::DriverRange any_range(Random& r) { return {r.any_float(), r.any_float()}; }

float any_angle(Random& r, float range) { return radians_from_degrees(r.degrees(range)); }

}  // namespace

render::RenderDesc any_look(Random& r) {
    render::RenderDesc d;
    d.visible = r.coin();
    d.shape = pick<render::ParticleShape>(r, 3);
    d.orientation.mode = pick<render::Orientation>(r, 4);
    d.orientation.direction = any_vec3(r);
    d.orientation.stretch = r.any_float();
    d.size.scale = any_vec3(r);
    d.size.by_collider = r.coin();
    d.size.over_lifetime = any_curve(r);
    d.color.driver = pick<render::Driver>(r, 4);
    d.color.source = pick<render::ColorSource>(r, 2);
    d.color.base = any_vec3(r);
    d.color.gradient = any_gradient(r);
    d.color.curve = any_curve(r);
    d.color.range = any_range(r);
    d.opacity.driver = pick<render::Driver>(r, 4);
    d.opacity.base = r.any_float();
    d.opacity.curve = any_curve(r);
    d.opacity.range = any_range(r);
    d.opacity.invert = r.coin();
    d.texture.kind = pick<render::TextureDesc::Kind>(r, 2);
    d.texture.path = r.coin() ? std::string() : "textures/spark " + std::to_string(r.below(1000)) + " \xc3\xa9.png";
    d.blending = pick<render::Blending>(r, 2);
    d.light.mode = pick<render::LightMode>(r, 4);
    d.light.color = any_vec3(r);
    d.light.intensity = r.any_float();
    d.light.attenuation = {r.any_float(), r.any_float(), r.any_float()};
    d.light.offset = any_vec3(r);
    d.light.specular = r.any_float();
    d.light.shininess = r.any_float();
    d.light.color_source = pick<render::LightColor>(r, 3);
    d.light.color_max = any_vec3(r);
    d.light.random_intensity = r.coin();
    d.light.intensity_max = r.any_float();
    d.light.subsample = static_cast<std::uint32_t>(r.any_u64());
    // Shapes other than mesh: a mesh look names a file its reader opens.
    d.mesh.path = "meshes/crate " + std::to_string(r.below(1000)) + ".obj";
    d.mesh.normals = pick<render::MeshNormals>(r, 3);
    d.mesh.fit_to_unit = r.coin();
    render::FlipbookDesc& f = d.texture.flipbook;
    f.columns = static_cast<std::uint32_t>(r.any_u64());
    f.rows = static_cast<std::uint32_t>(r.any_u64());
    f.frame_count = static_cast<std::uint32_t>(r.any_u64());
    f.mode = pick<render::FlipbookMode>(r, 4);
    f.cycles = r.any_float();
    f.fps = r.any_float();
    f.range = any_range(r);
    f.start_frame = static_cast<std::uint32_t>(r.any_u64());
    f.blend = r.coin();
    d.soft.enabled = r.coin();
    d.soft.distance = r.any_float();
    d.trail.mode = pick<render::TrailMode>(r, 3);
    d.trail.max_points = static_cast<std::uint32_t>(r.any_u64());
    d.trail.max_time = r.any_float();
    d.trail.min_distance = r.any_float();
    d.trail.world_space = r.coin();
    d.trail.width = r.any_float();
    d.trail.width_over_trail = any_curve(r);
    d.trail.width_over_lifetime = any_curve(r);
    d.trail.color_over_trail = any_gradient(r);
    d.trail.opacity_over_trail = any_curve(r);
    d.trail.inherit_color = r.coin();
    d.trail.draw_particles = r.coin();
    d.trail.ribbon_split = static_cast<std::uint32_t>(r.any_u64());
    d.trail.ribbon_max_gap = r.any_float();
    return d;
}

render::ViewDesc any_view(Random& r) {
    render::ViewDesc v;
    v.camera.target = any_vec3(r);
    v.camera.distance = r.any_float();
    v.camera.yaw = any_angle(r, 720.0f);
    v.camera.pitch = any_angle(r, 89.0f);
    v.camera.fov_y = any_angle(r, 179.0f);
    v.camera.near_plane = r.any_float();
    v.camera.far_plane = r.any_float();
    v.background = any_vec3(r);
    v.ground.visible = r.coin();
    v.ground.height = r.any_float();
    v.ground.half_size = r.any_float();
    v.ground.color = any_vec3(r);
    v.ground.ambient = r.any_float();
    v.debug.colliders = r.coin();
    v.debug.boundary = r.coin();
    v.debug.spawn_shape = r.coin();
    v.debug.bounds = r.coin();
    v.debug.ground_grid = r.coin();
    v.debug.axes = r.coin();
    v.debug.grid_spacing = r.any_float();
    v.debug.grid_half_size = r.any_float();
    v.debug.axes_length = r.any_float();
    v.debug.plane_patch_half_size = r.any_float();
    v.output.srgb = r.coin();
    v.output.hdr = r.coin();
    v.output.tone_map = pick<render::ToneMap>(r, 3);
    v.output.exposure = r.any_float();
    return v;
}

}  // namespace mote::io::testing
