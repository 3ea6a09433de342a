// Version 7's spawn shapes: every shape and part (emit from volume, surface,
// edge) lies where it should, spread uniformly by volume, area or length,
// with a unit direction that is the shape's normal there.

#include <algorithm>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "mote/mote.hpp"

#include "random.hpp"
#include "spawn_shape.hpp"

namespace mote {
namespace {

constexpr float kEps = 1e-4f;

std::vector<detail::ShapeSample> samples(const SpawnShape& shape, int n = 20000) {
    const detail::MeshTable table = detail::build_mesh_table(shape);
    std::vector<detail::ShapeSample> out;
    for (int i = 0; i < n; ++i) {
        const auto k = static_cast<std::uint64_t>(i);
        detail::ShapeDraws u;
        u.a = detail::random_unit(3, k, detail::RandomStream::shape_a);
        u.b = detail::random_unit(3, k, detail::RandomStream::shape_b);
        u.c = detail::random_unit(3, k, detail::RandomStream::shape_c);
        u.d = detail::random_extra(3, k, detail::ExtraStream::shape_d);
        u.key = 3, u.index = k;
        out.push_back(detail::sample_shape(shape, table, u));
    }
    return out;
}

double fraction(const std::vector<detail::ShapeSample>& points, auto&& predicate) {
    double count = 0;
    for (const detail::ShapeSample& p : points) count += predicate(p.position) ? 1 : 0;
    return count / double(points.size());
}

void expect_unit_directions(const std::vector<detail::ShapeSample>& points) {
    for (const detail::ShapeSample& p : points) ASSERT_NEAR(glm::length(p.direction), 1.0f, kEps);
}

SpawnShape shape_of(ShapeType type, EmitFrom from) {
    SpawnShape s;
    s.type = type;
    s.emit_from = from;
    return s;
}

// A unit cube centred on the origin, counter-clockwise seen from outside.
std::shared_ptr<const SpawnMesh> cube() {
    auto m = std::make_shared<SpawnMesh>();
    for (int k = 0; k < 8; ++k) m->vertices.push_back(vec3{k & 1, (k >> 1) & 1, (k >> 2) & 1} - 0.5f);
    m->indices = {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
                  2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
    return m;
}

TEST(SpawnShapes, OldShapesSampleAsBefore) {
    // Volume sampling of the shapes before version 7 is what the three-number sampler gives.
    for (ShapeType type : {ShapeType::circle, ShapeType::ring, ShapeType::sphere, ShapeType::box}) {
        SpawnShape s = shape_of(type, EmitFrom::volume);
        s.position = {1, 2, 3};
        const auto points = samples(s, 50);
        for (int i = 0; i < 50; ++i) {
            const auto k = static_cast<std::uint64_t>(i);
            const vec3 p = detail::sample_spawn_shape(s, detail::random_unit(3, k, detail::RandomStream::shape_a),
                                                      detail::random_unit(3, k, detail::RandomStream::shape_b),
                                                      detail::random_unit(3, k, detail::RandomStream::shape_c));
            EXPECT_EQ(p, points[std::size_t(i)].position);
        }
    }
}

TEST(SpawnShapes, PointAndLineFaceUpAlongTheirLength) {
    SpawnShape s = shape_of(ShapeType::line, EmitFrom::volume);
    s.line_length = 4.0f;
    s.orientation = glm::angleAxis(0.5f * std::numbers::pi_v<float>, vec3{0, 0, 1});  // x -> y, y -> -x
    const auto points = samples(s);
    for (const auto& p : points) {
        EXPECT_NEAR(p.position.x, 0.0f, kEps);
        EXPECT_NEAR(p.position.z, 0.0f, kEps);
        EXPECT_LE(std::abs(p.position.y), 2.0f + kEps);
        EXPECT_NEAR(p.direction.x, -1.0f, kEps);
    }
    EXPECT_NEAR(fraction(points, [](vec3 p) { return p.y > 1.0f; }), 0.25, 0.02);  // uniform by length
}

TEST(SpawnShapes, DiscRimsForSurfaceAndEdge) {
    for (EmitFrom from : {EmitFrom::surface, EmitFrom::edge}) {
        SpawnShape s = shape_of(ShapeType::circle, from);
        s.radius = 2.0f;
        s.normal = {0, 0, 1};
        for (const auto& p : samples(s, 2000)) {
            EXPECT_NEAR(glm::length(p.position), 2.0f, kEps);
            EXPECT_NEAR(p.direction.z, 1.0f, kEps);
        }
        // A ring's two rims by their lengths: 3.5 and 2.5 of 6.
        SpawnShape r = shape_of(ShapeType::ring, from);
        r.radius = 3.0f, r.ring_width = 1.0f;
        const auto rims = samples(r);
        for (const auto& p : rims) {
            const float d = glm::length(p.position);
            EXPECT_TRUE(std::abs(d - 3.5f) < kEps || std::abs(d - 2.5f) < kEps) << d;
        }
        EXPECT_NEAR(fraction(rims, [](vec3 p) { return glm::length(p) > 3.0f; }), 3.5 / 6.0, 0.015);
    }
}

TEST(SpawnShapes, SphereShellsWithRadialNormals) {
    for (ShapeType type : {ShapeType::sphere, ShapeType::hollow_sphere}) {
        for (EmitFrom from : {EmitFrom::volume, EmitFrom::surface, EmitFrom::edge}) {
            SpawnShape s = shape_of(type, from);
            s.radius = 2.0f;
            s.thickness = 0.5f;
            const auto points = samples(s, 5000);
            expect_unit_directions(points);
            for (const auto& p : points) {
                const float d = glm::length(p.position);
                if (from != EmitFrom::volume) {
                    EXPECT_NEAR(d, 2.0f, 1e-4f);
                }
                EXPECT_LE(d, 2.0f + kEps);
                if (d > 1e-3f) {
                    EXPECT_NEAR(glm::dot(p.direction, p.position / d), 1.0f, kEps);
                }
            }
        }
    }
}

TEST(SpawnShapes, BoxFacesByAreaWithTheirNormals) {
    SpawnShape s = shape_of(ShapeType::box, EmitFrom::surface);
    s.box_size = {1.0f, 2.0f, 4.0f};
    const auto points = samples(s, 40000);
    expect_unit_directions(points);
    const vec3 half = 0.5f * s.box_size;
    for (const auto& p : points) {
        // On the face its normal names, inside the box's other two extents.
        const int axis = std::abs(p.direction.x) > 0.5f ? 0 : std::abs(p.direction.y) > 0.5f ? 1 : 2;
        EXPECT_NEAR(p.position[axis], half[axis] * p.direction[axis], kEps);
        for (int k = 0; k < 3; ++k) EXPECT_LE(std::abs(p.position[k]), half[k] + kEps);
    }
    // The x faces hold yz = 8 of the total 2 (8 + 4 + 2) = 28, each side half of it.
    EXPECT_NEAR(fraction(points, [&](vec3 p) { return std::abs(p.x - half.x) < kEps; }), 8.0 / 28.0, 0.01);
    EXPECT_NEAR(fraction(points, [&](vec3 p) { return std::abs(p.z + half.z) < kEps; }), 2.0 / 28.0, 0.01);
}

TEST(SpawnShapes, BoxEdgesByLength) {
    SpawnShape s = shape_of(ShapeType::box, EmitFrom::edge);
    s.box_size = {1.0f, 2.0f, 4.0f};
    const auto points = samples(s, 40000);
    expect_unit_directions(points);
    const vec3 half = 0.5f * s.box_size;
    double along_z = 0;
    for (const auto& p : points) {
        int on = 0;  // coordinates at the box's faces: two on an edge
        for (int k = 0; k < 3; ++k) on += std::abs(std::abs(p.position[k]) - half[k]) < kEps ? 1 : 0;
        EXPECT_GE(on, 2);
        along_z += std::abs(std::abs(p.position.z) - half.z) > kEps ? 1 : 0;
        EXPECT_GT(glm::dot(p.direction, p.position), 0.0f);  // away from the centre
    }
    EXPECT_NEAR(along_z / double(points.size()), 4.0 / 7.0, 0.01);  // z edges hold 16 of 28 m
}

TEST(SpawnShapes, ConeVolumeSurfaceAndBaseRim) {
    SpawnShape s = shape_of(ShapeType::cone, EmitFrom::volume);
    s.radius = 1.0f;
    s.cone_angle = 0.5f;
    s.cone_length = 2.0f;
    const float slope = std::tan(s.cone_angle);
    for (EmitFrom from : {EmitFrom::volume, EmitFrom::surface, EmitFrom::edge}) {
        s.emit_from = from;
        const auto points = samples(s, 20000);
        expect_unit_directions(points);
        double low = 0;
        for (const auto& p : points) {
            const float h = p.position.y;
            const float rho = std::hypot(p.position.x, p.position.z);
            const float side = s.radius + h * slope;
            EXPECT_GE(h, -kEps);
            EXPECT_LE(h, s.cone_length + kEps);
            EXPECT_LE(rho, side + kEps);
            if (from == EmitFrom::edge) {
                EXPECT_NEAR(h, 0.0f, kEps);
            }
            if (from != EmitFrom::volume) {
                EXPECT_NEAR(rho, side, 1e-3f);
                // Along the side line: the opening angle off +y, leaning outwards.
                EXPECT_NEAR(p.direction.y, std::cos(s.cone_angle), kEps);
                EXPECT_GT(p.direction.x * p.position.x + p.direction.z * p.position.z, 0.0f);
            }
            low += h < 1.0f ? 1 : 0;
        }
        // The share below h = 1: by volume the frustum's, by area its side's.
        const float r1 = s.radius + slope, r2 = s.radius + 2.0f * slope;
        const double expected = from == EmitFrom::volume    ? (std::pow(r1, 3.0) - 1.0) / (std::pow(r2, 3.0) - 1.0)
                                : from == EmitFrom::surface ? (r1 * r1 - 1.0) / (r2 * r2 - 1.0)
                                                            : 1.0;
        EXPECT_NEAR(low / double(points.size()), expected, 0.015) << int(from);
    }
}

TEST(SpawnShapes, MeshSurfaceByAreaWithFaceNormals) {
    SpawnShape s = shape_of(ShapeType::mesh, EmitFrom::surface);
    s.mesh.geometry = cube();
    s.mesh.scale = 2.0f;
    const auto points = samples(s, 30000);
    expect_unit_directions(points);
    for (const auto& p : points) {
        // On the face its normal names (the cube's half-size is 1 at scale 2).
        const float along = glm::dot(p.position, p.direction);
        EXPECT_NEAR(along, 1.0f, kEps);
        EXPECT_LE(std::max({std::abs(p.position.x), std::abs(p.position.y), std::abs(p.position.z)}), 1.0f + kEps);
    }
    // Six faces of equal area: a sixth each.
    EXPECT_NEAR(fraction(points, [](vec3 p) { return p.y > 1.0f - kEps; }), 1.0 / 6.0, 0.01);
    // Uniform within a face too: half of the +y face lies at x < 0.
    EXPECT_NEAR(fraction(points, [](vec3 p) { return p.y > 1.0f - kEps && p.x < 0.0f; }), 1.0 / 12.0, 0.007);
}

TEST(SpawnShapes, MeshEdgesAndVolume) {
    SpawnShape s = shape_of(ShapeType::mesh, EmitFrom::edge);
    s.mesh.geometry = cube();
    s.position = {0, 5, 0};
    for (const auto& p : samples(s, 5000)) {
        const vec3 q = p.position - s.position;
        int on = 0;  // a triangle edge of the cube: two coordinates at +-0.5, or a face's diagonal
        for (int k = 0; k < 3; ++k) on += std::abs(std::abs(q[k]) - 0.5f) < kEps ? 1 : 0;
        EXPECT_GE(on, 1);
        if (on == 1) {  // a diagonal: the other two coordinates equal or opposite
            int axis = 0;
            while (std::abs(std::abs(q[axis]) - 0.5f) >= kEps) ++axis;
            const float u = q[(axis + 1) % 3], w = q[(axis + 2) % 3];
            EXPECT_NEAR(std::abs(u), std::abs(w), kEps);
        }
        EXPECT_NEAR(glm::length(p.direction), 1.0f, kEps);
    }
    s.emit_from = EmitFrom::volume;
    s.mesh.scale = 3.0f;
    const auto inside = samples(s, 20000);
    for (const auto& p : inside) {
        const vec3 q = p.position - s.position;
        EXPECT_LE(std::max({std::abs(q.x), std::abs(q.y), std::abs(q.z)}), 1.5f + kEps);
    }
    // Uniform inside: the inner half-size cube holds an eighth.
    EXPECT_NEAR(fraction(inside,
                         [&](vec3 p) {
                             const vec3 q = p - s.position;
                             return std::max({std::abs(q.x), std::abs(q.y), std::abs(q.z)}) < 0.75f;
                         }),
                0.125, 0.01);
}

TEST(SpawnShapes, MeshVolumeIsInsideAConcaveMesh) {
    // A tetrahedron fills a sixth of its bounding box: most tries miss, and
    // every accepted point is inside (x, y, z >= 0, x + y + z <= 1).
    auto m = std::make_shared<SpawnMesh>();
    m->vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    m->indices = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
    SpawnShape s = shape_of(ShapeType::mesh, EmitFrom::volume);
    s.mesh.geometry = m;
    for (const auto& p : samples(s, 5000)) {
        const vec3 q = p.position;
        EXPECT_GE(std::min({q.x, q.y, q.z}), -kEps);
        EXPECT_LE(q.x + q.y + q.z, 1.0f + kEps);
    }
}

// The velocities of a world's first particles.
std::vector<vec3> velocities(const EmitterDesc& d, int n = 4000) {
    WorldDesc w;
    w.update_mode = UpdateMode::engine_par;
    World world(w);
    EmitterDesc desc = d;
    desc.spawning.mode = SpawnMode::single;
    desc.spawning.count = static_cast<std::uint32_t>(n);
    desc.spawning.max_particles = static_cast<std::uint32_t>(n);
    desc.physics.forces.mode = ForceMode::none;
    desc.instantiation.lifetime.mode = Lifetime::Mode::infinite;
    const EmitterId id = world.create_emitter(std::make_shared<EmitterDesc>(desc));
    world.play(id);
    world.step(1e-6f);
    const ParticleView p = world.particles(id);
    std::vector<vec3> out;
    for (std::size_t i = 0; i < p.size(); ++i) out.push_back({p.vx[i], p.vy[i], p.vz[i]});
    return out;
}

EmitterDesc along_sphere(float randomize, float spherize) {
    EmitterDesc d;
    d.instantiation.shape.type = ShapeType::box;
    d.instantiation.shape.emit_from = EmitFrom::surface;
    d.instantiation.velocity.mode = InitialVelocity::Mode::along_shape;
    d.instantiation.velocity.speed = FloatValue::fixed(3.0f);
    d.instantiation.velocity.randomize = randomize;
    d.instantiation.velocity.spherize = spherize;
    return d;
}

TEST(SpawnShapes, AlongShapeIsSpeedTimesTheNormal) {
    for (const vec3& v : velocities(along_sphere(0.0f, 0.0f))) {
        EXPECT_NEAR(glm::length(v), 3.0f, 1e-4f);
        // A face normal: one axis only.
        EXPECT_NEAR(std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)}), 3.0f, 1e-4f);
    }
}

TEST(SpawnShapes, RandomizeOneSpreadsEveryWay) {
    const auto v = velocities(along_sphere(1.0f, 0.0f));
    vec3 mean{0.0f};
    double up = 0;
    for (const vec3& x : v) {
        EXPECT_NEAR(glm::length(x), 3.0f, 1e-4f);
        mean += x / 3.0f;
        up += x.y > 0.0f ? 1 : 0;
    }
    mean /= float(v.size());
    EXPECT_LT(glm::length(mean), 0.05f);  // uniform on the sphere: no mean direction
    EXPECT_NEAR(up / double(v.size()), 0.5, 0.03);
}

TEST(SpawnShapes, SpherizeOnePointsFromTheCentre) {
    EmitterDesc d = along_sphere(0.0f, 1.0f);
    d.instantiation.shape.position = {1, 2, 3};
    WorldDesc w;
    w.update_mode = UpdateMode::engine_par;
    World world(w);
    d.spawning.mode = SpawnMode::single;
    d.spawning.count = 500;
    d.physics.forces.mode = ForceMode::none;
    const EmitterId id = world.create_emitter(std::make_shared<EmitterDesc>(d));
    world.play(id);
    world.step(1e-6f);
    const ParticleView p = world.particles(id);
    ASSERT_EQ(p.size(), 500u);
    for (std::size_t i = 0; i < p.size(); ++i) {
        const vec3 out = glm::normalize(vec3{p.x[i], p.y[i], p.z[i]} - d.instantiation.shape.position);
        const vec3 v{p.vx[i], p.vy[i], p.vz[i]};
        EXPECT_NEAR(glm::dot(v / 3.0f, out), 1.0f, 1e-3f);
    }
}

TEST(SpawnShapes, RandomizeTurnsAFixedVelocityKeepingItsSpeed) {
    EmitterDesc d;
    d.instantiation.velocity.mode = InitialVelocity::Mode::fixed;
    d.instantiation.velocity.fixed = {0, 2, 0};
    for (const vec3& v : velocities(d, 100)) EXPECT_EQ(v, vec3(0, 2, 0));  // randomize 0 keeps it
    d.instantiation.velocity.randomize = 0.5f;
    double turned = 0;
    const auto v = velocities(d, 2000);
    for (const vec3& x : v) {
        EXPECT_NEAR(glm::length(x), 2.0f, 1e-4f);
        EXPECT_GT(x.y, -1e-4f);  // half-way to a random direction stays in the upper half
        turned += x.y < 1.99f ? 1 : 0;
    }
    EXPECT_GT(turned, 0.99 * double(v.size()));
}

}  // namespace
}  // namespace mote
