#pragma once
// The render settings a file stores (RenderDesc beside an emitter, ViewDesc
// with a scene), described field by field as fields.hpp does for the core's
// structs: the same visitors read and write them in JSON and binary.
// Camera angles are radians in code and degrees in files, as every angle.
// Included by fields.hpp (which defines Like); include that one.

#include <type_traits>

#include "mote/render/render_desc.hpp"
#include "mote/render/view_desc.hpp"

namespace mote::io::detail {

template <typename V, Like<render::DriverRange> T>
void describe(V& v, T& r) {
    v.field("from", r.from);
    v.field("to", r.to);
}

template <typename V, Like<render::OrientationDesc> T>
void describe(V& v, T& o) {
    v.field("mode", o.mode);
    v.field("direction", o.direction);
    v.field("stretch", o.stretch);
    if (v.since(7)) {  // version 7: spin
        v.field("spin_axis", o.spin_axis);
        v.field("random_spin_axis", o.random_spin_axis);
    }
}

template <typename V, Like<render::SizeDesc> T>
void describe(V& v, T& s) {
    v.field("scale", s.scale);
    v.field("by_collider", s.by_collider);
    v.field("over_lifetime", s.over_lifetime);
    if (v.since(7)) {  // version 7: per axis and by speed
        v.field("over_lifetime_x", s.over_lifetime_x);
        v.field("over_lifetime_y", s.over_lifetime_y);
        v.field("over_lifetime_z", s.over_lifetime_z);
        v.field("by_speed", s.by_speed);
        v.field("speed_range", s.speed_range);
    }
}

template <typename V, Like<render::ColorDesc> T>
void describe(V& v, T& c) {
    v.field("driver", c.driver);
    v.field("source", c.source);
    v.field("base", c.base);
    v.field("gradient", c.gradient);
    v.field("curve", c.curve);
    v.field("range", c.range);
}

template <typename V, Like<render::OpacityDesc> T>
void describe(V& v, T& o) {
    v.field("driver", o.driver);
    v.field("base", o.base);
    v.field("curve", o.curve);
    v.field("range", o.range);
    v.field("invert", o.invert);
}

template <typename V, Like<render::FlipbookDesc> T>
void describe(V& v, T& f) {
    v.field("columns", f.columns);
    v.field("rows", f.rows);
    v.field("frame_count", f.frame_count);
    v.field("mode", f.mode);
    v.field("cycles", f.cycles);
    v.field("fps", f.fps);
    v.field("range", f.range);
    v.field("start_frame", f.start_frame);
    v.field("blend", f.blend);
}

template <typename V, Like<render::TextureDesc> T>
void describe(V& v, T& t) {
    v.field("kind", t.kind);
    v.field("path", t.path);
    if (v.since(6)) v.field("flipbook", t.flipbook);  // version 6: flipbooks
}

template <typename V, Like<render::SoftParticlesDesc> T>
void describe(V& v, T& s) {
    v.field("enabled", s.enabled);
    v.field("distance", s.distance);
}

template <typename V, Like<render::Attenuation> T>
void describe(V& v, T& a) {
    v.field("constant", a.constant);
    v.field("linear", a.linear);
    v.field("quadratic", a.quadratic);
}

template <typename V, Like<render::MeshDesc> T>
void describe(V& v, T& m) {
    v.field("path", m.path);
    v.field("normals", m.normals);
    v.field("fit_to_unit", m.fit_to_unit);
}

// Version 6 replaced use_particle_color with color_source and max_lights
// (always a subsample) with subsample (0: every particle). JSON files are
// migrated (migrate.cpp); binary ones are read here by their version.
template <typename V, Like<render::LightDesc> T>
void describe(V& v, T& l) {
    v.field("mode", l.mode);
    v.field("color", l.color);
    if (!v.since(6)) {
        bool use_particle_color = l.color_source == render::LightColor::particle;
        v.field("use_particle_color", use_particle_color);
        if constexpr (!std::is_const_v<T>) {
            l.color_source = use_particle_color ? render::LightColor::particle : render::LightColor::fixed;
        }
    }
    v.field("intensity", l.intensity);
    v.field("attenuation", l.attenuation);
    v.field("offset", l.offset);
    if (!v.since(6)) {
        std::uint32_t max_lights = l.subsample;
        v.field("max_lights", max_lights);
        if constexpr (!std::is_const_v<T>) l.subsample = max_lights;
        return;
    }
    v.field("specular", l.specular);
    v.field("shininess", l.shininess);
    v.field("color_source", l.color_source);
    v.field("color_max", l.color_max);
    v.field("random_intensity", l.random_intensity);
    v.field("intensity_max", l.intensity_max);
    v.field("subsample", l.subsample);
}

template <typename V, Like<render::TrailDesc> T>
void describe(V& v, T& t) {
    v.field("mode", t.mode);
    v.field("max_points", t.max_points);
    v.field("max_time", t.max_time);
    v.field("min_distance", t.min_distance);
    v.field("world_space", t.world_space);
    v.field("width", t.width);
    v.field("width_over_trail", t.width_over_trail);
    v.field("width_over_lifetime", t.width_over_lifetime);
    v.field("color_over_trail", t.color_over_trail);
    v.field("opacity_over_trail", t.opacity_over_trail);
    v.field("inherit_color", t.inherit_color);
    v.field("draw_particles", t.draw_particles);
    v.field("ribbon_split", t.ribbon_split);
    v.field("ribbon_max_gap", t.ribbon_max_gap);
}

/// An emitter's look: "render" in emitter files and inline scene emitters.
template <typename V, Like<render::RenderDesc> T>
void describe(V& v, T& r) {
    v.field("visible", r.visible);
    v.field("shape", r.shape);
    v.field("orientation", r.orientation);
    v.field("size", r.size);
    v.field("color", r.color);
    v.field("opacity", r.opacity);
    v.field("texture", r.texture);
    v.field("blending", r.blending);
    v.field("light", r.light);
    if (v.since(6)) v.field("mesh", r.mesh);    // version 6: user meshes (the geometry: look_mesh_io.hpp)
    if (v.since(6)) v.field("soft", r.soft);    // version 6: soft particles
    if (v.since(6)) v.field("trail", r.trail);  // version 6: trails and ribbons
}

template <typename V, Like<render::OrbitCamera> T>
void describe(V& v, T& c) {
    v.field("target", c.target);
    v.field("distance", c.distance);
    v.angle("yaw", c.yaw);
    v.angle("pitch", c.pitch);
    v.angle("fov_y", c.fov_y);
    v.field("near_plane", c.near_plane);
    v.field("far_plane", c.far_plane);
}

template <typename V, Like<render::GroundDesc> T>
void describe(V& v, T& g) {
    v.field("visible", g.visible);
    v.field("height", g.height);
    v.field("half_size", g.half_size);
    v.field("color", g.color);
    v.field("ambient", g.ambient);
}

template <typename V, Like<render::DebugDrawDesc> T>
void describe(V& v, T& d) {
    v.field("colliders", d.colliders);
    v.field("boundary", d.boundary);
    v.field("spawn_shape", d.spawn_shape);
    v.field("bounds", d.bounds);
    v.field("ground_grid", d.ground_grid);
    v.field("axes", d.axes);
    v.field("grid_spacing", d.grid_spacing);
    v.field("grid_half_size", d.grid_half_size);
    v.field("axes_length", d.axes_length);
    v.field("plane_patch_half_size", d.plane_patch_half_size);
}

template <typename V, Like<render::OutputDesc> T>
void describe(V& v, T& o) {
    v.field("srgb", o.srgb);
    v.field("hdr", o.hdr);
    v.field("tone_map", o.tone_map);
    v.field("exposure", o.exposure);
}

/// A scene's "view".
template <typename V, Like<render::ViewDesc> T>
void describe(V& v, T& view) {
    v.field("camera", view.camera);
    v.field("background", view.background);
    v.field("ground", view.ground);
    v.field("debug", view.debug);
    if (v.since(6)) v.field("output", view.output);  // version 6: sRGB, HDR and tone maps
}

}  // namespace mote::io::detail
