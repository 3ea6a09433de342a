// Trails matched to particles by a merge of two lists in spawn-id order: the
// trails alive (kept in that order) and this frame's particles (the pool's
// own order, sorted into scratch only when a solver reordered it).

#include "mote/render/trail_history.hpp"

#include <algorithm>
#include <bit>

#include <glm/geometric.hpp>

namespace mote::render {

namespace {
constexpr std::size_t kMinSlots = 16;
}

template <class T>
void TrailHistory::fit(std::vector<T>& v, std::size_t n) {
    if (n > v.capacity()) {
        v.reserve(std::max(n, 2 * v.capacity()));
        ++growths_;
    }
    v.resize(n);
}

void TrailHistory::clear() {
    if (live_.empty() && slot_of_.empty()) return;  // already clear: an emitter without trails costs nothing
    free_.clear();
    for (std::size_t s = slots_.size(); s-- > 0;) free_.push_back(static_cast<std::uint32_t>(s));
    live_.clear();
    slot_of_.clear();
    last_time_ = 0.0;
}

const TrailPoint& TrailHistory::point(std::size_t i, std::size_t k) const {
    const std::uint32_t s = slot_of_[i];
    const std::size_t index = (slots_[s].newest + ring_ - static_cast<std::uint32_t>(k)) % ring_;
    return points_[static_cast<std::size_t>(s) * ring_ + index];
}

void TrailHistory::grow_slots() {
    const std::size_t old = slots_.size();
    const std::size_t grown = std::max(kMinSlots, 2 * old);
    slots_.resize(grown);
    points_.resize(grown * ring_);
    free_.reserve(grown);
    live_.reserve(grown);
    next_live_.reserve(grown);
    for (std::size_t s = grown; s-- > old;) free_.push_back(static_cast<std::uint32_t>(s));
    ++growths_;
}

std::uint32_t TrailHistory::take_slot(std::uint32_t id, float birth) {
    if (free_.empty()) grow_slots();
    const std::uint32_t s = free_.back();
    free_.pop_back();
    slots_[s] = Slot{id, birth, 0, 0};
    return s;
}

void TrailHistory::match(const ParticleView& p) {
    const std::size_t n = p.size();
    fit(by_id_, n);
    fit(slot_of_, n);
    for (std::size_t i = 0; i < n; ++i) by_id_[i] = static_cast<std::uint32_t>(i);
    if (!std::is_sorted(p.id.begin(), p.id.end())) {
        std::sort(by_id_.begin(), by_id_.end(), [&](std::uint32_t a, std::uint32_t b) { return p.id[a] < p.id[b]; });
    }
    next_live_.clear();
    std::size_t a = 0;
    for (std::size_t b = 0; b < n; ++b) {
        const std::uint32_t i = by_id_[b];
        const std::uint32_t id = p.id[i];
        while (a < live_.size() && slots_[live_[a]].id < id) free_.push_back(live_[a++]);
        std::uint32_t s = 0;
        const bool same_id = a < live_.size() && slots_[live_[a]].id == id;
        // A birth that differs is another particle with a reused id (the stream restarted).
        if (same_id &&
            std::bit_cast<std::uint32_t>(slots_[live_[a]].birth) == std::bit_cast<std::uint32_t>(p.birth_time[i])) {
            s = live_[a++];
        } else {
            if (same_id) free_.push_back(live_[a++]);
            s = take_slot(id, p.birth_time[i]);
        }
        slot_of_[i] = s;
        next_live_.push_back(s);
    }
    while (a < live_.size()) free_.push_back(live_[a++]);
    live_.swap(next_live_);
}

void TrailHistory::record(Slot& slot, TrailPoint* ring, vec3 position, float time, const TrailDesc& desc) {
    if (slot.count == 0) {
        ring[0] = {position, time};
        slot.newest = 0;
        slot.count = 1;
    } else {
        const TrailPoint& newest = ring[slot.newest];
        if (time > newest.time && glm::distance(position, newest.position) >= desc.min_distance) {
            slot.newest = (slot.newest + 1) % ring_;
            ring[slot.newest] = {position, time};
            slot.count = std::min(slot.count + 1, ring_);
        }
    }
    // Keep the oldest point past max_time while the next is within it: the
    // tail is cut between the two, so it shrinks smoothly.
    while (slot.count >= 2) {
        const std::uint32_t second_oldest = (slot.newest + ring_ - (slot.count - 2)) % ring_;
        if (time - ring[second_oldest].time < desc.max_time) break;
        --slot.count;
    }
}

void TrailHistory::update(const ParticleView& p, const TrailDesc& desc) {
    const std::uint32_t ring = std::clamp<std::uint32_t>(desc.max_points, 2, kMaxTrailPoints) - 1;
    if (ring != ring_ || desc.world_space != world_space_ || p.time < last_time_) {
        if (ring != ring_) {
            ring_ = ring;
            points_.resize(slots_.size() * ring_);
        }
        world_space_ = desc.world_space;
        clear();
    }
    last_time_ = p.time;
    match(p);
    const auto now = static_cast<float>(p.time);
    for (std::size_t i = 0, n = p.size(); i < n; ++i) {
        const std::uint32_t s = slot_of_[i];
        const vec3 position = world_space_ ? p.world_position(i) : p.position(i);
        record(slots_[s], &points_[static_cast<std::size_t>(s) * ring_], position, now, desc);
    }
}

}  // namespace mote::render
