// A warmed-up world steps without touching the heap: once its pools, grids,
// pair lists and batches have grown to the scene, World::step allocates
// nothing, counted with a replacing operator new (every form Mote's code can
// reach: plain and aligned). Its own executable, so the replacement covers no
// other test.

#include <atomic>
#include <cstdlib>
#include <new>

#include <gtest/gtest.h>

#include "test_support.hpp"

// AddressSanitizer and ThreadSanitizer bring their own operator new and
// delete in every form; replacing only some of them would pair their
// allocations with our frees, so their builds count nothing (and the test
// says so).
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define MOTE_COUNT_ALLOCATIONS 0
#else
#define MOTE_COUNT_ALLOCATIONS 1
#endif

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
}  // namespace

#if MOTE_COUNT_ALLOCATIONS
namespace {
void count() {
    if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

// The other forms of new (nothrow, arrays) call these two, so every pair
// matches; GCC cannot see that and warns that free meets memory from new.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif

void* operator new(std::size_t size) {
    count();
    if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
    throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

void* operator new(std::size_t size, std::align_val_t align) {
    count();
    const auto a = static_cast<std::size_t>(align);
    if (void* p = std::aligned_alloc(a, (size + a - 1) / a * a)) return p;
    throw std::bad_alloc();
}
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
#endif

namespace mote {
namespace {

// The example fountain's emitter: 600 spheres a second living 4-6 s, with
// inter-collisions in a box, so after 7 s it is in its steady state.
EmitterDesc fountain() {
    EmitterDesc d;
    d.spawning.max_particles = 3000;
    d.spawning.mode = SpawnMode::flow;
    d.spawning.rate = 600.0f;
    d.instantiation.lifetime = {Lifetime::Mode::random, 5.0f, 4.0f, 6.0f};
    d.instantiation.shape.type = ShapeType::circle;
    d.instantiation.shape.radius = 0.15f;
    d.instantiation.velocity.mode = InitialVelocity::Mode::per_axis;
    d.instantiation.velocity.per_axis = {FloatValue::random(-1.2f, 1.2f), FloatValue::random(6.0f, 8.0f),
                                         FloatValue::random(-1.2f, 1.2f)};
    d.physics.forces.mode = ForceMode::gravity;
    d.physics.boundary.type = BoundaryType::box;
    d.physics.boundary.box_min = {-2.0f, 0.0f, -2.0f};
    d.physics.boundary.box_max = {2.0f, 4.0f, 2.0f};
    d.physics.boundary.restitution = 0.6f;
    d.physics.collider.type = ColliderType::sphere;
    d.physics.collider.radius = FloatValue::random(0.03f, 0.05f);
    d.physics.collider.mass = FloatValue::random(0.5f, 2.0f);
    d.physics.collider.inter_collisions = true;
    return d;
}

// Rain: points without inter-collisions dying in a kill sphere.
EmitterDesc rain() {
    EmitterDesc d;
    d.spawning.max_particles = 5000;
    d.spawning.rate = 1500.0f;
    d.instantiation.lifetime = {Lifetime::Mode::fixed, 3.0f, 1.0f, 2.0f};
    d.instantiation.shape.type = ShapeType::box;
    d.instantiation.shape.position = {0.0f, 5.0f, 0.0f};
    d.instantiation.shape.box_size = {8.0f, 0.5f, 8.0f};
    d.physics.forces.mode = ForceMode::gravity;
    d.physics.boundary.type = BoundaryType::sphere;
    d.physics.boundary.effect = BoundaryEffect::kill;
    d.physics.boundary.sphere_radius = 5.5f;
    d.physics.collider.type = ColliderType::point;
    return d;
}

// Version 7's spawning: a cone along its side with randomize and spherize,
// a burst list with random counts; a tetrahedron mesh's surface.
EmitterDesc torch() {
    EmitterDesc d;
    d.spawning.max_particles = 2000;
    d.spawning.rate = 200.0f;
    Burst b;
    b.count_min = 5, b.count_max = 20, b.cycles = 0, b.interval = 0.25f, b.probability = 0.7f;
    d.spawning.bursts = {b};
    d.playback.duration = 2.0f;
    d.instantiation.lifetime = {Lifetime::Mode::fixed, 1.0f, 1.0f, 2.0f};
    d.instantiation.shape.type = ShapeType::cone;
    d.instantiation.velocity.mode = InitialVelocity::Mode::along_shape;
    d.instantiation.velocity.randomize = 0.3f;
    d.instantiation.velocity.spherize = 0.2f;
    d.spawning.rate_over_distance = 5.0f;
    return d;
}

EmitterDesc mesh_sparks() {
    EmitterDesc d;
    d.spawning.max_particles = 2000;
    d.spawning.rate = 300.0f;
    d.instantiation.lifetime = {Lifetime::Mode::fixed, 1.0f, 1.0f, 2.0f};
    auto mesh = std::make_shared<SpawnMesh>();
    mesh->vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    mesh->indices = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
    d.instantiation.shape.type = ShapeType::mesh;
    d.instantiation.shape.emit_from = EmitFrom::volume;
    d.instantiation.shape.mesh.geometry = mesh;
    d.instantiation.velocity.mode = InitialVelocity::Mode::along_shape;
    return d;
}

long allocations_in_warm_steps(const std::vector<EmitterDesc>& descs, std::uint32_t threads, int copies,
                               bool colliders = false, bool events = false, int warm_frames = 720,
                               std::uint32_t group = 0, TraceRecorder* trace = nullptr) {
    WorldDesc w;
    w.threads = threads;
    World world(w);
    if (events) {  // a kill and a trigger volume in every copy's way
        for (int k = 0; k < copies; ++k) {
            VolumeDesc kill;
            kill.kind = VolumeKind::kill;
            world.create_volume(kill, {{12.0f * float(k) - 1.0f, 1.0f, 0.0f}, quat{1.0f, 0.0f, 0.0f, 0.0f}});
            VolumeDesc trigger;
            trigger.shape = VolumeShape::sphere;
            world.create_volume(trigger, {{12.0f * float(k) + 0.5f, 2.0f, 0.0f}, quat{1.0f, 0.0f, 0.0f, 0.0f}});
        }
    }
    if (colliders) {  // a ball and a capsule in every copy's way, and a floor: the contacts' scratch
        for (int k = 0; k < copies; ++k) {
            ColliderDesc ball;
            ball.shape = ColliderShape::sphere;
            world.create_collider(ball, {{12.0f * float(k), 1.0f, 0.0f}, quat{1.0f, 0.0f, 0.0f, 0.0f}});
            ColliderDesc capsule;
            capsule.shape = ColliderShape::capsule;
            capsule.radius = 0.2f;
            world.create_collider(capsule, {{12.0f * float(k) + 1.0f, 0.5f, 0.5f}, quat{1.0f, 0.0f, 0.0f, 0.0f}});
            // A bumpy heightfield and a one-triangle roof in the rain beside the fountain's box:
            // their queries allocate nothing either. (Inside the box, the piles on them reach new
            // peaks of pairs in the counted frames: the solver's lists grow, which is no query's doing.)
            std::vector<float> heights(8 * 8);
            for (std::size_t s = 0; s < heights.size(); ++s) heights[s] = 0.1f * float(s % 3);
            ColliderDesc terrain;
            terrain.shape = ColliderShape::heightfield;
            terrain.heightfield = make_heightfield(8, 8, 0.5f, 0.5f, heights);
            world.create_collider(terrain, {{12.0f * float(k) + 4.0f, 0.5f, 0.0f}, quat{1.0f, 0.0f, 0.0f, 0.0f}});
            ColliderDesc roof;
            roof.shape = ColliderShape::mesh;
            roof.mesh = make_triangle_mesh({{-1.0f, 0.0f, -1.0f}, {1.0f, 0.0f, -1.0f}, {0.0f, 0.5f, 1.0f}}, {0, 1, 2});
            world.create_collider(roof, {{12.0f * float(k), 1.5f, 3.5f}, quat{1.0f, 0.0f, 0.0f, 0.0f}});
        }
        ColliderDesc floor;
        floor.shape = ColliderShape::plane;
        world.create_collider(floor, {{0.0f, 0.2f, 0.0f}, quat{1.0f, 0.0f, 0.0f, 0.0f}});
    }
    for (int k = 0; k < copies; ++k) {
        for (const EmitterDesc& d : descs) {
            EmitterDesc shifted = d;
            if (events) shifted.events.hits = shifted.events.deaths = shifted.events.triggers = true;
            shifted.events.contacts = events;
            if (shifted.physics.collider.inter_collisions) shifted.physics.collider.collision_group = group;
            const vec3 offset{12.0f * float(k), 0.0f, 0.0f};
            shifted.physics.boundary.box_min += offset, shifted.physics.boundary.box_max += offset;
            shifted.physics.boundary.sphere_center += offset;
            Transform t;
            t.position = offset;
            world.play(world.create_emitter(std::make_shared<EmitterDesc>(shifted), t));
        }
    }
    test::run(world, warm_frames, 1.0f / 60.0f);  // 12 s: two lifetimes past the first deaths, in the steady state
    if (trace != nullptr) world.start_trace(*trace);
    allocations = 0;
    counting = true;
    test::run(world, 60, 1.0f / 60.0f);
    counting = false;
    return allocations.load();
}

TEST(WarmStep, AllocatesNothing) {
    if (!MOTE_COUNT_ALLOCATIONS) GTEST_SKIP() << "a sanitizer replaces operator new: nothing is counted";
    for (const std::uint32_t threads : {1u, 2u}) {
        EXPECT_EQ(allocations_in_warm_steps({fountain()}, threads, 1), 0) << "the fountain, threads " << threads;
        EXPECT_EQ(allocations_in_warm_steps({rain()}, threads, 1), 0) << "rain, threads " << threads;
        EXPECT_EQ(allocations_in_warm_steps({torch(), mesh_sparks()}, threads, 2, false, false, 240), 0)
            << "cone, bursts and a mesh shape, threads " << threads;
        // Small emitters side by side on the threads, each with its own solver.
        EXPECT_EQ(allocations_in_warm_steps({fountain(), rain()}, threads, 4), 0) << "4 of each, threads " << threads;
        // World colliders, met by both update paths (the fountain's inter-collisions, the rain's free pass).
        EXPECT_EQ(allocations_in_warm_steps({fountain(), rain()}, threads, 2, true), 0)
            << "with colliders, threads " << threads;
        // Every kind of event on, with kill and trigger volumes.
        // The piles that friction holds on the colliders, and that the volumes
        // thin, reach their steady state later: the pair lists' last peak
        // comes after 12 s (a peak grows them, as it must), so warm for 20 s.
        EXPECT_EQ(allocations_in_warm_steps({fountain(), rain()}, threads, 2, true, true, 1200), 0)
            << "with events, threads " << threads;
        // The fountains of the copies in one collision group, with contact events.
        EXPECT_EQ(allocations_in_warm_steps({fountain(), rain()}, threads, 2, false, true, 1200, 1), 0)
            << "a collision group, threads " << threads;
    }
}

// Version 7's forces: the emitter's own fields of every kind, drag, limit
// velocity and velocity over lifetime, and a world field, on both update
// paths (the rain's free pass, the fountain's substeps).
TEST(WarmStep, ForcesAllocateNothing) {
    if (!MOTE_COUNT_ALLOCATIONS) GTEST_SKIP() << "a sanitizer replaces operator new: nothing is counted";
    for (const std::uint32_t threads : {1u, 2u}) {
        WorldDesc w;
        w.threads = threads;
        World world(w);
        ForceFieldDesc wind;
        wind.kind = ForceFieldKind::directional;
        wind.volume = FieldVolume::box;
        world.create_force_field(wind, {{0.0f, 2.0f, 0.0f}, quat{1.0f, 0.0f, 0.0f, 0.0f}});
        for (EmitterDesc d : {fountain(), rain()}) {
            Forces& f = d.physics.forces;
            f.drag = {0.2f, 0.05f, true};
            for (const ForceFieldKind kind :
                 {ForceFieldKind::directional, ForceFieldKind::vortex, ForceFieldKind::attractor,
                  ForceFieldKind::turbulence, ForceFieldKind::drag}) {
                ForceFieldDesc field;
                field.kind = kind;
                field.strength = 0.5f;
                field.volume = FieldVolume::sphere;
                field.radius = 3.0f;
                field.falloff = FieldFalloff::smooth;
                f.fields.push_back(field);
            }
            f.limit_velocity.enabled = true;
            f.limit_velocity.over_lifetime.keys = {{0.0f, 2.0f}, {1.0f, 1.0f}};
            f.velocity_over_lifetime.enabled = true;
            f.velocity_over_lifetime.linear = {0.1f, 0.0f, 0.0f};
            world.play(world.create_emitter(std::make_shared<EmitterDesc>(d)));
        }
        test::run(world, 720, 1.0f / 60.0f);
        allocations = 0;
        counting = true;
        test::run(world, 60, 1.0f / 60.0f);
        counting = false;
        EXPECT_EQ(allocations.load(), 0) << "threads " << threads;
    }
}

// A trace into a recorder with room for it allocates nothing either: the jobs
// leave their times in their own instances, the step's thread appends them.
TEST(WarmStep, TracedAllocatesNothing) {
    if (!MOTE_COUNT_ALLOCATIONS) GTEST_SKIP() << "a sanitizer replaces operator new: nothing is counted";
    for (const std::uint32_t threads : {1u, 2u}) {
        TraceRecorder small_jobs(1 << 16);
        EXPECT_EQ(allocations_in_warm_steps({fountain(), rain()}, threads, 4, true, false, 720, 0, &small_jobs), 0)
            << "4 of each with colliders, threads " << threads;
        EXPECT_EQ(small_jobs.steps(), 60u);
    }
    TraceRecorder group(1 << 16);
    EXPECT_EQ(allocations_in_warm_steps({fountain(), rain()}, 2, 2, false, true, 1200, 1, &group), 0)
        << "a collision group";
    EXPECT_GT(group.slices().size(), 60u * 4u * 7u);
}

// Version 7's columns move with every reorder and removal, and the spin's
// pass writes in place: a spinning, sized, tinted fountain allocates nothing.
TEST(WarmStep, InitialValuesAllocateNothing) {
    if (!MOTE_COUNT_ALLOCATIONS) GTEST_SKIP() << "a sanitizer replaces operator new: nothing is counted";
    EmitterDesc d = fountain();
    d.instantiation.rotation.enabled = true;
    d.instantiation.rotation.angle = FloatValue::random(0.0f, 6.0f);
    d.instantiation.rotation.angular_velocity = FloatValue::random(-3.0f, 3.0f);
    d.instantiation.rotation.over_lifetime.keys = {{0.0f, 1.0f}, {1.0f, 0.0f}};
    d.instantiation.size.enabled = true;
    d.instantiation.size.value = FloatValue::random(0.5f, 2.0f);
    d.instantiation.color.enabled = true;
    d.instantiation.color.max = {1.0f, 0.5f, 0.0f, 1.0f};
    EXPECT_EQ(allocations_in_warm_steps({d, rain()}, 2, 2), 0);
}

// Sub-emitters: the fountain's contacts and the rain's deaths (their events
// off: the links' own records) feed sparks that live half a second. The
// event lists, the pass's scratch and the sparks' pool reach their room in
// the warm-up; the counted steps allocate nothing.
long allocations_with_sub_emitters(std::uint32_t threads) {
    WorldDesc w;
    w.threads = threads;
    World world(w);
    const EmitterId fountain_id = world.create_emitter(std::make_shared<EmitterDesc>(fountain()));
    const EmitterId rain_id = world.create_emitter(std::make_shared<EmitterDesc>(rain()));
    EmitterDesc sparks;
    sparks.spawning.mode = SpawnMode::single;
    sparks.spawning.count = 0;
    sparks.spawning.max_particles = 40000;
    sparks.instantiation.lifetime = {Lifetime::Mode::random, 0.5f, 0.3f, 0.6f};
    sparks.instantiation.shape.type = ShapeType::sphere;
    sparks.instantiation.shape.radius = 0.05f;
    const EmitterId sparks_id = world.create_emitter(std::make_shared<EmitterDesc>(sparks));
    SubEmitterLink hit{sparks_id, {}};
    hit.settings.trigger = SubEmitterTrigger::collision;
    hit.settings.count_min = 0, hit.settings.count_max = 2, hit.settings.probability = 0.2f;
    hit.settings.max_per_parent = 6;
    SubEmitterLink death{sparks_id, {}};
    death.settings.count_min = 1, death.settings.count_max = 3;
    SubEmitterLink birth = death;
    birth.settings.trigger = SubEmitterTrigger::birth;
    EXPECT_TRUE(world.set_sub_emitters(fountain_id, {hit, death}).empty());
    EXPECT_TRUE(world.set_sub_emitters(rain_id, {death, birth}).empty());
    for (EmitterId id : world.emitters()) world.play(id);
    test::run(world, 720, 1.0f / 60.0f);
    EXPECT_GT(world.particles(sparks_id).size(), 1000u);
    allocations = 0;
    counting = true;
    test::run(world, 60, 1.0f / 60.0f);
    counting = false;
    return allocations.load();
}

TEST(WarmStep, SubEmittersAllocateNothing) {
    if (!MOTE_COUNT_ALLOCATIONS) GTEST_SKIP() << "a sanitizer replaces operator new: nothing is counted";
    for (const std::uint32_t threads : {1u, 2u}) {
        EXPECT_EQ(allocations_with_sub_emitters(threads), 0) << "threads " << threads;
    }
}

}  // namespace
}  // namespace mote
