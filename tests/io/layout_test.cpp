// The file formats name every field of the structs they store, one by one
// (src/io/fields.hpp, src/io/snapshot_file.cpp). This test fails when one of
// those structs changes size, which is how a new field shows: add it to
// fields.hpp, docs/file-format.md and schema/,
// bump the format's version once files of the old one exist, then update the
// size here. (Sizes of x86-64 with gcc or clang.)

#include <gtest/gtest.h>

#include "mote/scene.hpp"
#include "mote/world_state.hpp"

#include "enum_names.hpp"

namespace mote {
namespace {

TEST(Layout, TheStoredStructsHaveTheFieldsTheFormatsKnow) {
    if constexpr (sizeof(void*) != 8) GTEST_SKIP() << "sizes recorded on a 64-bit machine";
    EXPECT_EQ(sizeof(EmitterDesc), 872u) << "EmitterDesc changed: see the comment at the top of this test";
    EXPECT_EQ(sizeof(WorldSettings), 40u) << "WorldSettings changed: see the comment at the top of this test";
    EXPECT_EQ(sizeof(SceneWorld), 48u);
    EXPECT_EQ(sizeof(ParentMotion), 72u);
    EXPECT_EQ(sizeof(SceneEmitter), 216u);
    EXPECT_EQ(sizeof(ColliderDesc), 80u) << "ColliderDesc changed: see the comment at the top of this test";
    EXPECT_EQ(sizeof(SceneCollider), 248u);
    EXPECT_EQ(sizeof(EventSettings), 16u) << "EventSettings changed: see the comment at the top of this test";
    EXPECT_EQ(sizeof(VolumeDesc), 28u) << "VolumeDesc changed: see the comment at the top of this test";
    EXPECT_EQ(sizeof(SceneVolume), 88u);
    EXPECT_EQ(sizeof(ForceFieldDesc), 92u) << "ForceFieldDesc changed: see the comment at the top of this test";
    EXPECT_EQ(sizeof(SceneForceField), 152u);
    EXPECT_EQ(sizeof(SubEmitterDesc), 28u) << "SubEmitterDesc changed: see the comment at the top of this test";
    EXPECT_EQ(sizeof(EmitterState), 1496u) << "EmitterState changed: store the new field in snapshots";
    EXPECT_EQ(sizeof(ParticleState), 480u) << "ParticleState changed: store the new column in snapshots";
    EXPECT_EQ(sizeof(WorldState), 64u) << "WorldState changed: store the new field in snapshots";
    EXPECT_EQ(sizeof(ColliderPose), 56u) << "ColliderPose changed: store the new field in snapshots";
}

}  // namespace
}  // namespace mote

namespace mote::io::detail {
namespace {

template <typename E>
void expect_core_names(std::size_t count) {
    ASSERT_EQ(enum_count<E>(), count);
    for (std::size_t k = 0; k < count; ++k) EXPECT_EQ(enum_name(static_cast<E>(k)), to_string(static_cast<E>(k)));
}

TEST(Layout, EnumNamesInFilesAreTheCoresNames) {
    expect_core_names<UpdateMode>(3);
    expect_core_names<BoundsMethod>(2);
    expect_core_names<SolverKind>(2);
    expect_core_names<CollisionScheme>(2);
    expect_core_names<ColliderShape>(6);
    expect_core_names<VolumeKind>(2);
    expect_core_names<VolumeShape>(3);
    expect_core_names<ForceFieldKind>(5);
    expect_core_names<FieldVolume>(4);
    expect_core_names<FieldFalloff>(3);
    expect_core_names<SubEmitterTrigger>(3);
}

}  // namespace
}  // namespace mote::io::detail
