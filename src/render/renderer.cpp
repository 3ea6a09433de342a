// One frame, in order: clear, the lit ground, every emitter's particles (one
// upload and one instanced draw each), then debug lines on top. The ground
// and the lines come before and after so that additive particles glow over
// the ground and debug geometry stays readable over the particles.

#include "mote/render/renderer.hpp"

#include <epoxy/gl.h>

#include "mote/render/debug_lines.hpp"
#include "mote/world.hpp"

#include "frame_view.hpp"
#include "light_buffer.hpp"
#include "lights.hpp"
#include "mesh_cache.hpp"
#include "particle_pass.hpp"
#include "scene_passes.hpp"
#include "textures.hpp"

namespace mote::render {

EmitterDraw emitter_draw(const World& world, EmitterId id, const RenderDesc& look) {
    return {world.particles(id), &look, world.emitter_desc(id).get(), &world.stats(id)};
}

struct Renderer::Impl {
    ParticlePass particles;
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
};

std::unique_ptr<Renderer> Renderer::create(std::string* error) {
    std::string why;
    if (epoxy_gl_version() < 33) {
        why = "the current OpenGL context is older than 3.3";
    } else {
        auto impl = std::make_unique<Impl>();
        if (impl->particles.create(why) && impl->ground.create(why) && impl->lines_pass.create(why)) {
            impl->textures = std::make_unique<TextureCache>();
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

void Renderer::draw(const ViewDesc& view, std::span<const EmitterDraw> emitters, int width, int height) {
    Impl& m = *impl_;
    const std::uint64_t growths = m.stats.buffer_growths;
    m.stats = {};
    m.stats.buffer_growths = growths;
    if (m.emitter_buffers.size() < emitters.size()) m.emitter_buffers.resize(emitters.size());

    const FrameView frame = FrameView::of(view.camera, width, height);
    glViewport(0, 0, width, height);
    glClearColor(view.background.x, view.background.y, view.background.z, 1.0f);
    glClearDepth(1.0);
    glDepthMask(GL_TRUE);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);

    m.lights.clear();
    for (const EmitterDraw& e : emitters) {
        const RenderDesc& look = e.look ? *e.look : m.default_look;
        if (look.visible) gather_lights(m.lights, e, look);
    }
    m.stats.lights = m.lights.count();
    m.stats.lights_dropped = m.lights.dropped;
    m.light_buffer.upload(m.lights, frame.view_proj, width, height);
    if (view.ground.visible) m.ground.draw(frame, view.ground, m.light_buffer, m.stats);
    ParticlePass::Resources resources{*m.textures, m.meshes, m.light_buffer, m.stats, m.warnings};

    const DebugDrawDesc& debug = view.debug;
    for (std::size_t k = 0; k < emitters.size(); ++k) {
        const EmitterDraw& e = emitters[k];
        const RenderDesc& look = e.look ? *e.look : m.default_look;
        const bool colliders =
            debug.colliders && e.emitter != nullptr && e.emitter->physics.collider.type == ColliderType::sphere;
        if (look.visible) {
            m.particles.draw(frame, e, look, m.emitter_buffers[k], colliders, resources);
        }
        if (colliders && look.visible) m.particles.draw_colliders(frame, e, m.emitter_buffers[k], m.stats);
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
    glUseProgram(0);
    // Every frame starts from the same texture bindings as the first, so a
    // driver that compiles shader variants by the bound textures (llvmpipe)
    // compiles them all on the first frame.
    for (GLint unit : {0, kLightTextureUnit, kLightTilesTextureUnit, kLightIndexTextureUnit}) {
        glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(unit));
        glBindTexture(GL_TEXTURE_2D, 0);
        glBindTexture(GL_TEXTURE_BUFFER, 0);
    }
    glActiveTexture(GL_TEXTURE0);
}

}  // namespace mote::render
