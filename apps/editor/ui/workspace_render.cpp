// The Render tab: every field of render::RenderDesc, the instance's look.
// Colour gradients and curves, opacity and size over lifetime and the trail's
// curves are edited in place with the curve editor; a trail is previewed. An instance without a look draws
// RenderDesc{}; its first edit gives it one.

#include <algorithm>
#include <string>

#include <imgui.h>

#include "mote/io/render_mesh_file.hpp"
#include "mote/render/particle_look.hpp"

#include "field_widgets.hpp"
#include "look_previews.hpp"
#include "trail_preview.hpp"
#include "windows.hpp"

namespace mote::editor::ui {
namespace {

constexpr std::initializer_list<const char*> kDrivers = {"constant", "lifetime", "distance", "speed"};

void driver_range(Form& f, const std::string& path, render::Driver driver, render::DriverRange& range) {
    if (driver != render::Driver::distance && driver != render::Driver::speed) return;
    const char* unit = driver == render::Driver::distance ? "m" : "m/s";
    f.drag("Range from", path + ".from", range.from, {unit, "finite", "gives t = 0"}, 0.02f);
    f.drag("Range to", path + ".to", range.to, {unit, "finite, != from", "gives t = 1"}, 0.02f);
}

void shape_and_orientation(Form& f, render::RenderDesc& r) {
    section("Shape");
    f.checkbox("Visible", "render.visible", r.visible, {"", "", "off draws nothing (debug geometry still draws)"});
    f.combo("Shape", "render.shape", r.shape, {"quad", "cube", "sphere", "mesh"},
            {"", "", "quad: a textured sprite; cube, sphere: instanced meshes; mesh: a mesh file of your own"});
    f.combo("Orientation", "render.orientation.mode", r.orientation.mode,
            {"billboard", "emitter", "custom", "velocity"},
            {"", "",
             "billboard faces the camera; emitter: its axes; custom: +z to a direction; velocity: stretched along it"});
    if (r.orientation.mode == render::Orientation::custom) {
        f.drag("Direction", "render.orientation.direction", r.orientation.direction,
               {"", "non-zero, world space", "where +z points"}, 0.01f);
    }
    if (r.orientation.mode == render::Orientation::velocity) {
        f.drag("Stretch", "render.orientation.stretch", r.orientation.stretch,
               {"s", ">= 0", "extra length along the velocity per unit of speed"}, 0.002f, 0.0f, 10.0f);
    }
    // Meshes turn by the particles' rotation (the Spawning tab's) about an
    // axis; quads always turn in their plane, and stretched ones not at all.
    if (r.shape != render::ParticleShape::quad && r.orientation.mode != render::Orientation::velocity) {
        f.checkbox("Random spin axis", "render.orientation.random_spin_axis", r.orientation.random_spin_axis,
                   {"", "", "each particle spins about an axis of its own, from its spawn id (tumbling leaves)"});
        if (!r.orientation.random_spin_axis) {
            f.drag("Spin axis", "render.orientation.spin_axis", r.orientation.spin_axis,
                   {"", "non-zero, the particle's own frame", "what meshes spin about by their rotation angle"}, 0.01f);
        }
    }
}

void size(Form& f, render::SizeDesc& s) {
    section("Size");
    f.drag("Scale", "render.size.scale", s.scale, {"m", "each > 0", "full size along x, y, z (quads use x and y)"},
           0.005f, 0.0f, 100.0f);
    f.checkbox("By collider", "render.size.by_collider", s.by_collider,
               {"", "", "times the collider's diameter, so drawn spheres match simulated ones"});
    f.curve("Size over lifetime", "render.size.over_lifetime", s.over_lifetime,
            {"multiplier", ">= 0", "over age / lifetime; empty: 1"}, 0.0f, 2.0f);
    const FieldInfo axis{"multiplier", ">= 0, at most 16 keys", "of that axis, times the curve above; empty: 1"};
    f.curve("Size over lifetime x", "render.size.over_lifetime_x", s.over_lifetime_x, axis, 0.0f, 2.0f);
    f.curve("Size over lifetime y", "render.size.over_lifetime_y", s.over_lifetime_y, axis, 0.0f, 2.0f);
    f.curve("Size over lifetime z", "render.size.over_lifetime_z", s.over_lifetime_z, axis, 0.0f, 2.0f);
    f.curve("Size by speed", "render.size.by_speed", s.by_speed,
            {"multiplier", ">= 0, at most 16 keys", "over the speed mapped through the range below; empty: 1"}, 0.0f,
            2.0f);
    if (!s.by_speed.keys.empty()) driver_range(f, "render.size.speed_range", render::Driver::speed, s.speed_range);
}

void color(Form& f, render::ColorDesc& c) {
    section("Colour");
    f.combo("Colour driver", "render.color.driver", c.driver, kDrivers, {"", "", "the parameter t the colour follows"});
    const bool driven = c.driver != render::Driver::constant;
    if (driven) {
        f.combo("Source", "render.color.source", c.source, {"gradient", "curve"},
                {"", "", "gradient: its colour at t; curve: the base colour times the curve at t"});
    }
    if (!driven || c.source == render::ColorSource::curve) {
        f.hdr_color("Base colour", "render.color.base", c.base,
                    {"linear RGB x intensity", "each >= 0", "past 1 glows with additive blending and HDR output"});
    }
    if (driven && c.source == render::ColorSource::gradient) {
        f.gradient("Gradient", "render.color.gradient", c.gradient, {"linear RGB over t", "at most 16 keys"});
    }
    if (driven && c.source == render::ColorSource::curve) {
        f.curve("Colour curve", "render.color.curve", c.curve, {"multiplier", ">= 0", "over t"}, 0.0f, 2.0f);
    }
    driver_range(f, "render.color.range", c.driver, c.range);
}

void opacity(Form& f, render::OpacityDesc& o) {
    section("Opacity");
    f.combo("Opacity driver", "render.opacity.driver", o.driver, kDrivers, {"", "", "the parameter t opacity follows"});
    f.slider("Base opacity", "render.opacity.base", o.base, {"", "0 .. 1"}, 0.0f, 1.0f);
    if (o.driver != render::Driver::constant) {
        f.curve("Opacity curve", "render.opacity.curve", o.curve, {"multiplier", "0 .. 1", "over t"}, 0.0f, 1.0f);
        driver_range(f, "render.opacity.range", o.driver, o.range);
        f.checkbox("Invert", "render.opacity.invert", o.invert, {"", "", "1 - base * curve: fade in instead of out"});
    }
}

// The mesh file's geometry, read when its path is edited (the edit then
// carries it); a look read without it says so.
void load_mesh(Form& f, Editor& editor, render::MeshDesc& m) {
    static std::string failed_path, failed_why;
    if (f.key() == "render.mesh.path" && !m.path.empty() && m.path != failed_path) {
        io::ResolvedRenderMesh found = io::load_render_mesh(editor.mesh_file_path(m.path));
        m.geometry = std::move(found.mesh);
        failed_path = m.geometry == nullptr ? m.path : std::string();
        failed_why = found.error;
    }
    if (m.geometry != nullptr) return;
    if (!m.path.empty() && m.path == failed_path) {
        hint(("Cannot read the mesh: " + failed_why).c_str());
    } else if (!m.path.empty()) {
        hint("The mesh is not loaded (cubes are drawn): edit its path to read it.");
    }
}

void mesh(Form& f, Editor& editor, render::RenderDesc& r) {
    if (r.shape != render::ParticleShape::mesh) return;
    section("Mesh");
    f.text("Mesh file", "render.mesh.path", r.mesh.path,
           {"path", "non-empty", "OBJ, PLY or glTF, relative to the file that names it (the scene's folder here)"});
    f.combo("Normals", "render.mesh.normals", r.mesh.normals, {"file", "smooth", "flat"},
            {"", "", "file: the file's own (smooth where it has none); smooth: averaged per vertex; flat: per face"});
    f.checkbox("Fit to unit", "render.mesh.fit_to_unit", r.mesh.fit_to_unit,
               {"", "", "scale the mesh so its longest side is 1 before Size: a 2 m and a 2 cm file draw alike"});
    load_mesh(f, editor, r.mesh);
}

void texture_and_blending(Form& f, render::RenderDesc& r) {
    section("Texture and blending");
    if (r.shape == render::ParticleShape::quad) {
        f.combo("Texture", "render.texture.kind", r.texture.kind, {"soft round", "png"},
                {"", "", "quads only: a procedural soft disc or an image"});
        if (r.texture.kind == render::TextureDesc::Kind::png) {
            f.text("PNG file", "render.texture.path", r.texture.path,
                   {"path", "non-empty", "relative to the scene file or the working folder"});
        }
    }
    if (r.shape == render::ParticleShape::quad) {
        f.checkbox("Soft particles", "render.soft.enabled", r.soft.enabled,
                   {"", "", "fade where the quad meets the ground or mesh particles behind it"});
        if (r.soft.enabled) {
            f.drag("Fade distance", "render.soft.distance", r.soft.distance,
                   {"m", "> 0", "the depth gap over which it fades in"}, 0.005f, 0.001f, 100.0f);
        }
    }
    f.combo("Blending", "render.blending", r.blending, {"additive", "alpha"},
            {"", "", "additive: colours add up (fire, sparks); alpha: over, sorted back to front"});
}

void flipbook(Context& c, InstanceUid uid, Form& f, render::RenderDesc& r) {
    if (r.shape != render::ParticleShape::quad) return;
    section("Flipbook");
    render::FlipbookDesc& b = r.texture.flipbook;
    f.drag("Columns", "render.texture.flipbook.columns", b.columns, {"frames", "1 .. 64", "frames across the texture"},
           0.1f, 1, render::kMaxFlipbookTiles);
    f.drag("Rows", "render.texture.flipbook.rows", b.rows, {"frames", "1 .. 64", "frames down; 1 x 1: no flipbook"},
           0.1f, 1, render::kMaxFlipbookTiles);
    if (b.columns * b.rows <= 1) return;
    f.drag("Frames used", "render.texture.flipbook.frame_count", b.frame_count,
           {"frames", "0 .. columns x rows", "from the first, left to right, top to bottom; 0: all"}, 0.1f, 0,
           b.columns * b.rows);
    f.combo("Frame by", "render.texture.flipbook.mode", b.mode, {"lifetime", "speed", "random", "fps"},
            {"", "", "lifetime: over the life; speed: through the range; random: one per particle; fps: per second"});
    if (b.mode == render::FlipbookMode::lifetime) {
        f.drag("Cycles", "render.texture.flipbook.cycles", b.cycles, {"", "> 0", "times the frames play over a life"},
               0.01f, 0.01f, 1000.0f);
    }
    if (b.mode == render::FlipbookMode::fps) {
        f.drag("Frames per second", "render.texture.flipbook.fps", b.fps, {"1/s", "> 0"}, 0.1f, 0.01f, 1000.0f);
    }
    if (b.mode == render::FlipbookMode::speed) {
        f.drag("Speed of the first", "render.texture.flipbook.range.from", b.range.from, {"m/s", "finite, != to"},
               0.02f);
        f.drag("Speed of the last", "render.texture.flipbook.range.to", b.range.to, {"m/s", "finite, != from"}, 0.02f);
    }
    f.drag("Start frame", "render.texture.flipbook.start_frame", b.start_frame,
           {"frame", "below the frames used", "added to the picked frame, wrapping"}, 0.1f, 0,
           std::max(render::flipbook_frames(b), 1u) - 1);
    if (b.mode != render::FlipbookMode::random) {
        f.checkbox("Blend frames", "render.texture.flipbook.blend", b.blend,
                   {"", "", "cross-fade each frame into the next"});
    }
    if (c.previews == nullptr) return;
    const SceneEmitter* instance = c.editor.document().instance(uid);
    const Lifetime* lifetime = instance && instance->emitter ? &instance->emitter->instantiation.lifetime : nullptr;
    const float life = lifetime == nullptr || lifetime->mode == Lifetime::Mode::infinite ? 0.0f
                       : lifetime->mode == Lifetime::Mode::fixed                         ? lifetime->value
                                                                 : 0.5f * (lifetime->min + lifetime->max);
    c.previews->flipbook(r, static_cast<float>(ImGui::GetTime()), life);
}

void light_colour(Form& f, render::LightDesc& l) {
    const bool per_particle = l.mode == render::LightMode::per_particle;
    if (per_particle) {
        f.combo(
            "Colour from", "render.light.color_source", l.color_source, {"fixed", "particle", "random"},
            {"", "", "fixed: the light colour; particle: its particle's colour; random: per particle in an interval"});
    }
    const bool random = per_particle && l.color_source == render::LightColor::random;
    if (!per_particle || l.color_source != render::LightColor::particle) {
        f.hdr_color(random ? "Colour low" : "Light colour", "render.light.color", l.color,
                    {"linear RGB x intensity", "each >= 0", random ? "one end of the interval" : ""});
    }
    if (random) {
        f.hdr_color("Colour high", "render.light.color_max", l.color_max,
                    {"linear RGB x intensity", "each >= 0", "the other end; each particle keeps its colour for life"});
    }
    f.drag(per_particle && l.random_intensity ? "Intensity low" : "Intensity", "render.light.intensity", l.intensity,
           {"", ">= 0", "scales the colour; with a subsample the total is kept whatever the count"}, 0.0005f, 0.0f,
           1000.0f, "%.4f");
    if (per_particle) {
        f.checkbox("Random intensity", "render.light.random_intensity", l.random_intensity,
                   {"", "", "each particle's intensity in [intensity, intensity max], fixed for its life"});
        if (l.random_intensity) {
            f.drag("Intensity high", "render.light.intensity_max", l.intensity_max, {"", ">= intensity"}, 0.0005f, 0.0f,
                   1000.0f, "%.4f");
        }
    }
}

void light(Form& f, render::LightDesc& l) {
    section("Light");
    f.combo("Light", "render.light.mode", l.mode, {"none", "emitter", "per particle", "unique"},
            {"", "",
             "lights the ground and lit meshes; unique: every particle a light of one colour; per particle: each its "
             "own; at most 4096 lights a frame for all emitters"});
    if (l.mode == render::LightMode::none) return;
    light_colour(f, l);
    f.drag("Attenuation constant", "render.light.attenuation.constant", l.attenuation.constant,
           {"", ">= 0", "intensity / (c + l d + q d^2); not all three 0"}, 0.01f, 0.0f, 100.0f);
    f.drag("Attenuation linear", "render.light.attenuation.linear", l.attenuation.linear, {"1/m", ">= 0"}, 0.01f, 0.0f,
           100.0f);
    f.drag("Attenuation quadratic", "render.light.attenuation.quadratic", l.attenuation.quadratic, {"1/m^2", ">= 0"},
           0.01f, 0.0f, 100.0f);
    f.drag("Specular", "render.light.specular", l.specular,
           {"", ">= 0", "Blinn-Phong highlight on the ground and lit meshes; 0: diffuse only"}, 0.01f, 0.0f, 100.0f);
    if (l.specular > 0.0f) {
        f.drag("Shininess", "render.light.shininess", l.shininess, {"exponent", "1 .. 4096", "larger: tighter"}, 0.5f,
               1.0f, 4096.0f);
    }
    if (l.mode == render::LightMode::emitter) {
        f.drag("Offset", "render.light.offset", l.offset, {"m", "finite", "from the emitter, in its frame"}, 0.01f);
    }
    if (l.mode == render::LightMode::per_particle || l.mode == render::LightMode::unique) {
        f.drag("Subsample", "render.light.subsample", l.subsample,
               {"lights", "0 .. 4096", "0: every particle; n: n evenly picked, scaled so the total stays"}, 0.2f, 0,
               render::kMaxLights);
    }
}

void trail(Form& f, render::RenderDesc& r) {
    render::TrailDesc& t = r.trail;
    section("Trails and ribbons");
    f.combo("Trail", "render.trail.mode", t.mode, {"none", "trail", "ribbon"},
            {"", "", "trail: a strip behind each particle; ribbon: one through the particles in spawn order"});
    if (t.mode == render::TrailMode::none) return;
    trail_preview("##trail_preview", r);
    if (t.mode == render::TrailMode::trail) {
        f.drag("Max points", "render.trail.max_points", t.max_points,
               {"points", "2 .. 256", "kept per trail, the particle's own position included"}, 0.2f, 2,
               render::kMaxTrailPoints);
        f.drag("Max time", "render.trail.max_time", t.max_time,
               {"s", "> 0", "how long a point is kept: the trail's length in time"}, 0.005f, 0.001f, 100.0f);
        f.drag("Min distance", "render.trail.min_distance", t.min_distance,
               {"m", ">= 0", "a new point once the particle moved this far from the last"}, 0.001f, 0.0f, 100.0f);
        f.checkbox("World space", "render.trail.world_space", t.world_space,
                   {"", "", "points stay in the world, so a moving emitter leaves them behind"});
    }
    f.drag("Width", "render.trail.width", t.width, {"m", "> 0", "full width at the head"}, 0.001f, 0.0f, 100.0f);
    f.curve("Width over trail", "render.trail.width_over_trail", t.width_over_trail,
            {"multiplier", ">= 0", "over u: 0 at the head, 1 at the tail; empty: 1"}, 0.0f, 2.0f);
    f.curve("Width over lifetime", "render.trail.width_over_lifetime", t.width_over_lifetime,
            {"multiplier", ">= 0", "over the particle's age / lifetime; empty: 1"}, 0.0f, 2.0f);
    f.gradient("Colour over trail", "render.trail.color_over_trail", t.color_over_trail,
               {"linear RGB over u", "at most 16 keys", "empty: white"});
    f.curve("Opacity over trail", "render.trail.opacity_over_trail", t.opacity_over_trail,
            {"multiplier", "0 .. 1", "over u; empty: 1"}, 0.0f, 1.0f);
    f.checkbox("Inherit colour", "render.trail.inherit_color", t.inherit_color,
               {"", "", "times the particle's colour and opacity"});
    f.checkbox("Draw particles", "render.trail.draw_particles", t.draw_particles,
               {"", "", "also draw the particles themselves"});
    if (t.mode == render::TrailMode::ribbon) {
        f.drag("Split every", "render.trail.ribbon_split", t.ribbon_split,
               {"particles", ">= 0", "particles per ribbon by spawn id; 0: one ribbon"}, 0.2f, 0, 1000000);
        f.drag("Max gap", "render.trail.ribbon_max_gap", t.ribbon_max_gap,
               {"m", ">= 0", "break the ribbon where neighbours are farther apart; 0: never"}, 0.01f, 0.0f, 1000.0f);
    }
}

}  // namespace

void workspace_render(Context& c, InstanceUid uid) {
    Editor& editor = c.editor;
    const std::shared_ptr<render::RenderDesc> look = editor.document().look(uid);
    render::RenderDesc draft = look ? *look : render::RenderDesc{};
    Form form(editor.problems(uid));
    if (!look) hint("No look of its own yet: it draws the defaults. Any edit gives it one.");
    shape_and_orientation(form, draft);
    size(form, draft.size);
    color(form, draft.color);
    opacity(form, draft.opacity);
    mesh(form, editor, draft);
    texture_and_blending(form, draft);
    flipbook(c, uid, form, draft);
    light(form, draft.light);
    trail(form, draft);
    apply(editor, form, [&](const std::string& key) { editor.edit_look(uid, draft, key); });
    other_problems(form, {"render"});
}

}  // namespace mote::editor::ui
