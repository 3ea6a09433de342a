#include "testing_grounds.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace mote::bench {
namespace {

using json = nlohmann::json;

vec3 to_vec3(const json& j) { return {j.at(0).get<float>(), j.at(1).get<float>(), j.at(2).get<float>()}; }

// Thesis Table 9, release: the better of "default" and "DOD" for each simulation.
std::uint32_t thesis_count(bool inter, const std::string& collider, const std::string& boundary) {
    struct Row {
        bool inter;
        const char* collider;
        const char* boundary;
        std::uint32_t particles;
    };
    static const Row rows[] = {
        {false, "point", "plane", 340'800},  {false, "point", "sphere", 419'066},  {false, "point", "aabb", 417'200},
        {false, "sphere", "plane", 295'133}, {false, "sphere", "sphere", 383'600}, {false, "sphere", "aabb", 375'066},
        {true, "point", "plane", 1'980},     {true, "point", "sphere", 1'776},     {true, "point", "aabb", 1'960},
        {true, "sphere", "plane", 1'920},    {true, "sphere", "sphere", 1'988},    {true, "sphere", "aabb", 1'968},
    };
    for (const Row& r : rows) {
        if (r.inter == inter && collider == r.collider && boundary == r.boundary) return r.particles;
    }
    return 0;
}

GroundConfig parse_config(const json& c) {
    GroundConfig g;
    g.id = c.at("id").get<int>();
    g.name = c.at("name").get<std::string>();
    g.inter_collisions = c.at("inter_collisions").get<bool>();

    EmitterDesc& d = g.emitter;
    const json& collider = c.at("collider");
    g.collider = collider.at("type").get<std::string>();
    d.physics.collider.type = g.collider == "sphere" ? ColliderType::sphere : ColliderType::point;
    d.physics.collider.mass = FloatValue::fixed(collider.at("mass").get<float>());
    if (d.physics.collider.type == ColliderType::sphere) {
        d.physics.collider.radius = FloatValue::fixed(collider.at("radius").get<float>());
    }
    d.physics.collider.restitution = FloatValue::fixed(collider.at("restitution").get<float>());
    d.physics.collider.point_contact_distance = collider.at("point_contact_distance").get<float>();
    d.physics.collider.inter_collisions = g.inter_collisions;

    const json& boundary = c.at("boundary");
    g.boundary = boundary.at("type").get<std::string>();
    Boundary& b = d.physics.boundary;
    b.effect = boundary.at("effect").get<std::string>() == "kill" ? BoundaryEffect::kill : BoundaryEffect::contain;
    b.restitution = boundary.at("restitution").get<float>();
    if (g.boundary == "plane") {
        b.type = BoundaryType::plane;
        b.plane_normal = to_vec3(boundary.at("plane").at("normal"));
        b.plane_distance = boundary.at("plane").at("distance").get<float>();
    } else if (g.boundary == "sphere") {
        b.type = BoundaryType::sphere;
        b.sphere_center = to_vec3(boundary.at("sphere").at("center"));
        b.sphere_radius = boundary.at("sphere").at("radius").get<float>();
    } else if (g.boundary == "aabb") {
        b.type = BoundaryType::box;
        b.box_min = to_vec3(boundary.at("aabb").at("min"));
        b.box_max = to_vec3(boundary.at("aabb").at("max"));
    } else {
        throw std::runtime_error("boundary.type: must be plane, sphere or aabb, got " + g.boundary);
    }

    const json& emitter = c.at("emitter");
    d.spawning.mode = SpawnMode::flow;
    d.spawning.rate = emitter.at("spawn_frequency_hz").get<float>();
    d.spawning.max_particles = emitter.at("max_particles").get<std::uint32_t>();
    const json& shape = emitter.at("shape");
    if (shape.at("type").get<std::string>() != "circle") throw std::runtime_error("emitter.shape.type: must be circle");
    d.instantiation.shape.type = shape.value("placement", "disc") == "disc" ? ShapeType::circle : ShapeType::ring;
    d.instantiation.shape.position = to_vec3(shape.at("center"));
    d.instantiation.shape.normal = to_vec3(shape.at("normal"));
    d.instantiation.shape.radius = shape.at("radius").get<float>();
    d.instantiation.shape.ring_width = 0.0f;
    const vec3 vmin = to_vec3(emitter.at("initial_velocity_min")), vmax = to_vec3(emitter.at("initial_velocity_max"));
    if (vmin == vmax) {
        d.instantiation.velocity.mode = vmin == vec3{0.0f} ? InitialVelocity::Mode::none : InitialVelocity::Mode::fixed;
        d.instantiation.velocity.fixed = vmin;
    } else {
        d.instantiation.velocity.mode = InitialVelocity::Mode::per_axis;
        auto axis = [](float lo, float hi) { return lo == hi ? FloatValue::fixed(lo) : FloatValue::random(lo, hi); };
        d.instantiation.velocity.per_axis = {axis(vmin.x, vmax.x), axis(vmin.y, vmax.y), axis(vmin.z, vmax.z)};
    }
    if (emitter.at("particle_lifetime_s").is_null()) {
        d.instantiation.lifetime.mode = Lifetime::Mode::infinite;
    } else {
        d.instantiation.lifetime = {Lifetime::Mode::fixed, emitter.at("particle_lifetime_s").get<float>(), 1.0f, 2.0f};
    }
    d.playback.loop = true;

    const json& forces = c.at("external_forces");
    const float g_magnitude = forces.at("gravity").get<float>();
    const vec3 g_direction = to_vec3(forces.at("gravity_direction"));
    const vec3 wind = to_vec3(forces.at("wind"));
    if (g_direction == vec3{0.0f, -1.0f, 0.0f}) {
        d.physics.forces.gravity = g_magnitude;
        d.physics.forces.wind = wind;
        d.physics.forces.mode = wind == vec3{0.0f} ? ForceMode::gravity : ForceMode::gravity_and_wind;
    } else {  // gravity along another axis: Mote's gravity is along -y, so it becomes wind
        d.physics.forces.wind = wind + g_magnitude * g_direction;
        d.physics.forces.mode = ForceMode::wind;
    }
    d.seed = c.at("seed").get<std::uint64_t>();

    const json& update = c.at("update");
    if (update.at("mode").get<std::string>() != "fixed_time_step")
        throw std::runtime_error("update.mode: must be fixed_time_step");
    g.world.update_mode = UpdateMode::fixed_time_step;
    g.world.fixed_dt = update.at("fixed_dt_s").get<float>();
    g.world.max_substeps = std::max(1u, update.at("steps_per_frame").get<std::uint32_t>());

    const json& stop = c.at("stop");
    g.budget_s = stop.at("update_budget_s").get<double>();
    g.consecutive_over_budget = stop.at("consecutive_over_budget").get<int>();
    g.max_particles = stop.at("max_particles").get<std::uint32_t>();
    g.thesis_particles = thesis_count(g.inter_collisions, g.collider, g.boundary);

    const std::vector<Problem> problems = validate(d, "emitter");
    if (!problems.empty()) throw std::runtime_error(problems.front().message());
    return g;
}

}  // namespace

std::vector<GroundConfig> load_testing_grounds(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error(path + ": cannot open");
    json root;
    try {
        root = json::parse(in);
    } catch (const json::exception& e) {
        throw std::runtime_error(path + ": " + e.what());
    }
    if (root.value("format", "") != "mote.testing-grounds") {
        throw std::runtime_error(path + ": format: must be \"mote.testing-grounds\"");
    }
    std::vector<GroundConfig> configs;
    const json& list = root.at("configs");
    for (std::size_t k = 0; k < list.size(); ++k) {
        try {
            configs.push_back(parse_config(list[k]));
        } catch (const std::exception& e) {
            throw std::runtime_error(path + ": configs[" + std::to_string(k) + "]: " + e.what());
        }
    }
    return configs;
}

GroundResult run_ground(const GroundConfig& config, const GroundOptions& options) {
    using Clock = std::chrono::steady_clock;
    World world(config.world);
    const EmitterId id = world.create_emitter(std::make_shared<EmitterDesc>(config.emitter));
    world.play();

    GroundResult r;
    r.id = config.id;
    r.name = config.name;
    r.inter_collisions = config.inter_collisions;
    r.collider = config.collider;
    r.boundary = config.boundary;
    r.thesis_particles = config.thesis_particles;
    const double budget_ms = options.budget_ms;
    int over_in_a_row = 0;
    std::vector<double> recent;
    const Clock::time_point start = Clock::now();
    Clock::time_point last_report = start;
    for (;;) {
        const Clock::time_point t0 = Clock::now();
        world.step(config.world.fixed_dt);
        const Clock::time_point t1 = Clock::now();
        const double ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
        const EmitterStats& s = world.stats(id);
        ++r.updates;
        r.particles = s.alive;
        r.inter_collisions_last = s.inter_collisions;
        r.boundary_collisions_last = s.boundary_collisions;
        r.last_update_ms = ms;
        recent.push_back(ms);
        if (recent.size() > 60) recent.erase(recent.begin());
        // One slow update may be the machine, not the solver: the run ends
        // only after `consecutive_over_budget` updates in a row over budget.
        over_in_a_row = ms > budget_ms ? over_in_a_row + 1 : 0;
        r.wall_seconds = std::chrono::duration<double>(t1 - start).count();
        if (over_in_a_row >= config.consecutive_over_budget) {
            r.stop_reason = "budget";
            break;
        }
        if (s.alive >= config.max_particles) {
            r.stop_reason = "max_particles";
            break;
        }
        if (r.wall_seconds > options.time_limit_s) {
            r.stop_reason = "time_limit";
            break;
        }
        if (options.progress && std::chrono::duration<double>(t1 - last_report).count() > 5.0) {
            std::fprintf(stderr, "  %s: %u particles, %.2f ms per update\n", config.name.c_str(), s.alive, ms);
            last_report = t1;
        }
    }
    std::vector<double> sorted = recent;
    std::sort(sorted.begin(), sorted.end());
    r.median_last_second_ms = sorted.empty() ? 0.0 : sorted[sorted.size() / 2];
    return r;
}

}  // namespace mote::bench
