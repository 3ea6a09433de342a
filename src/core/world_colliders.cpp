// World colliders: their rules, their slots, the World's functions for them,
// and their placement for one update of one emitter.

#include "world_colliders.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mote/checker.hpp"
#include "mote/world.hpp"

#include "api_check.hpp"
#include "collider_shapes.hpp"
#include "material_rules.hpp"
#include "world_impl.hpp"

namespace mote {

std::string_view to_string(ColliderShape shape) {
    switch (shape) {
        case ColliderShape::plane: return "plane";
        case ColliderShape::sphere: return "sphere";
        case ColliderShape::box: return "box";
        case ColliderShape::capsule: return "capsule";
        case ColliderShape::heightfield: return "heightfield";
        case ColliderShape::mesh: return "mesh";
    }
    return "?";
}

namespace {

template <class T>
bool same_geometry(const std::shared_ptr<const T>& a, const std::shared_ptr<const T>& b) {
    return a == b || (a != nullptr && b != nullptr && *a == *b);
}

}  // namespace

bool ColliderDesc::operator==(const ColliderDesc& o) const {
    return shape == o.shape && radius == o.radius && half_height == o.half_height && half_extents == o.half_extents &&
           same_geometry(heightfield, o.heightfield) && same_geometry(mesh, o.mesh) && kinematic == o.kinematic &&
           restitution == o.restitution && static_friction == o.static_friction &&
           dynamic_friction == o.dynamic_friction && layer == o.layer;
}

std::vector<Problem> validate(const ColliderDesc& d, const std::string& prefix) {
    Checker c(prefix);
    if (static_cast<unsigned>(d.shape) > static_cast<unsigned>(ColliderShape::mesh)) {
        c.fail("shape", "must be plane, sphere, box, capsule, heightfield or mesh",
               std::to_string(static_cast<unsigned>(d.shape)));
    }
    if (d.shape == ColliderShape::heightfield && d.heightfield == nullptr) {
        c.fail("heightfield", "must be set for shape heightfield (make_heightfield)", "none");
    }
    if (d.shape == ColliderShape::mesh && d.mesh == nullptr) {
        c.fail("mesh", "must be set for shape mesh (make_triangle_mesh)", "none");
    }
    c.finite("radius", d.radius);
    c.finite("half_height", d.half_height);
    c.finite("half_extents", d.half_extents);
    if (d.shape == ColliderShape::sphere || d.shape == ColliderShape::capsule) c.positive("radius", d.radius);
    if (d.shape == ColliderShape::capsule) c.non_negative("half_height", d.half_height);
    if (d.shape == ColliderShape::box) c.each_positive("half_extents", d.half_extents);
    c.in_range("restitution", d.restitution, 0.0f, 1.0f);
    detail::check_friction(c, "", d.static_friction, d.dynamic_friction);
    if (d.layer > 31) c.fail("layer", "must be in [0, 31]", std::to_string(d.layer));
    return c.take();
}

namespace {

bool unit_orientation(const Transform& t) {
    const quat& q = t.orientation;
    const float length = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
    return std::isfinite(t.position.x) && std::isfinite(t.position.y) && std::isfinite(t.position.z) &&
           std::isfinite(length) && std::abs(length - 1.0f) <= 1e-3f;
}

}  // namespace

ColliderId World::create_collider(const ColliderDesc& desc, const Transform& transform,
                                  std::vector<Problem>* problems) {
    std::vector<Problem> found = validate(desc);
    if (!unit_orientation(transform)) found.push_back({"transform", "must be finite with a unit orientation", "?"});
    if (problems != nullptr) *problems = found;
    if (!found.empty()) return {};
    return impl_->colliders.create(desc, transform);
}

void World::destroy_collider(ColliderId id) {
    MOTE_CHECK(impl_->colliders.find(id) != nullptr, "World::destroy_collider: invalid ColliderId");
    impl_->colliders.destroy(id);
}

bool World::is_valid(ColliderId id) const { return impl_->colliders.find(id) != nullptr; }

std::vector<ColliderId> World::colliders() const { return impl_->colliders.ids(); }

const ColliderDesc& World::collider_desc(ColliderId id) const {
    const detail::ColliderSlot* slot = impl_->colliders.find(id);
    MOTE_CHECK(slot != nullptr, "World::collider_desc: invalid ColliderId");
    return slot->desc;
}

std::vector<Problem> World::set_collider_desc(ColliderId id, const ColliderDesc& desc) {
    detail::ColliderSlot* slot = impl_->colliders.find(id);
    MOTE_CHECK(slot != nullptr, "World::set_collider_desc: invalid ColliderId");
    std::vector<Problem> problems = validate(desc);
    if (problems.empty()) slot->desc = desc;
    return problems;
}

void World::set_collider_transform(ColliderId id, const Transform& transform) {
    detail::ColliderSlot* slot = impl_->colliders.find(id);
    MOTE_CHECK(slot != nullptr, "World::set_collider_transform: invalid ColliderId");
    MOTE_CHECK(unit_orientation(transform),
               "World::set_collider_transform: the transform must be finite, unit orientation");
    slot->to = transform;
    if (!slot->desc.kinematic) slot->from = transform;  // static: a jump, not a motion
}

Transform World::collider_transform(ColliderId id) const {
    const detail::ColliderSlot* slot = impl_->colliders.find(id);
    MOTE_CHECK(slot != nullptr, "World::collider_transform: invalid ColliderId");
    return slot->to;
}

}  // namespace mote

namespace mote::detail {

vec3 PlacedCollider::position(float t) const { return p0 + (p1 - p0) * t; }

quat PlacedCollider::orientation(float t) const {
    if (t <= 0.0f) return q0;
    if (t >= 1.0f) return q1;
    return glm::normalize(glm::slerp(q0, q1, t));
}

PlacedCollider PlacedCollider::part(float t0, float t1) const {
    PlacedCollider p = *this;
    p.p0 = position(t0), p.p1 = position(t1);
    p.q0 = orientation(t0), p.q1 = orientation(t1);
    return p;
}

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// The box around the shape at one pose.
Aabb pose_bounds(const ColliderDesc& shape, vec3 position, quat orientation) {
    if (shape.shape == ColliderShape::plane) return {vec3{-kInf}, vec3{kInf}};
    const Aabb local = local_bounds(shape);
    const vec3 half = 0.5f * (local.max - local.min);
    const glm::mat3 r = glm::mat3_cast(orientation);
    const vec3 centre = position + r * (0.5f * (local.max + local.min));
    const vec3 reach = glm::abs(r[0]) * half.x + glm::abs(r[1]) * half.y + glm::abs(r[2]) * half.z;
    return {centre - reach, centre + reach};
}

// The box around the shape in any orientation.
Aabb spun_bounds(const ColliderDesc& shape, vec3 position) {
    if (shape.shape == ColliderShape::plane) return {vec3{-kInf}, vec3{kInf}};
    const float reach = glm::length(local_half_size(shape));
    return {position - reach, position + reach};
}

}  // namespace

void place_colliders(const ColliderSet& set, const Collider& collider, bool local, const Transform& frame,
                     StepSpan span, std::vector<PlacedCollider>& out) {
    out.clear();
    if (collider.type == ColliderType::none) return;
    const quat to_local = glm::inverse(frame.orientation);
    for (std::uint32_t index : set.order) {
        const ColliderSlot& slot = set.slots[index];
        if ((collider.layer_mask >> slot.desc.layer & 1u) == 0) continue;
        PlacedCollider p;
        p.shape = slot.desc;
        p.id = {index, slot.generation};
        const auto at = [&](float t, vec3& position, quat& orientation) {
            slot.pose_at(t, local, to_local, frame.position, position, orientation);
        };
        at(span.from, p.p0, p.q0);
        at(span.to, p.p1, p.q1);
        // Turning, the shape passes poses between the two: a ball around its
        // origin holds them all.
        const bool turns = !(p.q0 == p.q1);
        const Aabb a = turns ? spun_bounds(p.shape, p.p0) : pose_bounds(p.shape, p.p0, p.q0);
        const Aabb b = turns ? spun_bounds(p.shape, p.p1) : pose_bounds(p.shape, p.p1, p.q1);
        p.bounds = {glm::min(a.min, b.min), glm::max(a.max, b.max)};
        p.restitution = slot.desc.restitution;
        p.static_friction = combine_friction(slot.desc.static_friction, collider.static_friction);
        p.dynamic_friction = combine_friction(slot.desc.dynamic_friction, collider.dynamic_friction);
        out.push_back(p);
    }
}

}  // namespace mote::detail
