// Kill and trigger volumes: their rules, their slots, the World's functions
// for them, and their placement for one update of one emitter.

#include "volume_set.hpp"

#include <algorithm>
#include <cmath>

#include "mote/checker.hpp"
#include "mote/world.hpp"

#include "api_check.hpp"
#include "collider_shapes.hpp"
#include "world_impl.hpp"

namespace mote {

std::string_view to_string(VolumeKind kind) {
    switch (kind) {
        case VolumeKind::kill: return "kill";
        case VolumeKind::trigger: return "trigger";
    }
    return "?";
}

std::string_view to_string(VolumeShape shape) {
    switch (shape) {
        case VolumeShape::sphere: return "sphere";
        case VolumeShape::box: return "box";
        case VolumeShape::capsule: return "capsule";
    }
    return "?";
}

std::vector<Problem> validate(const VolumeDesc& d, const std::string& prefix) {
    Checker c(prefix);
    if (static_cast<unsigned>(d.kind) > static_cast<unsigned>(VolumeKind::trigger)) {
        c.fail("kind", "must be kill or trigger", std::to_string(static_cast<unsigned>(d.kind)));
    }
    if (static_cast<unsigned>(d.shape) > static_cast<unsigned>(VolumeShape::capsule)) {
        c.fail("shape", "must be sphere, box or capsule", std::to_string(static_cast<unsigned>(d.shape)));
    }
    c.finite("radius", d.radius);
    c.finite("half_height", d.half_height);
    c.finite("half_extents", d.half_extents);
    if (d.shape == VolumeShape::sphere || d.shape == VolumeShape::capsule) c.positive("radius", d.radius);
    if (d.shape == VolumeShape::capsule) c.non_negative("half_height", d.half_height);
    if (d.shape == VolumeShape::box) c.each_positive("half_extents", d.half_extents);
    if (d.layer > 31) c.fail("layer", "must be in [0, 31]", std::to_string(d.layer));
    return c.take();
}

std::vector<Problem> validate(const SceneVolume& v, const std::string& prefix) {
    Checker r(prefix);
    r.append(validate(v.volume, prefix));
    r.transform("transform", v.transform);
    return r.take();
}

namespace {

bool unit_orientation(const Transform& t) {
    const quat& q = t.orientation;
    const float length = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
    return std::isfinite(t.position.x) && std::isfinite(t.position.y) && std::isfinite(t.position.z) &&
           std::isfinite(length) && std::abs(length - 1.0f) <= 1e-3f;
}

detail::VolumeSlot& slot_of(detail::VolumeSet& set, VolumeId id, const char* what) {
    detail::VolumeSlot* slot = set.find(id);
    MOTE_CHECK(slot != nullptr, what);
    return *slot;
}

}  // namespace

VolumeId World::create_volume(const VolumeDesc& desc, const Transform& transform, std::vector<Problem>* problems) {
    std::vector<Problem> found = validate(desc);
    if (!unit_orientation(transform)) found.push_back({"transform", "must be finite with a unit orientation", "?"});
    if (problems != nullptr) *problems = found;
    if (!found.empty()) return {};
    return impl_->volumes.create(desc, {transform.position, glm::normalize(transform.orientation)});
}

void World::destroy_volume(VolumeId id) {
    slot_of(impl_->volumes, id, "World::destroy_volume: invalid VolumeId");
    impl_->volumes.destroy(id);
}

bool World::is_valid(VolumeId id) const { return impl_->volumes.find(id) != nullptr; }

std::vector<VolumeId> World::volumes() const { return impl_->volumes.ids(); }

const VolumeDesc& World::volume_desc(VolumeId id) const {
    return slot_of(impl_->volumes, id, "World::volume_desc: invalid VolumeId").desc;
}

std::vector<Problem> World::set_volume_desc(VolumeId id, const VolumeDesc& desc) {
    detail::VolumeSlot& slot = slot_of(impl_->volumes, id, "World::set_volume_desc: invalid VolumeId");
    std::vector<Problem> problems = validate(desc);
    if (problems.empty()) slot.desc = desc;
    return problems;
}

void World::set_volume_transform(VolumeId id, const Transform& transform) {
    detail::VolumeSlot& slot = slot_of(impl_->volumes, id, "World::set_volume_transform: invalid VolumeId");
    MOTE_CHECK(unit_orientation(transform),
               "World::set_volume_transform: the transform must be finite, unit orientation");
    slot.to = {transform.position, glm::normalize(transform.orientation)};
}

Transform World::volume_transform(VolumeId id) const {
    return slot_of(impl_->volumes, id, "World::volume_transform: invalid VolumeId").to;
}

}  // namespace mote

namespace mote::detail {

bool PlacedVolume::contains(vec3 p, bool end) const {
    const vec3 local = glm::inverse(end ? q1 : q0) * (p - (end ? p1 : p0));
    return surface(shape, local).distance <= 0.0f;
}

bool PlacedVolume::crossed(vec3 a, vec3 b, vec3& entry) const {
    const quat inverse = glm::inverse(q1);
    const vec3 la = inverse * (a - p1), lb = inverse * (b - p1);
    const float t = sweep(shape, la, lb, 0.0f, 0.0f);
    if (t > 1.0f) return false;
    entry = a + (b - a) * t;
    return true;
}

namespace {

ColliderDesc shape_of(const VolumeDesc& v) {
    ColliderDesc c;
    c.shape = v.shape == VolumeShape::sphere ? ColliderShape::sphere
              : v.shape == VolumeShape::box  ? ColliderShape::box
                                             : ColliderShape::capsule;
    c.radius = v.radius;
    c.half_height = v.half_height;
    c.half_extents = v.half_extents;
    return c;
}

Aabb reach_box(const ColliderDesc& shape, vec3 position) {
    const float reach = glm::length(local_half_size(shape));
    return {position - reach, position + reach};
}

}  // namespace

void place_volumes(const VolumeSet& set, std::uint32_t volume_mask, bool local, const Transform& frame, StepSpan span,
                   std::vector<PlacedVolume>& out) {
    out.clear();
    const quat to_local = glm::inverse(frame.orientation);
    for (std::uint32_t index : set.order) {
        const VolumeSlot& slot = set.slots[index];
        if ((volume_mask >> slot.desc.layer & 1u) == 0) continue;
        PlacedVolume v;
        v.id = {index, slot.generation};
        v.kind = slot.desc.kind;
        v.shape = shape_of(slot.desc);
        const auto at = [&](float t, vec3& position, quat& orientation) {
            slot.pose_at(t, local, to_local, frame.position, position, orientation);
        };
        at(span.from, v.p0, v.q0);
        at(span.to, v.p1, v.q1);
        const Aabb a = reach_box(v.shape, v.p0), b = reach_box(v.shape, v.p1);
        v.bounds = {glm::min(a.min, b.min), glm::max(a.max, b.max)};
        out.push_back(v);
    }
}

}  // namespace mote::detail
