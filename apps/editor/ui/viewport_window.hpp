#pragma once
/// The "Viewport" window: the scene drawn by mote::render into an offscreen
/// texture with the editor's orbit camera. Left-drag orbits, right- or
/// middle-drag pans, the wheel zooms; F frames the selection.

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <imgui.h>

#include "mote/render/renderer.hpp"

#include "context.hpp"
#include "offscreen_target.hpp"

namespace mote::editor::ui {

class Viewport {
public:
    /// Needs the window's OpenGL 3.3 context current. Null, with `error`,
    /// when the renderer cannot be made.
    static std::unique_ptr<Viewport> create(std::string* error);

    void draw(Context& context);

private:
    explicit Viewport(std::unique_ptr<render::Renderer> renderer);
    void render_scene(const Editor& editor, int width, int height);
    void toolbar(Context& context);
    void camera_input(Editor& editor, float height_pixels);
    void overlay(const Context& context, ImVec2 origin) const;

    std::unique_ptr<render::Renderer> renderer_;
    OffscreenTarget target_;
    std::vector<render::EmitterDraw> draws_;
    std::vector<SceneCollider> posed_colliders_;  ///< the scene's colliders where they are now, kept for its capacity
    std::size_t warnings_printed_ = 0;
    std::uint32_t particles_ = 0;
};

}  // namespace mote::editor::ui
