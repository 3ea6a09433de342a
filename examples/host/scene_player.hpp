#pragma once
// A scene file played in a mote::World: what a game does with Mote each
// frame (move what it scripts, step, read the particles for its renderer).

#include <memory>
#include <mote/io/scene_file.hpp>
#include <mote/render/renderer.hpp>
#include <mote/scene.hpp>
#include <mote/tasks.hpp>
#include <optional>
#include <string>
#include <vector>

namespace host {

class ScenePlayer {
public:
    /// Null with the file's problems in `error` when it cannot be read.
    static std::unique_ptr<ScenePlayer> open(const std::string& path, mote::TaskSystem& tasks, std::string& error);

    /// One frame of `dt` seconds: the scene's scripted motion, then the step.
    void step(float dt);
    void toggle_pause();
    /// Back to the scene's start: every instance stopped, then played.
    void restart();
    bool paused() const { return paused_; }

    /// Draws the world into the bound framebuffer.
    void draw(mote::render::Renderer& renderer, int width, int height);
    /// What a headless frame needs: the view and this frame's draws.
    const mote::render::ViewDesc& view() const { return file_.view; }
    std::span<const mote::render::EmitterDraw> draws();

    std::uint64_t state_hash() const { return built_.world.state_hash(); }
    std::uint32_t alive() const;

private:
    ScenePlayer(mote::io::SceneFile file, mote::TaskSystem& tasks);

    mote::io::SceneFile file_;
    mote::BuiltWorld built_;
    mote::render::RenderDesc default_look_;
    std::vector<mote::render::EmitterDraw> draws_;     // kept: no allocation per frame
    std::vector<mote::SceneCollider> collider_poses_;  // where the colliders are this frame
    double time_ = 0.0;
    bool paused_ = false;
};

}  // namespace host
