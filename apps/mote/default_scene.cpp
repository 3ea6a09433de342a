#include "default_scene.hpp"

namespace mote::cli {

BuiltinScene default_scene() {
    auto fountain = std::make_shared<EmitterDesc>();
    EmitterDesc& d = *fountain;
    d.spawning.mode = SpawnMode::flow;
    d.spawning.rate = 600.0f;
    d.spawning.max_particles = 3000;
    d.instantiation.lifetime = {Lifetime::Mode::random, 5.0f, 4.0f, 6.0f};
    d.instantiation.shape.type = ShapeType::circle;
    d.instantiation.shape.radius = 0.15f;
    d.instantiation.shape.position = {0.0f, 0.2f, 0.0f};
    d.instantiation.velocity.mode = InitialVelocity::Mode::per_axis;
    d.instantiation.velocity.per_axis = {FloatValue::random(-1.2f, 1.2f), FloatValue::random(6.0f, 8.0f),
                                         FloatValue::random(-1.2f, 1.2f)};
    d.physics.forces.mode = ForceMode::gravity;
    d.physics.boundary.type = BoundaryType::box;
    d.physics.boundary.box_min = {-2.0f, 0.0f, -2.0f};
    d.physics.boundary.box_max = {2.0f, 4.0f, 2.0f};
    d.physics.boundary.restitution = 0.6f;
    d.physics.collider.type = ColliderType::sphere;
    d.physics.collider.radius = FloatValue::fixed(0.04f);
    d.physics.collider.mass = FloatValue::random(0.5f, 1.5f);
    d.physics.collider.restitution = FloatValue::random(0.4f, 0.8f);
    d.physics.collider.inter_collisions = true;
    d.seed = 2021;

    BuiltinScene scene;
    scene.world.update_mode = UpdateMode::fixed_time_step;
    scene.world.fixed_dt = 1.0f / 60.0f;
    scene.emitters.push_back({"fountain", fountain, {}});
    return scene;
}

}  // namespace mote::cli
