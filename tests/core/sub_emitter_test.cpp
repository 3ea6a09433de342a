// Sub-emitters (mote/sub_emitter.hpp): counts per event for each trigger,
// probability and count draws, the per-parent cap, where the children start
// and how fast, determinism across thread counts and snapshots, and the
// links' validation.

#include <map>

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace mote {
namespace {

constexpr float kDt = 1.0f / 60.0f;

// `count` particles at once, moving at `velocity`, living `lifetime` s.
EmitterDesc shot(std::uint32_t count, float lifetime, vec3 velocity = vec3{0.0f}) {
    EmitterDesc d = test::quiet_desc();
    d.spawning.count = count;
    d.spawning.max_particles = std::max<std::uint32_t>(count, 1);
    d.instantiation.lifetime = {Lifetime::Mode::fixed, lifetime, 1.0f, 2.0f};
    if (velocity != vec3{0.0f}) {
        d.instantiation.velocity.mode = InitialVelocity::Mode::fixed;
        d.instantiation.velocity.fixed = velocity;
    }
    return d;
}

// A child that spawns nothing of its own and keeps what its parents give it.
EmitterDesc sink(std::uint32_t most = 100000) {
    EmitterDesc d = test::quiet_desc();
    d.spawning.max_particles = most;
    return d;
}

SubEmitterLink link(EmitterId child, SubEmitterTrigger trigger, std::uint32_t count_min, std::uint32_t count_max,
                    float probability = 1.0f) {
    SubEmitterLink l;
    l.child = child;
    l.settings.trigger = trigger;
    l.settings.count_min = count_min;
    l.settings.count_max = count_max;
    l.settings.probability = probability;
    return l;
}

struct Pair {
    World world;
    EmitterId parent, child;
    explicit Pair(const EmitterDesc& parent_desc, const EmitterDesc& child_desc = sink(), WorldDesc w = {}) : world(w) {
        parent = world.create_emitter(std::make_shared<EmitterDesc>(parent_desc));
        child = world.create_emitter(std::make_shared<EmitterDesc>(child_desc));
        world.play(parent);
        world.play(child);
    }
    void links(std::vector<SubEmitterLink> l) { ASSERT_TRUE(world.set_sub_emitters(parent, std::move(l)).empty()); }
    std::size_t children() const { return world.particles(child).size(); }
};

TEST(SubEmitters, DeathMakesCountPerDeath) {
    Pair p(shot(100, 0.5f));
    p.links({link(p.child, SubEmitterTrigger::death, 3, 3)});
    test::run(p.world, 20, kDt);
    EXPECT_EQ(p.children(), 0u) << "nothing has died yet";
    test::run(p.world, 20, kDt);
    EXPECT_EQ(p.world.particles(p.parent).size(), 0u);
    EXPECT_EQ(p.children(), 300u);
    EXPECT_EQ(p.world.stats(p.child).total_spawned, 300u);
    // The parent's desc records no deaths: the links' records are not the host's.
    EXPECT_TRUE(p.world.events(p.parent).deaths.empty());
    EXPECT_EQ(p.world.events(p.parent).deaths_dropped, 0u);
}

TEST(SubEmitters, HostSeesOnlyItsCapacity) {
    EmitterDesc d = shot(100, 0.5f);
    d.events.deaths = true;
    d.events.capacity = 10;
    Pair p(d);
    p.links({link(p.child, SubEmitterTrigger::death, 1, 1)});
    std::size_t seen = 0, dropped = 0;
    for (int s = 0; s < 40; ++s) {
        p.world.step(kDt);
        seen += p.world.events(p.parent).deaths.size();
        dropped += p.world.events(p.parent).deaths_dropped;
        EXPECT_LE(p.world.events(p.parent).deaths.size(), 10u);
    }
    EXPECT_EQ(seen, 10u);
    EXPECT_EQ(dropped, 90u);
    EXPECT_EQ(p.children(), 100u) << "every death feeds the link, beyond the host's capacity";
}

TEST(SubEmitters, BirthMakesCountPerBirth) {
    EmitterDesc d = test::quiet_desc();
    d.spawning.mode = SpawnMode::flow;
    d.spawning.rate = 90.0f;
    d.spawning.max_particles = 1000;
    Pair p(d);
    p.links({link(p.child, SubEmitterTrigger::birth, 2, 2)});
    test::run(p.world, 60, kDt);
    const std::size_t parents = p.world.particles(p.parent).size();
    EXPECT_GT(parents, 80u);
    EXPECT_EQ(p.children(), 2 * parents);
}

// One ball dropped on a floor collider bounces: each hit spawns the count.
EmitterDesc dropped_ball(bool host_hits) {
    EmitterDesc d = test::quiet_desc();
    d.spawning.count = 1;
    d.instantiation.shape.position = {0.0f, 1.0f, 0.0f};
    d.physics.forces.mode = ForceMode::gravity;
    d.physics.collider.type = ColliderType::sphere;
    d.physics.collider.radius = FloatValue::fixed(0.05f);
    d.physics.collider.restitution = FloatValue::fixed(0.9f);
    d.events.hits = host_hits;
    return d;
}

std::size_t hits_and_children(bool host_hits, std::size_t* children) {
    Pair p(dropped_ball(host_hits));
    ColliderDesc floor;
    floor.shape = ColliderShape::plane;
    p.world.create_collider(floor);
    p.links({link(p.child, SubEmitterTrigger::collision, 2, 2)});
    std::size_t hits = 0;
    for (int s = 0; s < 240; ++s) {
        p.world.step(kDt);
        hits += p.world.events(p.parent).hits.size();
    }
    *children = p.children();
    return hits;
}

TEST(SubEmitters, CollisionWithAColliderMakesCountPerHit) {
    std::size_t children = 0, children_quiet = 0;
    const std::size_t hits = hits_and_children(true, &children);
    EXPECT_GE(hits, 2u) << "the ball bounces";
    EXPECT_EQ(children, 2 * hits);
    EXPECT_EQ(hits_and_children(false, &children_quiet), 0u) << "the host asked for no hits";
    EXPECT_EQ(children_quiet, children) << "the link gets its hits anyway";
}

TEST(SubEmitters, MaxPerParentCapsRepeatedCollisions) {
    Pair p(dropped_ball(true));
    ColliderDesc floor;
    floor.shape = ColliderShape::plane;
    p.world.create_collider(floor);
    SubEmitterLink l = link(p.child, SubEmitterTrigger::collision, 3, 3);
    l.settings.max_per_parent = 5;
    p.links({l});
    std::size_t hits = 0;
    for (int s = 0; s < 240; ++s) {
        p.world.step(kDt);
        hits += p.world.events(p.parent).hits.size();
    }
    EXPECT_GE(hits, 3u);
    EXPECT_EQ(p.children(), 5u) << "3, then 2 of the next 3, then none";
}

TEST(SubEmitters, MaxPerParentCapsADeath) {
    Pair p(shot(50, 0.2f));
    SubEmitterLink l = link(p.child, SubEmitterTrigger::death, 10, 10);
    l.settings.max_per_parent = 4;
    p.links({l});
    test::run(p.world, 30, kDt);
    EXPECT_EQ(p.children(), 200u);
}

TEST(SubEmitters, ProbabilityOverManyEvents) {
    Pair p(shot(4000, 0.2f));
    p.links({link(p.child, SubEmitterTrigger::death, 1, 1, 0.3f)});
    test::run(p.world, 30, kDt);
    // 1200 expected, sigma = sqrt(4000 * 0.3 * 0.7) = 29: five sigmas either side.
    EXPECT_NEAR(double(p.children()), 1200.0, 145.0);
}

TEST(SubEmitters, RandomCountWithinItsRange) {
    // One parent dies per update: each update's children are one event's count.
    EmitterDesc d = test::quiet_desc();
    d.spawning.mode = SpawnMode::flow;
    d.spawning.rate = 60.0f;
    d.spawning.max_particles = 100;
    d.instantiation.lifetime = {Lifetime::Mode::fixed, 0.1f, 1.0f, 2.0f};
    d.events.deaths = true;
    Pair p(d, sink(), test::engine_par_world());
    p.links({link(p.child, SubEmitterTrigger::death, 2, 5)});
    std::map<std::size_t, int> seen;
    std::size_t deaths = 0;
    for (int s = 0; s < 2000; ++s) {
        const std::size_t before = p.children();
        p.world.step(kDt);
        const std::size_t died = p.world.events(p.parent).deaths.size(), made = p.children() - before;
        deaths += died;
        EXPECT_GE(made, 2 * died);
        EXPECT_LE(made, 5 * died);
        if (died == 1) ++seen[made];
    }
    EXPECT_GT(deaths, 1500u);
    for (std::size_t n = 2; n <= 5; ++n)
        EXPECT_GT(seen[n], 200) << "count " << n << " is drawn about a quarter of the time";
    EXPECT_EQ(seen.size(), 4u);
    EXPECT_NEAR(double(p.children()) / double(deaths), 3.5, 0.15);
}

TEST(SubEmitters, ChildRespectsItsMaxParticles) {
    Pair p(shot(100, 0.2f), sink(250));
    p.links({link(p.child, SubEmitterTrigger::death, 5, 5)});
    test::run(p.world, 30, kDt);
    EXPECT_EQ(p.children(), 250u);
}

// A parent moving at (1, 0, 0) dies at x = 0.5; the child's point shape sits
// 0.2 m above its emitter, which is elsewhere: the children start 0.2 m above
// the death, with half the parent's velocity on their own (0, 1, 0).
void check_death_position(SimulationSpace child_space) {
    EmitterDesc d = shot(1, 0.5f, {1.0f, 0.0f, 0.0f});
    d.events.deaths = true;
    EmitterDesc c = sink();
    c.space.space = child_space;
    c.instantiation.shape.position = {0.0f, 0.2f, 0.0f};
    c.instantiation.velocity.mode = InitialVelocity::Mode::fixed;
    c.instantiation.velocity.fixed = {0.0f, 1.0f, 0.0f};
    Pair p(d, c);
    const Transform away{{5.0f, 5.0f, 5.0f}, glm::angleAxis(0.7f, glm::normalize(vec3{1.0f, 2.0f, 3.0f}))};
    p.world.set_transform(p.child, away);
    SubEmitterLink l = link(p.child, SubEmitterTrigger::death, 4, 4);
    l.settings.inherit_velocity = 0.5f;
    p.links({l});
    DeathEvent death;
    for (int s = 0; s < 60 && p.children() == 0; ++s) {
        p.world.step(kDt);
        if (!p.world.events(p.parent).deaths.empty()) death = p.world.events(p.parent).deaths.front();
    }
    const ParticleView v = p.world.particles(p.child);
    ASSERT_EQ(v.size(), 4u);
    EXPECT_NEAR(death.position.x, 0.5f, 0.02f);
    const bool local = child_space == SimulationSpace::local;
    // The child's shape offset and its own velocity turn with its emitter, in either space.
    const vec3 offset = away.orientation * vec3{0.0f, 0.2f, 0.0f};
    const vec3 own = away.orientation * vec3{0.0f, 1.0f, 0.0f};
    for (std::size_t i = 0; i < v.size(); ++i) {
        vec3 at = v.position(i), vel = v.velocity(i);
        if (local) at = away.position + away.orientation * at, vel = away.orientation * vel;
        const vec3 want = death.position + offset, want_v = own + 0.5f * death.velocity;
        for (int a = 0; a < 3; ++a) {
            EXPECT_NEAR(at[a], want[a], 1e-4f) << "axis " << a;
            EXPECT_NEAR(vel[a], want_v[a], 1e-4f) << "axis " << a;
        }
    }
}

TEST(SubEmitters, ChildrenStartAtTheDeathWithInheritedVelocity) { check_death_position(SimulationSpace::global); }
TEST(SubEmitters, LocalChildrenStartAtTheDeathToo) { check_death_position(SimulationSpace::local); }

// Colliding spheres in a box (pair contacts), with collision and death
// links into two children, the second of which bursts again on death.
std::uint64_t busy_hash(std::uint32_t threads, int steps) {
    WorldDesc w;
    w.threads = threads;
    World world(w);
    const EmitterId parent = world.create_emitter(std::make_shared<EmitterDesc>(test::boxed_spheres(7, 400.0f, 800)));
    EmitterDesc sparks = sink(20000);
    sparks.instantiation.lifetime = {Lifetime::Mode::random, 0.3f, 0.2f, 0.4f};
    sparks.instantiation.shape.type = ShapeType::sphere;
    sparks.instantiation.shape.radius = 0.1f;
    const EmitterId a = world.create_emitter(std::make_shared<EmitterDesc>(sparks));
    const EmitterId b = world.create_emitter(std::make_shared<EmitterDesc>(sparks));
    const EmitterId c = world.create_emitter(std::make_shared<EmitterDesc>(sink(20000)));
    SubEmitterLink hit = link(a, SubEmitterTrigger::collision, 0, 3, 0.5f);
    hit.settings.max_per_parent = 4;
    hit.settings.inherit_velocity = 0.3f;
    EXPECT_TRUE(world.set_sub_emitters(parent, {hit, link(b, SubEmitterTrigger::death, 1, 4)}).empty());
    EXPECT_TRUE(world.set_sub_emitters(b, {link(c, SubEmitterTrigger::death, 1, 2, 0.7f)}).empty());
    for (EmitterId id : world.emitters()) world.play(id);
    test::run(world, steps, kDt);
    EXPECT_GT(world.particles(a).size(), 0u);
    EXPECT_GT(world.particles(c).size(), 0u);
    return world.state_hash();
}

TEST(SubEmitters, SameBitsForAnyThreadCount) { EXPECT_EQ(busy_hash(1, 90), busy_hash(3, 90)); }

TEST(SubEmitters, SnapshotContinuesIdentically) {
    Pair p(dropped_ball(false));
    ColliderDesc floor;
    floor.shape = ColliderShape::plane;
    p.world.create_collider(floor);
    SubEmitterLink l = link(p.child, SubEmitterTrigger::collision, 1, 3, 0.8f);
    l.settings.max_per_parent = 4;
    p.links({l});
    test::run(p.world, 40, kDt);
    const WorldState mid = p.world.capture_state();
    ASSERT_TRUE(mid.emitters[0].particles.sub_spawned.stored);
    test::run(p.world, 120, kDt);
    const std::uint64_t straight = p.world.state_hash();
    const std::size_t children = p.children();
    // Back into the same world: the links follow the instances by position.
    std::vector<EmitterId> ids;
    ASSERT_TRUE(p.world.restore_state(mid, &ids).empty());
    ASSERT_EQ(p.world.sub_emitters(ids[0]).size(), 1u);
    test::run(p.world, 120, kDt);
    EXPECT_EQ(p.world.state_hash(), straight);
    EXPECT_EQ(p.world.particles(ids[1]).size(), children);
}

TEST(SubEmitters, RefusesBadLinks) {
    World world;
    const auto make = [&] { return world.create_emitter(std::make_shared<EmitterDesc>(sink())); };
    const EmitterId a = make(), b = make(), c = make();
    EXPECT_TRUE(world.set_sub_emitters(a, {link(b, SubEmitterTrigger::death, 1, 1)}).empty());
    EXPECT_TRUE(world.set_sub_emitters(b, {link(c, SubEmitterTrigger::death, 1, 1)}).empty());
    const auto refused = [&](EmitterId parent, std::vector<SubEmitterLink> links, const std::string& path) {
        const std::vector<SubEmitterLink> before(world.sub_emitters(parent).begin(), world.sub_emitters(parent).end());
        const std::vector<Problem> problems = world.set_sub_emitters(parent, std::move(links));
        ASSERT_FALSE(problems.empty()) << path;
        EXPECT_EQ(problems.front().path, path);
        const std::span<const SubEmitterLink> after = world.sub_emitters(parent);
        EXPECT_TRUE(std::equal(before.begin(), before.end(), after.begin(), after.end())) << "nothing changed";
    };
    refused(c, {link(a, SubEmitterTrigger::death, 1, 1)}, "links[0].child");  // c -> a -> b -> c
    refused(a, {link(a, SubEmitterTrigger::birth, 1, 1)}, "links[0].child");  // itself
    refused(a, {link(b, SubEmitterTrigger::death, 3, 2)}, "links[0].settings.count_min");
    refused(a, {link(b, SubEmitterTrigger::death, 1, 1, 1.5f)}, "links[0].settings.probability");
    refused(a, std::vector<SubEmitterLink>(kMaxSubEmitters + 1, link(c, SubEmitterTrigger::death, 1, 1)), "links");
    const EmitterId gone = make();
    world.destroy_emitter(gone);
    refused(a, {link(gone, SubEmitterTrigger::death, 1, 1)}, "links[0].child");
    const std::vector<Problem> stale = world.set_sub_emitters(gone, {});
    ASSERT_EQ(stale.size(), 1u);
    EXPECT_EQ(stale.front().path, "parent");
    // Destroying a child takes it out of its parents' links.
    world.destroy_emitter(c);
    EXPECT_TRUE(world.sub_emitters(b).empty());
    EXPECT_EQ(world.set_sub_emitters(b, {link(a, SubEmitterTrigger::death, 1, 1)}).size(), 1u)
        << "b -> a -> b is still a cycle";
}

// A scene names the child; build_world resolves the name to its instance.
TEST(SubEmitters, SceneLinksByName) {
    SceneDesc scene;
    for (const char* name : {"rockets", "sparks"}) {
        SceneEmitter e;
        e.name = name;
        e.emitter = std::make_shared<EmitterDesc>(sink());
        scene.emitters.push_back(e);
    }
    scene.emitters[0].sub_emitters.push_back({"sparks", {}});
    BuiltWorld built = build_world(scene);
    ASSERT_TRUE(built.problems.empty());
    ASSERT_EQ(built.world.sub_emitters(built.ids[0]).size(), 1u);
    EXPECT_EQ(built.world.sub_emitters(built.ids[0])[0].child, built.ids[1]);

    SceneDesc unknown = scene;
    unknown.emitters[0].sub_emitters[0].emitter = "stars";
    const std::vector<Problem> missing = validate(unknown);
    ASSERT_EQ(missing.size(), 1u);
    EXPECT_EQ(missing[0].path, "emitters[0].sub_emitters[0].emitter");
    EXPECT_FALSE(build_world(unknown).problems.empty());

    SceneDesc cycle = scene;
    cycle.emitters[1].sub_emitters.push_back({"rockets", {}});
    EXPECT_EQ(validate_sub_emitters(cycle).size(), 2u) << "each link of the cycle is refused";
}

}  // namespace
}  // namespace mote

namespace mote {
namespace {

// Children of a birth take the parent's tint, size and angle when asked,
// and draw their own when not.
TEST(SubEmitters, BirthChildrenInheritColourSizeAndRotation) {
    EmitterDesc parent = shot(20, 5.0f);
    parent.instantiation.color = {true, vec4{0.2f, 0.4f, 0.6f, 1.0f}, vec4{0.8f, 0.9f, 1.0f, 1.0f}};
    parent.instantiation.size = {true, FloatValue::random(0.5f, 2.0f)};
    parent.instantiation.rotation.enabled = true;
    parent.instantiation.rotation.angle = FloatValue::random(0.0f, 6.0f);
    EmitterDesc child = sink();
    child.instantiation.color = {true, vec4{0.0f}, vec4{0.0f, 0.0f, 0.0f, 1.0f}};  // black unless inherited
    child.instantiation.size.enabled = true;
    child.instantiation.rotation.enabled = true;
    Pair p(parent, child);
    SubEmitterLink l = link(p.child, SubEmitterTrigger::birth, 2, 2);
    l.settings.inherit_color = l.settings.inherit_size = l.settings.inherit_rotation = true;
    p.links({l});
    test::run(p.world, 2, kDt);
    const ParticleView parents = p.world.particles(p.parent);
    const ParticleView children = p.world.particles(p.child);
    ASSERT_EQ(children.size(), 40u);
    std::map<std::uint32_t, std::size_t> seen;  // each child's tint is one parent's: two children each
    for (std::size_t i = 0; i < children.size(); ++i) {
        bool found = false;
        for (std::size_t j = 0; j < parents.size() && !found; ++j) {
            found = children.color[i] == parents.color[j] && children.scale[i] == parents.scale[j] &&
                    children.rotation[i] == parents.rotation[j];
            if (found) ++seen[parents.id[j]];
        }
        EXPECT_TRUE(found) << "child " << i << " took no parent's colour, size and angle";
    }
    EXPECT_EQ(seen.size(), 20u);
    for (const auto& [id, n] : seen) EXPECT_EQ(n, 2u) << "parent " << id;
}

}  // namespace
}  // namespace mote
