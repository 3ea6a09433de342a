#pragma once
/// The OpenGL 3.3 renderer: particles instanced straight from the
/// simulation's columns, the ground plane their lights fall on, and debug
/// geometry. It draws into whatever framebuffer is bound (the editor's window)
/// or, through HeadlessRenderer, into an offscreen one read back as an Image.
///
/// Per frame and emitter it makes one upload (a mapped, invalidated buffer
/// that the columns are copied into) and one instanced draw call, and one
/// more of each for an emitter with trails or ribbons; GPU buffers
/// and CPU scratch grow geometrically and are kept, so a steady scene
/// allocates nothing per frame.

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "mote/emitter_desc.hpp"
#include "mote/particles.hpp"
#include "mote/render/context.hpp"
#include "mote/render/image.hpp"
#include "mote/render/render_desc.hpp"
#include "mote/render/view_desc.hpp"
#include "mote/scene.hpp"
#include "mote/stats.hpp"

namespace mote {
class World;
struct EmitterId;
}  // namespace mote

namespace mote::render {

/// One emitter to draw this frame. The pointers are not owned and need only
/// live through the draw call.
struct EmitterDraw {
    ParticleView particles;
    const RenderDesc* look = nullptr;      ///< null draws RenderDesc{}
    const EmitterDesc* emitter = nullptr;  ///< for its boundary and spawn shape; null draws neither
    const EmitterStats* stats = nullptr;   ///< for its bounds; null draws none
};

/// The draw of instance `id` of `world`, looking like `look`.
EmitterDraw emitter_draw(const World& world, EmitterId id, const RenderDesc& look);

/// What the last frame cost, for tests and the editor's status bar.
struct RenderStats {
    std::uint32_t draw_calls = 0;       ///< every glDraw* call of the frame
    std::uint32_t particle_draws = 0;   ///< instanced particle draw calls (one per visible emitter)
    std::uint32_t instances = 0;        ///< particles drawn
    std::uint32_t uploads = 0;          ///< particle buffer uploads (one per visible emitter)
    std::uint32_t lights = 0;           ///< particle lights on the ground and lit meshes
    std::uint32_t lights_dropped = 0;   ///< lights over kMaxLights not drawn
    std::uint32_t line_segments = 0;    ///< debug segments, colliders excluded
    std::uint32_t trail_draws = 0;      ///< trail and ribbon draw calls (one per emitter that has any)
    std::uint32_t trail_strips = 0;     ///< trails and ribbons drawn (of two points or more)
    std::uint32_t trail_vertices = 0;   ///< their strip vertices, the joining ones included
    std::uint32_t emitters_culled = 0;  ///< visible emitters with particles not drawn: their bounds are out of view
    std::uint32_t depth_copies = 0;     ///< depth copied for soft particles (at most one a frame)
    std::uint64_t buffer_growths = 0;   ///< GPU buffer reallocations since the renderer was made
};

class Renderer {
public:
    /// Needs an OpenGL 3.3 core context current on this thread. Null with
    /// `error` set when a shader does not compile or the context is too old.
    static std::unique_ptr<Renderer> create(std::string* error = nullptr);
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    /// Draws a frame into the bound framebuffer's `width` x `height` pixels: the
    /// frame is lit and blended in linear light in the renderer's own target,
    /// then written out as ViewDesc::output says (sRGB-encoded by default;
    /// leave GL_FRAMEBUFFER_SRGB off on the host's framebuffer).
    void draw(const ViewDesc& view, std::span<const EmitterDraw> emitters, int width, int height);

    /// The world colliders the debug drawing shows (with `debug.boundary`)
    /// from the next frame on, where they are: set once for static ones,
    /// every frame for moving ones. (Copied.)
    void set_world_colliders(std::span<const SceneCollider> colliders);
    /// The kill and trigger volumes drawn with the boundaries' debug lines.
    void set_volumes(std::span<const SceneVolume> volumes);
    /// Multisampling of the frame from the next draw on (1: off; clamped to
    /// what the context offers).
    void set_samples(int samples);
    /// Emitters whose bounds lie outside the view are not drawn (on by
    /// default; their lights still shine). EmitterDraws without stats are
    /// always drawn.
    void set_culling(bool on);

    const RenderStats& stats() const;
    /// Things that did not stop the frame but the user should know, such as a
    /// texture file that could not be read (drawn with the default instead).
    /// Each is reported once.
    std::span<const std::string> warnings() const;

    struct Impl;

private:
    explicit Renderer(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

/// Everything a headless render needs: an EGL context, the renderer and an
/// offscreen framebuffer (multisampled when samples > 1) read back as an Image.
class HeadlessRenderer {
public:
    /// Null with `error` saying what was tried when no context can be made.
    static std::unique_ptr<HeadlessRenderer> create(int width, int height, int samples = 1,
                                                    std::string* error = nullptr);
    ~HeadlessRenderer();
    HeadlessRenderer(const HeadlessRenderer&) = delete;
    HeadlessRenderer& operator=(const HeadlessRenderer&) = delete;

    /// Draws the frame and reads it back into `out` (resized only when the
    /// size changes).
    void render(const ViewDesc& view, std::span<const EmitterDraw> emitters, Image& out);
    Image render(const ViewDesc& view, std::span<const EmitterDraw> emitters);

    int width() const;
    int height() const;
    Renderer& renderer();
    const HeadlessContext& context() const;

    struct Impl;

private:
    explicit HeadlessRenderer(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

}  // namespace mote::render
