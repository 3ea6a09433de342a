// World force fields (mote/force_field.hpp): their slots and the World's
// functions for them, as volume_set.cpp does for volumes. Emitters place
// them in their simulation space each update (emitter_forces.cpp).

#include <cmath>

#include "mote/world.hpp"

#include "api_check.hpp"
#include "world_impl.hpp"

namespace mote {
namespace {

bool unit_orientation(const Transform& t) {
    const quat& q = t.orientation;
    const float length = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
    return std::isfinite(t.position.x) && std::isfinite(t.position.y) && std::isfinite(t.position.z) &&
           std::isfinite(length) && std::abs(length - 1.0f) <= 1e-3f;
}

detail::ForceFieldSet::Slot& slot_of(detail::ForceFieldSet& set, ForceFieldId id, const char* what) {
    detail::ForceFieldSet::Slot* slot = set.find(id);
    MOTE_CHECK(slot != nullptr, what);
    return *slot;
}

}  // namespace

ForceFieldId World::create_force_field(const ForceFieldDesc& desc, const Transform& transform,
                                       std::vector<Problem>* problems) {
    std::vector<Problem> found = validate(desc);
    if (!unit_orientation(transform)) found.push_back({"transform", "must be finite with a unit orientation", "?"});
    if (problems != nullptr) *problems = found;
    if (!found.empty()) return {};
    return impl_->force_fields.create(desc, {transform.position, glm::normalize(transform.orientation)});
}

void World::destroy_force_field(ForceFieldId id) {
    slot_of(impl_->force_fields, id, "World::destroy_force_field: invalid ForceFieldId");
    impl_->force_fields.destroy(id);
}

bool World::is_valid(ForceFieldId id) const { return impl_->force_fields.find(id) != nullptr; }

std::vector<ForceFieldId> World::force_fields() const { return impl_->force_fields.ids(); }

const ForceFieldDesc& World::force_field_desc(ForceFieldId id) const {
    return slot_of(impl_->force_fields, id, "World::force_field_desc: invalid ForceFieldId").desc;
}

std::vector<Problem> World::set_force_field_desc(ForceFieldId id, const ForceFieldDesc& desc) {
    detail::ForceFieldSet::Slot& slot =
        slot_of(impl_->force_fields, id, "World::set_force_field_desc: invalid ForceFieldId");
    std::vector<Problem> problems = validate(desc);
    if (problems.empty()) slot.desc = desc;
    return problems;
}

void World::set_force_field_transform(ForceFieldId id, const Transform& transform) {
    detail::ForceFieldSet::Slot& slot =
        slot_of(impl_->force_fields, id, "World::set_force_field_transform: invalid ForceFieldId");
    MOTE_CHECK(unit_orientation(transform),
               "World::set_force_field_transform: the transform must be finite, unit orientation");
    slot.to = {transform.position, glm::normalize(transform.orientation)};
}

Transform World::force_field_transform(ForceFieldId id) const {
    return slot_of(impl_->force_fields, id, "World::force_field_transform: invalid ForceFieldId").to;
}

}  // namespace mote
