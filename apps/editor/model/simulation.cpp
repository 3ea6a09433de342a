#include "simulation.hpp"

#include <algorithm>
#include <cmath>

namespace mote::editor {
namespace {

WorldDesc world_desc_for(const SceneWorld& world) {
    return validate(world).empty() ? to_world_desc(world) : WorldDesc{};
}

}  // namespace

Simulation::Simulation(float tick_dt, std::uint32_t keyframe_ticks)
    : tick_dt_(tick_dt), keyframe_ticks_(std::max<std::uint32_t>(1, keyframe_ticks)), spacing_(keyframe_ticks_) {}

void Simulation::rebuild(const Document& document) {
    document_ = document;
    world_ = World(world_desc_for(document_.file.scene.world));
    uids_.clear();
    ids_.clear();
    tick_ = 0;
    carry_ = 0.0;
    scene_playing_ = false;
    sync_instances();
    restart_timeline();
}

void Simulation::sync(const Document& document) {
    const bool simulated_change = !(document.file.scene == document_.file.scene) || document.uids != document_.uids;
    const SceneWorld old_world = document_.file.scene.world;
    document_ = document;
    if (!simulated_change) return;  // a look or the view: nothing the world sees
    if (!(document_.file.scene.world == old_world) && validate(document_.file.scene.world).empty()) {
        world_.set_desc(to_world_desc(document_.file.scene.world));
    }
    sync_instances();
    restart_timeline();
}

void Simulation::sync_instances() {
    // Instances gone from the document leave the world; new ones join it at
    // the end of the creation order; the others follow their (new) descs.
    for (std::size_t k = uids_.size(); k-- > 0;) {
        if (document_.index_of(uids_[k])) continue;
        world_.destroy_emitter(ids_[k]);
        uids_.erase(uids_.begin() + static_cast<std::ptrdiff_t>(k));
        ids_.erase(ids_.begin() + static_cast<std::ptrdiff_t>(k));
    }
    for (std::size_t d = 0; d < document_.size(); ++d) {
        const SceneEmitter& e = document_.file.scene.emitters[d];
        if (e.emitter == nullptr) continue;
        const auto at = std::find(uids_.begin(), uids_.end(), document_.uids[d]);
        if (at == uids_.end()) {
            uids_.push_back(document_.uids[d]);
            ids_.push_back(world_.create_emitter(e.emitter));
            if (scene_playing_ && e.emitter->playback.start_on_play) world_.play(ids_.back());
        } else {
            const EmitterId id = ids_[static_cast<std::size_t>(at - uids_.begin())];
            if (world_.emitter_desc(id) != e.emitter) world_.set_emitter_desc(id, e.emitter);
        }
    }
    sync_colliders();
    apply_placements();
    link_instances();
}

void Simulation::link_instances() {
    // The links by name, set again on every change (a few per instance). While
    // the scene's rules refuse them (shown in the workspace) the world keeps
    // the last good ones.
    const SceneDesc& scene = document_.file.scene;
    if (!validate_sub_emitters(scene).empty()) return;
    std::vector<EmitterId> ids(document_.size());
    for (std::size_t d = 0; d < document_.size(); ++d) {
        ids[d] = id(document_.uids[d]);
        const bool dropped = scene.emitters[d].sub_emitters.empty() && !ids[d].is_null();
        if (dropped && !world_.sub_emitters(ids[d]).empty()) world_.set_sub_emitters(ids[d], {});
    }
    link_sub_emitters(world_, scene, ids);
}

void Simulation::sync_colliders() {
    // Few and cheap: built again from the document, the valid ones in order,
    // the moving ones where their motion has them now (so that a seek from a
    // keyframe places them as playing did).
    for (const ColliderId id : world_.colliders()) world_.destroy_collider(id);
    collider_ids_.clear();
    for (const SceneCollider& c : document_.file.scene.colliders) {
        const bool valid = validate(c).empty();
        collider_ids_.push_back(valid ? world_.create_collider(c.collider, collider_pose(c, time())) : ColliderId{});
    }
    // The world force fields likewise: the valid ones, in order.
    for (const ForceFieldId id : world_.force_fields()) world_.destroy_force_field(id);
    for (const SceneForceField& f : document_.file.scene.force_fields) {
        if (validate(f).empty()) world_.create_force_field(f.field, f.transform);
    }
}

void Simulation::apply_placements() {
    for (std::size_t d = 0; d < document_.size(); ++d) {
        const EmitterId id = this->id(document_.uids[d]);
        if (id.is_null()) continue;
        const SceneEmitter& e = document_.file.scene.emitters[d];
        if (!validate_placement(e).empty()) continue;  // shown in the workspace; the world keeps the last good one
        const MotionSample sample = evaluate_motion(e.motion, e.transform.position, e.velocity, time());
        world_.set_transform(id, {sample.position, e.transform.orientation});
        world_.set_velocity(id, sample.velocity);
    }
}

EmitterId Simulation::id(InstanceUid uid) const {
    const auto at = std::find(uids_.begin(), uids_.end(), uid);
    return at == uids_.end() ? EmitterId{} : ids_[static_cast<std::size_t>(at - uids_.begin())];
}

void Simulation::play() {
    world_.play();
    scene_playing_ = true;
    restart_timeline();
}

void Simulation::play(InstanceUid uid) {
    if (const EmitterId i = id(uid); !i.is_null()) world_.play(i);
    restart_timeline();
}

void Simulation::pause(InstanceUid uid) {
    if (const EmitterId i = id(uid); !i.is_null()) world_.pause(i);
    restart_timeline();
}

void Simulation::stop(InstanceUid uid) {
    if (const EmitterId i = id(uid); !i.is_null()) world_.stop(i);
    restart_timeline();
}

void Simulation::restart(InstanceUid uid) {
    if (const EmitterId i = id(uid); !i.is_null()) world_.restart(i);
    restart_timeline();
}

PlaybackState Simulation::state(InstanceUid uid) const {
    const EmitterId i = id(uid);
    return i.is_null() ? PlaybackState::stopped : world_.state(i);
}

std::uint32_t Simulation::advance(double seconds, double speed, std::uint32_t max_ticks) {
    carry_ += std::max(0.0, seconds * speed);
    // A frame time in double against a float tick: allow for rounding so that
    // 1/60 s of wall time is one tick of 1/60 s, not 0.99999.
    const double whole = std::floor(carry_ / tick_dt_ + 1e-6);
    std::uint32_t ticks = 0;
    if (whole > static_cast<double>(max_ticks)) {
        ticks = max_ticks;
        carry_ = 0.0;  // drop what a slow frame could not catch up
    } else {
        ticks = static_cast<std::uint32_t>(whole);
        carry_ = std::max(0.0, carry_ - whole * tick_dt_);
    }
    step_ticks(ticks);
    return ticks;
}

void Simulation::step_ticks(std::uint32_t ticks) {
    for (std::uint32_t k = 0; k < ticks; ++k) step_one();
}

void Simulation::step_one() {
    apply_placements();
    // Null ids (invalid colliders) are skipped by apply_collider_motion.
    apply_collider_motion(world_, document_.file.scene, collider_ids_, static_cast<double>(tick_ + 1) * tick_dt_);
    world_.step(tick_dt_);
    ++tick_;
    furthest_ = std::max(furthest_, tick_);
    if ((tick_ - origin_) % spacing_ == 0 && !keyframes_.contains(tick_)) take_keyframe();
}

void Simulation::seek(std::uint64_t tick) {
    tick = std::max(tick, origin_);
    auto at = keyframes_.upper_bound(tick);
    if (at == keyframes_.begin()) return;  // cannot happen: the origin always has one
    --at;
    // From the current state when it is nearer than the keyframe.
    if (!(tick_ >= at->first && tick_ <= tick)) {
        std::vector<EmitterId> ids;
        if (!world_.restore_state(at->second.state, &ids).empty()) return;
        ids_ = std::move(ids);
        uids_ = at->second.uids;
        tick_ = at->first;
        sync_instances();  // the document's descs, which the keyframe's equal in value
    }
    carry_ = 0.0;
    while (tick_ < tick) step_one();
}

void Simulation::restart_timeline() {
    keyframes_.clear();
    origin_ = tick_;
    furthest_ = tick_;
    spacing_ = keyframe_ticks_;
    carry_ = 0.0;
    take_keyframe();
}

void Simulation::take_keyframe() {
    keyframes_[tick_] = Keyframe{world_.capture_state(), uids_};
    if (keyframes_.size() > kMaxKeyframes) thin_keyframes();
}

void Simulation::thin_keyframes() {
    spacing_ *= 2;
    for (auto it = keyframes_.begin(); it != keyframes_.end();) {
        const bool keep = it->first == origin_ || (it->first - origin_) % spacing_ == 0;
        it = keep ? std::next(it) : keyframes_.erase(it);
    }
}

}  // namespace mote::editor
