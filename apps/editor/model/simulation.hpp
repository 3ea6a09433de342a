#pragma once
/// The world the editor plays: built from the document, kept in step with
/// its edits, and advanced in whole ticks of a fixed length so that the
/// timeline can go back and forth. Scene time is tick * tick_dt, never a
/// running sum, so a seek that re-simulates from a keyframe gives the very
/// bits that playing up to that time gave.
///
/// The timeline holds what was played since its origin. Anything that
/// changes the future other than time (an edit of the simulated values, an
/// instance played or stopped by hand) moves the origin to now: what lay
/// before was made by other inputs, and a seek that re-simulated it with the
/// new ones would show something that never played.

#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "mote/world.hpp"

#include "document.hpp"

namespace mote::editor {

class Simulation {
public:
    /// `tick_dt` is the length of one editor frame of simulation (unit: s);
    /// a keyframe is kept every `keyframe_ticks` ticks.
    explicit Simulation(float tick_dt = 1.0f / 60.0f, std::uint32_t keyframe_ticks = 30);

    /// A fresh world for `document`: instances stopped, tick 0, the timeline
    /// cleared. Problems of the document are not an error here: an instance
    /// whose desc is invalid exists but simulates nothing until it is valid
    /// (World keeps the last valid desc; a new instance has none).
    void rebuild(const Document& document);
    /// Brings the world in line with the document and keeps the particles:
    /// instances created and destroyed by uid, descs repointed, transforms,
    /// velocities and world settings applied. Keyframes after the current
    /// tick are dropped (the future they held was made by other values).
    void sync(const Document& document);

    /// The scene's play: World::play(), instances set to start on play
    /// start, and so do those that join the world until the next rebuild.
    void play();

    // Playback of one instance (previews in edit mode too) ------------
    void play(InstanceUid uid);
    void pause(InstanceUid uid);
    void stop(InstanceUid uid);
    void restart(InstanceUid uid);
    PlaybackState state(InstanceUid uid) const;

    /// Adds `seconds` of wall time times `speed` and steps the whole ticks
    /// that makes, at most `max_ticks` (the rest is dropped, so a slow frame
    /// does not snowball). Returns the ticks run.
    std::uint32_t advance(double seconds, double speed = 1.0, std::uint32_t max_ticks = 8);
    /// Steps exactly `ticks` ticks.
    void step_ticks(std::uint32_t ticks);

    /// Goes to tick `tick` (not before the origin): from the latest keyframe
    /// at or before it, then stepping forward. The world ends exactly as if
    /// played up to there from the origin.
    void seek(std::uint64_t tick);

    std::uint64_t tick() const { return tick_; }
    float tick_dt() const { return tick_dt_; }
    double time() const { return static_cast<double>(tick_) * tick_dt_; }
    /// The timeline's start and its end (the furthest tick simulated since).
    std::uint64_t origin_tick() const { return origin_; }
    std::uint64_t furthest_tick() const { return furthest_; }
    std::size_t keyframes() const { return keyframes_.size(); }

    const World& world() const { return world_; }
    World& world() { return world_; }
    /// The instance's id in world(); null when it has none (invalid desc).
    EmitterId id(InstanceUid uid) const;

private:
    struct Keyframe {
        WorldState state;
        std::vector<InstanceUid> uids;  ///< uids[k] owns state.emitters[k]
    };
    void step_one();
    void apply_placements();
    void restart_timeline();
    void take_keyframe();
    void thin_keyframes();
    void sync_instances();
    void sync_colliders();
    void link_instances();  // the scene's sub-emitter links on the instances

    float tick_dt_;
    std::uint32_t keyframe_ticks_;
    Document document_;  ///< the last synced values (shares descs with the editor's)
    World world_;
    std::vector<InstanceUid> uids_;  ///< instances in world_, in creation order
    std::vector<EmitterId> ids_;     ///< ids_[k] is uids_[k]'s
    /// collider_ids_[k] is the document's collider k's; null while it is invalid.
    std::vector<ColliderId> collider_ids_;
    std::uint64_t tick_ = 0;
    std::uint64_t origin_ = 0;
    std::uint64_t furthest_ = 0;
    double carry_ = 0.0;          ///< wall time not yet stepped (unit: s)
    bool scene_playing_ = false;  ///< play() was called since the last rebuild
    /// Keyframes kept at most; past it every other one goes and the spacing
    /// doubles, so an hour of play holds as many as a minute.
    static constexpr std::size_t kMaxKeyframes = 128;
    std::uint32_t spacing_;  ///< ticks between keyframes now
    std::map<std::uint64_t, Keyframe> keyframes_;
};

}  // namespace mote::editor
