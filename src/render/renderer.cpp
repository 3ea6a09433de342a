// One frame, in order, into the frame target: clear, the lit ground, the
// mesh particles, then the quads (which soft particles fade against the
// depth of what came before), each emitter's trails or ribbons after its
// particles, then debug lines on top; last the output pass writes it all to
// the host's framebuffer. The ground and the lines come before and after so
// that additive particles glow over the ground and debug geometry stays
// readable over the particles. Emitters out of view are culled.

#include "mote/render/renderer.hpp"

#include <algorithm>

#include <epoxy/gl.h>

#include "mote/render/culling.hpp"
#include "mote/render/debug_lines.hpp"
#include "mote/world.hpp"

#include "frame_target.hpp"
#include "frame_view.hpp"
#include "light_buffer.hpp"
#include "lights.hpp"
#include "mesh_cache.hpp"
#include "particle_pass.hpp"
#include "scene_passes.hpp"
#include "textures.hpp"
#include "trail_pass.hpp"

namespace mote::render {

EmitterDraw emitter_draw(const World& world, EmitterId id, const RenderDesc& look) {
    return {world.particles(id), &look, world.emitter_desc(id).get(), &world.stats(id)};
}

struct Renderer::Impl {
    FrameTarget target;
    ParticlePass particles;
    TrailPass trails;
    GroundPass ground;
    LinePass lines_pass;
    std::unique_ptr<TextureCache> textures;       // made once a context is known to work
    std::vector<EmitterBuffers> emitter_buffers;  // slot k serves emitters[k]
    LineList lines;
    LightList lights;
    LightBuffer light_buffer;
    MeshCache meshes;
    RenderStats stats;
    std::vector<std::string> warnings;
    std::vector<SceneCollider> world_colliders;
    std::vector<SceneVolume> volumes;
    const RenderDesc default_look{};
    int samples = 1;
    int max_samples = 1;
    bool culling = true;
    std::vector<std::uint8_t> drawn;  // per emitter this frame: visible, has particles and in view

    const RenderDesc& look_of(const EmitterDraw& e) const { return e.look ? *e.look : default_look; }
    void draw_particles(const FrameView& frame, std::span<const EmitterDraw> emitters, bool quads, bool outlines,
                        ParticlePass::Resources& resources);
    void cull(const FrameView& frame, std::span<const EmitterDraw> emitters);
    const RenderDesc hidden_look{};  // trail mode none: a hidden emitter's trails are dropped
};

std::unique_ptr<Renderer> Renderer::create(std::string* error) {
    std::string why;
    if (epoxy_gl_version() < 33) {
        why = "the current OpenGL context is older than 3.3";
    } else {
        auto impl = std::make_unique<Impl>();
        if (impl->target.create(why) && impl->particles.create(why) && impl->trails.create(why) &&
            impl->ground.create(why) && impl->lines_pass.create(why)) {
            impl->textures = std::make_unique<TextureCache>();
            GLint max_samples = 1;
            glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
            impl->max_samples = std::max(1, static_cast<int>(max_samples));
            impl->light_buffer.create();
            return std::unique_ptr<Renderer>(new Renderer(std::move(impl)));
        }
    }
    if (error) *error = why;
    return nullptr;
}

Renderer::Renderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Renderer::~Renderer() = default;

const RenderStats& Renderer::stats() const { return impl_->stats; }

void Renderer::set_world_colliders(std::span<const SceneCollider> colliders) {
    impl_->world_colliders.assign(colliders.begin(), colliders.end());
}
void Renderer::set_volumes(std::span<const SceneVolume> volumes) {
    impl_->volumes.assign(volumes.begin(), volumes.end());
}
std::span<const std::string> Renderer::warnings() const { return impl_->warnings; }
void Renderer::set_samples(int samples) { impl_->samples = std::clamp(samples, 1, impl_->max_samples); }
void Renderer::set_culling(bool on) { impl_->culling = on; }

void Renderer::Impl::cull(const FrameView& frame, std::span<const EmitterDraw> emitters) {
    drawn.assign(emitters.size(), 0);
    const Frustum frustum = Frustum::of(frame.view_proj);
    for (std::size_t k = 0; k < emitters.size(); ++k) {
        const EmitterDraw& e = emitters[k];
        const RenderDesc& look = look_of(e);
        if (!look.visible || e.particles.size() == 0) continue;
        // Trails reach past the particles' bounds by where they have been: not culled.
        if (culling && e.stats != nullptr && e.stats->alive > 0 && look.trail.mode == TrailMode::none) {
            const float reach = drawn_reach(look, e.emitter, e.stats->max_speed);
            if (!frustum.intersects(grown(e.stats->bounds, reach))) {
                ++stats.emitters_culled;
                continue;
            }
        }
        drawn[k] = 1;
    }
}

void Renderer::Impl::draw_particles(const FrameView& frame, std::span<const EmitterDraw> emitters, bool quads,
                                    bool debug_colliders, ParticlePass::Resources& resources) {
    for (std::size_t k = 0; k < emitters.size(); ++k) {
        const EmitterDraw& e = emitters[k];
        const RenderDesc& look = look_of(e);
        if (!drawn[k] || (look.shape == ParticleShape::quad) != quads) continue;
        const bool outlines =
            debug_colliders && e.emitter != nullptr && e.emitter->physics.collider.type == ColliderType::sphere;
        if (look.trail.mode == TrailMode::none || look.trail.draw_particles) {
            particles.draw(frame, e, look, emitter_buffers[k], outlines, resources);
            if (outlines) particles.draw_colliders(frame, e, emitter_buffers[k], stats);
        }
        trails.draw(frame, k, e, look, stats);
    }
}

void Renderer::draw(const ViewDesc& view, std::span<const EmitterDraw> emitters, int width, int height) {
    Impl& m = *impl_;
    const std::uint64_t growths = m.stats.buffer_growths;
    m.stats = {};
    m.stats.buffer_growths = growths;
    if (m.emitter_buffers.size() < emitters.size()) m.emitter_buffers.resize(emitters.size());
    m.trails.reserve(emitters.size());

    GLint host_framebuffer = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &host_framebuffer);
    const bool own_target = m.target.begin(width, height, m.samples, view.output, m.stats);
    if (!own_target) {
        // Drawn straight into the host's framebuffer: right, if not sRGB-encoded.
        glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(host_framebuffer));
        static const char* const why =
            "the renderer's frame target is incomplete on this OpenGL; drawing linear values";
        if (std::find(m.warnings.begin(), m.warnings.end(), why) == m.warnings.end()) m.warnings.emplace_back(why);
    }

    FrameView frame = FrameView::of(view.camera, width, height);
    frame.srgb_output = view.output.srgb;
    glViewport(0, 0, width, height);
    glClearColor(view.background.x, view.background.y, view.background.z, 1.0f);
    glClearDepth(1.0);
    glDepthMask(GL_TRUE);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);

    m.lights.clear();
    for (const EmitterDraw& e : emitters) {
        const RenderDesc& look = m.look_of(e);
        if (look.visible) gather_lights(m.lights, e, look);
    }
    m.stats.lights = m.lights.count();
    m.stats.lights_dropped = m.lights.dropped;
    m.light_buffer.upload(m.lights, frame.view_proj, width, height);
    if (view.ground.visible) m.ground.draw(frame, view.ground, m.light_buffer, m.stats);
    ParticlePass::Resources resources{*m.textures, m.meshes, m.light_buffer, m.stats, m.warnings};

    m.cull(frame, emitters);
    const DebugDrawDesc& debug = view.debug;
    m.draw_particles(frame, emitters, false, debug.colliders, resources);
    bool soft = false;
    for (std::size_t k = 0; k < emitters.size(); ++k) {
        const RenderDesc& look = m.look_of(emitters[k]);
        soft = soft || (m.drawn[k] && look.shape == ParticleShape::quad && look.soft.enabled);
    }
    if (soft && own_target) m.target.copy_depth(m.stats);
    m.particles.set_scene_depth(soft && own_target ? m.target.depth_texture() : 0);
    m.draw_particles(frame, emitters, true, debug.colliders, resources);
    // A hidden emitter's trails are forgotten; one without particles has none to draw.
    for (std::size_t k = 0; k < emitters.size(); ++k) {
        if (m.drawn[k]) continue;
        const RenderDesc& look = m.look_of(emitters[k]);
        m.trails.draw(frame, k, emitters[k], look.visible ? look : m.hidden_look, m.stats);
    }

    m.lines.clear();
    add_view_guides(m.lines, debug, view.ground.height);
    for (const EmitterDraw& e : emitters) {
        const Transform& t = e.particles.transform;
        if (e.emitter != nullptr && debug.boundary) {
            add_boundary(m.lines, e.emitter->physics.boundary, space_to_world(e.particles.space, t),
                         debug.plane_patch_half_size);
        }
        if (e.emitter != nullptr && debug.spawn_shape) add_spawn_shape(m.lines, e.emitter->instantiation.shape, t);
        if (e.stats != nullptr && debug.bounds && e.stats->alive > 0)
            add_aabb(m.lines, e.stats->bounds, debug_colors::bounds);
    }
    if (debug.boundary) {
        for (const SceneCollider& c : m.world_colliders) {
            add_world_collider(m.lines, c.collider, c.transform, debug.plane_patch_half_size);
        }
        for (const SceneVolume& v : m.volumes) add_volume(m.lines, v);
    }
    m.meshes.end_frame();
    m.stats.line_segments = static_cast<std::uint32_t>(m.lines.segments());
    m.lines_pass.draw(frame, m.lines, m.stats);

    glDisable(GL_DEPTH_TEST);
    if (own_target) m.target.finish(static_cast<GLuint>(host_framebuffer), view.output, m.stats);
    glUseProgram(0);
    // Every frame starts from the same texture bindings as the first, so a
    // driver that compiles shader variants by the bound textures (llvmpipe)
    // compiles them all on the first frame.
    for (GLint unit : {0, 1, kLightTextureUnit, kLightTilesTextureUnit, kLightIndexTextureUnit}) {
        glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(unit));
        glBindTexture(GL_TEXTURE_2D, 0);
        glBindTexture(GL_TEXTURE_BUFFER, 0);
    }
    glActiveTexture(GL_TEXTURE0);
}

}  // namespace mote::render
