// Determinism: the same scene and seed give the same bits; another seed differs.

#include <gtest/gtest.h>

#include "mote/thread_pool.hpp"

#include "simd.hpp"
#include "test_support.hpp"

namespace mote {
namespace {

// A scene that uses every random attribute and every phase.
EmitterDesc busy(std::uint64_t seed) {
    EmitterDesc d;
    d.seed = seed;
    d.spawning.mode = SpawnMode::flow;
    d.spawning.rate = 400.0f;
    d.spawning.max_particles = 600;
    d.instantiation.lifetime = {Lifetime::Mode::random, 1.0f, 0.5f, 2.0f};
    d.instantiation.shape.type = ShapeType::hollow_sphere;
    d.instantiation.velocity.mode = InitialVelocity::Mode::per_axis;
    d.physics.collider.type = ColliderType::sphere;
    d.physics.collider.inter_collisions = true;
    d.physics.collider.radius = FloatValue::random(0.03f, 0.08f);
    d.physics.collider.mass = FloatValue::random(0.5f, 2.0f);
    d.physics.collider.restitution = FloatValue::random(0.2f, 0.9f);
    d.physics.boundary.type = BoundaryType::box;
    d.physics.boundary.box_min = vec3{-1.0f};
    d.physics.boundary.box_max = vec3{1.0f};
    return d;
}

std::uint64_t run_hash(std::uint64_t seed, int frames) {
    World world;
    const auto desc = std::make_shared<EmitterDesc>(busy(seed));
    const EmitterId a = world.create_emitter(desc);
    const EmitterId b = world.create_emitter(desc, {vec3{0.3f, 0, 0}, quat{1, 0, 0, 0}});
    world.play();
    for (int i = 0; i < frames; ++i) {
        world.set_velocity(a, {float(i % 7), 0, 0});
        world.set_transform(b, {vec3{0.3f, 0.001f * float(i), 0}, quat{1, 0, 0, 0}});
        world.step(1.0f / 50.0f);
    }
    return world.state_hash();
}

// Thirty small effects and one large one: the world runs the small ones side
// by side, one per thread, and the large one across the threads.
std::uint64_t many_emitters_hash(WorldDesc w) {
    World world(w);
    std::vector<EmitterId> ids;
    for (int k = 0; k < 30; ++k) {
        ids.push_back(world.create_emitter(std::make_shared<EmitterDesc>(busy(std::uint64_t(k) + 1)),
                                           {vec3{3.0f * float(k % 6), 0, 3.0f * float(k / 6)}, quat{1, 0, 0, 0}}));
    }
    EmitterDesc large = busy(99);
    large.spawning.rate = 40000.0f;
    large.spawning.max_particles = 20000;
    large.instantiation.lifetime = {Lifetime::Mode::infinite, 1.0f, 1.0f, 1.0f};
    large.physics.boundary.box_min = vec3{-3.0f};
    large.physics.boundary.box_max = vec3{3.0f};
    ids.push_back(world.create_emitter(std::make_shared<EmitterDesc>(large)));
    world.play();
    for (int i = 0; i < 40; ++i) world.step(1.0f / 60.0f);
    EXPECT_GE(world.stats(ids.back()).alive, 16384u);  // large enough to be run across the threads
    return world.state_hash();
}

// Runs the ranges backwards: a result that depended on the order would show.
class BackwardsTasks final : public TaskSystem {
public:
    std::uint32_t worker_count() const override { return 3; }
    void run(std::uint32_t range_count, RangeTask task, void* context) override {
        for (std::uint32_t r = range_count; r-- > 0;) task(context, r, r % 3);
    }
};

TEST(Determinism, ManyEmittersSameBitsWithAnyNumberOfThreads) {
    WorldDesc one;
    const std::uint64_t expected = many_emitters_hash(one);
    for (std::uint32_t threads : {2u, 8u}) {
        WorldDesc w;
        w.threads = threads;
        EXPECT_EQ(many_emitters_hash(w), expected) << threads << " threads";
    }
    BackwardsTasks backwards;
    WorldDesc host;
    host.tasks = &backwards;
    EXPECT_EQ(many_emitters_hash(host), expected) << "ranges run backwards";
}

// Every boundary shape and effect, with and without random lifetimes and
// radii, free and colliding: the kernels compiled for SSE2 and for AVX2 must agree.
std::uint64_t simd_scene_hash(BoundaryType shape, BoundaryEffect effect, bool random_columns, bool inter) {
    World world;
    EmitterDesc d = busy(17);
    d.physics.collider.inter_collisions = inter;
    d.physics.collider.type = random_columns || inter ? ColliderType::sphere : ColliderType::point;
    if (!random_columns) {
        d.instantiation.lifetime = {Lifetime::Mode::infinite, 1.0f, 1.0f, 1.0f};
        d.physics.collider.radius = FloatValue::fixed(0.05f);
        d.physics.collider.mass = FloatValue::fixed(1.0f);
    }
    d.physics.boundary.type = shape;
    d.physics.boundary.effect = effect;
    d.physics.boundary.restitution = 0.7f;
    d.spawning.rate = inter ? 2000.0f : 20000.0f;
    d.spawning.max_particles = inter ? 600 : 3000;
    world.create_emitter(std::make_shared<EmitterDesc>(d));
    world.play();
    for (int i = 0; i < 90; ++i) world.step(1.0f / 60.0f);
    return world.state_hash();
}

TEST(Determinism, SameBitsWithSse2AndAvx2Kernels) {
    if (detail::simd() != detail::Simd::avx2) GTEST_SKIP() << "this CPU has no AVX2";
    for (BoundaryType shape : {BoundaryType::none, BoundaryType::plane, BoundaryType::box, BoundaryType::sphere}) {
        for (BoundaryEffect effect : {BoundaryEffect::contain, BoundaryEffect::kill}) {
            for (bool random_columns : {false, true}) {
                for (bool inter : {false, true}) {
                    const std::uint64_t avx2 = simd_scene_hash(shape, effect, random_columns, inter);
                    detail::force_simd(detail::Simd::sse2);
                    ASSERT_EQ(detail::simd(), detail::Simd::sse2);
                    const std::uint64_t sse2 = simd_scene_hash(shape, effect, random_columns, inter);
                    detail::force_simd(std::nullopt);
                    EXPECT_EQ(sse2, avx2) << "boundary " << int(shape) << ", effect " << int(effect)
                                          << ", random columns " << random_columns << ", inter " << inter;
                }
            }
        }
    }
    const std::uint64_t avx2 = run_hash(7, 120);
    detail::force_simd(detail::Simd::sse2);
    const std::uint64_t sse2 = run_hash(7, 120);
    detail::force_simd(std::nullopt);
    EXPECT_EQ(sse2, avx2) << "two emitters, moved";
}

TEST(Determinism, SameSeedSameBits) { EXPECT_EQ(run_hash(42, 200), run_hash(42, 200)); }

TEST(Determinism, AnotherSeedAnotherState) { EXPECT_NE(run_hash(42, 200), run_hash(43, 200)); }

TEST(Determinism, HashSeesEveryStep) { EXPECT_NE(run_hash(42, 200), run_hash(42, 201)); }

TEST(Determinism, InstancesSharingADescDrawDifferentParticles) {
    World world;
    const auto desc = std::make_shared<EmitterDesc>(busy(5));
    const EmitterId a = world.create_emitter(desc);
    const EmitterId b = world.create_emitter(desc);
    world.play();
    world.step(0.1f);
    const ParticleView pa = world.particles(a), pb = world.particles(b);
    ASSERT_GT(pa.size(), 0u);
    ASSERT_EQ(pa.size(), pb.size());
    EXPECT_NE(pa.position(0), pb.position(0));
    EXPECT_EQ(desc.use_count(), 3);  // the test's and one per instance
}

TEST(Determinism, CapturedStateResumesBitForBit) {
    World straight;
    const auto desc = std::make_shared<EmitterDesc>(busy(9));
    straight.create_emitter(desc);
    straight.play();
    for (int i = 0; i < 100; ++i) straight.step(1.0f / 60.0f);
    const WorldState half = straight.capture_state();
    for (int i = 0; i < 100; ++i) straight.step(1.0f / 60.0f);

    World resumed;
    ASSERT_TRUE(resumed.restore_state(half).empty());
    for (int i = 0; i < 100; ++i) resumed.step(1.0f / 60.0f);
    EXPECT_EQ(resumed.state_hash(), straight.state_hash());
}

}  // namespace
}  // namespace mote
