#include "scene_player.hpp"

#include <mote/io/resource_cache.hpp>
#include <mote/world.hpp>

namespace host {

std::unique_ptr<ScenePlayer> ScenePlayer::open(const std::string& path, mote::TaskSystem& tasks, std::string& error) {
    mote::io::ResourceCache cache;
    mote::io::Loaded<mote::io::SceneFile> loaded = mote::io::load_scene_file(path, cache);
    for (const mote::io::Diagnostic& d : loaded.diagnostics) error += d.message() + "\n";
    if (!loaded.ok()) return nullptr;
    std::unique_ptr<ScenePlayer> player(new ScenePlayer(std::move(*loaded.value), tasks));
    for (const mote::Problem& p : player->built_.problems) error += p.message() + "\n";
    if (!player->built_.problems.empty()) return nullptr;
    return player;
}

ScenePlayer::ScenePlayer(mote::io::SceneFile file, mote::TaskSystem& tasks)
    : file_(std::move(file)), built_(mote::build_world(file_.scene, &tasks)), collider_poses_(file_.scene.colliders) {
    built_.world.play();
}

void ScenePlayer::step(float dt) {
    if (paused_) return;
    // As `mote run` does, so that both reach the same state hash.
    mote::apply_motion(built_.world, file_.scene, built_.ids, time_);
    mote::apply_collider_motion(built_.world, file_.scene, built_.colliders, time_ + dt);
    built_.world.step(dt);
    time_ += dt;
}

void ScenePlayer::toggle_pause() {
    paused_ = !paused_;
    if (paused_) {
        built_.world.pause();
    } else {
        built_.world.play();
    }
}

void ScenePlayer::restart() {
    built_.world.stop();
    time_ = 0.0;
    mote::apply_motion(built_.world, file_.scene, built_.ids, time_);
    for (std::size_t k = 0; k < built_.colliders.size(); ++k) {
        built_.world.set_collider_transform(built_.colliders[k], mote::collider_pose(file_.scene.colliders[k], 0.0));
    }
    built_.world.play();
    paused_ = false;
}

std::span<const mote::render::EmitterDraw> ScenePlayer::draws() {
    draws_.clear();
    for (std::size_t k = 0; k < built_.ids.size(); ++k) {
        const mote::render::RenderDesc* look = file_.looks[k] ? file_.looks[k].get() : &default_look_;
        draws_.push_back(mote::render::emitter_draw(built_.world, built_.ids[k], *look));
    }
    return draws_;
}

void ScenePlayer::draw(mote::render::Renderer& renderer, int width, int height) {
    for (std::size_t k = 0; k < built_.colliders.size(); ++k) {
        collider_poses_[k].transform = built_.world.collider_transform(built_.colliders[k]);
    }
    renderer.set_world_colliders(collider_poses_);
    renderer.draw(file_.view, draws(), width, height);
}

std::uint32_t ScenePlayer::alive() const {
    std::uint32_t n = 0;
    for (const mote::EmitterId id : built_.ids) n += built_.world.stats(id).alive;
    return n;
}

}  // namespace host
