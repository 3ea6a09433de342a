#pragma once
// The world objects a host places and moves (colliders, volumes): slots with
// generations, like instances, each with the pose the step starts from and
// the one the host set for its end. Kinematic objects move from one to the
// other over a step; at the step's end `from` catches up.

#include <algorithm>
#include <cstdint>
#include <vector>

#include "mote/math.hpp"

namespace mote::detail {

template <class Desc>
struct PosedSlot {
    Desc desc;
    Transform from;  // where the step starts it: the pose at the end of the last step
    Transform to;    // where the host put it for the end of this step
    std::uint32_t generation = 0;
    bool live = false;

    /// The pose at fraction t (0 .. 1) of the step: position lerped,
    /// orientation slerped; in the frame `to_local` (inverse orientation) of
    /// an emitter at `origin` when `local`.
    void pose_at(float t, bool local, const quat& to_local, vec3 origin, vec3& position, quat& orientation) const {
        position = from.position + (to.position - from.position) * t;
        orientation = t <= 0.0f   ? from.orientation
                      : t >= 1.0f ? to.orientation
                                  : glm::normalize(glm::slerp(from.orientation, to.orientation, t));
        if (local) {
            position = to_local * (position - origin);
            orientation = glm::normalize(to_local * orientation);
        }
    }
};

/// `Id` has `index` and `generation` (0: null, never issued).
template <class Desc, class Id>
struct PosedSet {
    using Slot = PosedSlot<Desc>;
    std::vector<Slot> slots;
    std::vector<std::uint32_t> free_slots;
    std::vector<std::uint32_t> order;  // live slots in creation order: the order they are met and named in

    Slot* find(Id id) {
        if (id.generation == 0 || id.index >= slots.size()) return nullptr;
        Slot& slot = slots[id.index];
        return slot.live && slot.generation == id.generation ? &slot : nullptr;
    }
    const Slot* find(Id id) const { return const_cast<PosedSet*>(this)->find(id); }

    Id create(const Desc& desc, const Transform& transform) {
        std::uint32_t index;
        if (!free_slots.empty()) {
            index = free_slots.back();
            free_slots.pop_back();
        } else {
            index = static_cast<std::uint32_t>(slots.size());
            slots.emplace_back();
        }
        Slot& slot = slots[index];
        slot.generation = slot.generation + 1 == 0 ? 1 : slot.generation + 1;
        slot.desc = desc;
        slot.from = slot.to = transform;
        slot.live = true;
        order.push_back(index);
        return {index, slot.generation};
    }

    void destroy(Id id) {
        Slot* slot = find(id);
        if (slot == nullptr) return;
        slot->live = false;
        free_slots.push_back(id.index);
        order.erase(std::find(order.begin(), order.end(), id.index));
    }

    void end_step() {
        for (std::uint32_t index : order) slots[index].from = slots[index].to;
    }
    bool empty() const { return order.empty(); }
    /// The live objects' ids, in creation order.
    std::vector<Id> ids() const {
        std::vector<Id> out;
        for (std::uint32_t index : order) out.push_back({index, slots[index].generation});
        return out;
    }
};

}  // namespace mote::detail
