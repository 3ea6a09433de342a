#pragma once
/// What the emitter workspace shows of a look besides its fields: the
/// selected emitter drawn alone in a small viewport of its own (the thesis's
/// emitter workspace had "an independent viewport for visualizing isolated
/// simulations"), and a flipbook's sheet with the frame playing now. Both
/// need the window's OpenGL context, so the app owns them.

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "mote/render/renderer.hpp"

#include "context.hpp"
#include "offscreen_target.hpp"

namespace mote::editor::ui {

class LookPreviews {
public:
    /// Null, with `error`, when the renderer cannot be made.
    static std::unique_ptr<LookPreviews> create(std::string* error);
    ~LookPreviews();
    LookPreviews(const LookPreviews&) = delete;
    LookPreviews& operator=(const LookPreviews&) = delete;

    /// The instance alone, with the scene's view but a camera of its own that
    /// frames the emitter (drag to orbit), `height` pixels high.
    void emitter(Context& context, InstanceUid uid, float height);
    /// The look's texture with its flipbook's grid, the frame of a particle
    /// `age` seconds old (of `lifetime` s) outlined.
    void flipbook(const render::RenderDesc& look, float age, float lifetime);

private:
    explicit LookPreviews(std::unique_ptr<render::Renderer> renderer);
    std::uint32_t texture(const std::string& path);

    std::unique_ptr<render::Renderer> renderer_;
    OffscreenTarget target_;
    render::OrbitCamera camera_;
    InstanceUid framed_ = 0;                         ///< the instance the camera last framed
    std::map<std::string, std::uint32_t> textures_;  ///< by path; 0: the file cannot be read
};

}  // namespace mote::editor::ui
