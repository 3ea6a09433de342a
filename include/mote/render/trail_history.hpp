#pragma once
/// The past positions of an emitter's particles, for trails: a fixed ring of
/// points per particle, matched to the particles by spawn id (and birth time)
/// every frame, never by index, since the grid solver may reorder a pool. GL-free
/// so tests can drive it; the renderer keeps one per emitter slot.
///
/// Buffers grow geometrically to the most particles seen and are kept: a
/// steady emitter allocates nothing per frame (growths() counts the growths).

#include <cstddef>
#include <cstdint>
#include <vector>

#include "mote/math.hpp"
#include "mote/particles.hpp"
#include "mote/render/render_desc.hpp"

namespace mote::render {

struct TrailPoint {
    vec3 position{0.0f};  ///< in the world, or the simulation space when not `world_space`
    float time = 0.0f;    ///< the emitter's clock when it was recorded (unit: s)
};

class TrailHistory {
public:
    /// Records a frame of `particles`: each particle's trail is found by its
    /// spawn id and birth time (a new one starts empty), gets a point where the
    /// particle moved `min_distance` from its newest one (and time went on),
    /// and drops points past `max_time` but the one the tail is cut from. The
    /// trails of particles gone are freed. A change of `max_points` or
    /// `world_space`, or a clock that went back (stop, restore), starts over.
    void update(const ParticleView& particles, const TrailDesc& desc);
    /// Forgets every trail (kept storage).
    void clear();

    /// Trails of the last update, one per particle, in the particles' order.
    std::size_t size() const { return slot_of_.size(); }
    /// Points recorded for particle i (at least 1 after an update), newest first.
    std::size_t point_count(std::size_t i) const { return slots_[slot_of_[i]].count; }
    /// Point k of particle i's trail: 0 is the newest.
    const TrailPoint& point(std::size_t i, std::size_t k) const;
    /// Points a trail holds (max_points - 1: the particle's own position is the head).
    std::uint32_t ring_size() const { return ring_; }
    /// Times a buffer grew since the history was made.
    std::uint64_t growths() const { return growths_; }

private:
    struct Slot {
        std::uint32_t id = 0;
        float birth = 0.0f;
        std::uint32_t newest = 0;  ///< ring index of the newest point
        std::uint32_t count = 0;
    };
    void match(const ParticleView& particles);
    std::uint32_t take_slot(std::uint32_t id, float birth);
    void grow_slots();
    void record(Slot& slot, TrailPoint* ring, vec3 position, float time, const TrailDesc& desc);
    template <class T>
    void fit(std::vector<T>& v, std::size_t n);

    std::uint32_t ring_ = 0;
    bool world_space_ = true;
    double last_time_ = 0.0;
    std::vector<Slot> slots_;
    std::vector<TrailPoint> points_;  ///< slot s holds points_[s * ring_, (s + 1) * ring_)
    std::vector<std::uint32_t> free_;
    std::vector<std::uint32_t> live_, next_live_;  ///< slots of the trails alive, by spawn id
    std::vector<std::uint32_t> by_id_;             ///< particle indices by spawn id (scratch)
    std::vector<std::uint32_t> slot_of_;           ///< per particle of the last update
    std::uint64_t growths_ = 0;
};

}  // namespace mote::render
