#include "bench_command.hpp"

#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <thread>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "mote/mote.hpp"

#include "bench/colliders.hpp"
#include "bench/emitters.hpp"
#include "bench/forces.hpp"
#include "bench/groups.hpp"
#include "bench/result_files.hpp"
#include "bench/scaling.hpp"
#include "bench/svg_chart.hpp"
#include "bench/testing_grounds.hpp"
#include "number_checks.hpp"

#ifndef MOTE_SOURCE_DIR
#define MOTE_SOURCE_DIR "."
#endif

namespace mote::cli {
namespace {

const std::string kGrounds = "mote bench testing-grounds";

struct GroundsOptions {
    std::string config = std::string(MOTE_SOURCE_DIR) + "/bench/testing-grounds.json";
    std::string solver = "grid";
    std::uint32_t threads = 1;
    std::optional<std::uint32_t> iterations;
    std::optional<std::uint32_t> substeps;
    std::string scheme = "gauss_seidel";
    double budget_ms = 1000.0 / 30.0;
    double time_limit_s = 900.0;
    std::string json_path;
    std::string chart_path;
    std::vector<int> only;
};

int run_grounds(const GroundsOptions& o) {
    std::vector<bench::GroundConfig> configs;
    try {
        configs = bench::load_testing_grounds(o.config);
    } catch (const std::exception& e) {
        std::cerr << "mote bench testing-grounds: " << e.what() << "\n";
        return 1;
    }
    const std::set<int> only(o.only.begin(), o.only.end());
    const WorldDesc defaults;
    const std::uint32_t iterations = o.iterations.value_or(defaults.collision_iterations);
    const std::uint32_t substeps = o.substeps.value_or(defaults.collision_substeps);
    bench::GroundOptions options;
    options.budget_ms = o.budget_ms;
    options.time_limit_s = o.time_limit_s;
    std::printf(
        "mote bench testing-grounds: solver %s, %u thread(s), %s, %u collision iteration(s) x %u substep(s), "
        "budget %.1f ms\n",
        o.solver.c_str(), o.threads, o.scheme.c_str(), iterations, substeps, o.budget_ms);
    std::printf("%-44s %12s %10s %10s %9s %8s %12s %8s\n", "simulation", "particles", "inter", "boundary", "ms last",
                "updates", "thesis", "x thesis");
    std::vector<bench::GroundResult> results;
    for (bench::GroundConfig c : configs) {
        if (!only.empty() && !only.count(c.id)) continue;
        c.world.solver = o.solver == "reference" ? SolverKind::reference : SolverKind::grid;
        c.world.threads = o.threads;
        c.world.collision_iterations = iterations;
        c.world.collision_substeps = substeps;
        c.world.collision_scheme = o.scheme == "jacobi" ? CollisionScheme::jacobi : CollisionScheme::gauss_seidel;
        const bench::GroundResult r = bench::run_ground(c, options);
        std::printf("%-44s %12u %10u %10u %9.2f %8u %12u %8.0f%s\n", r.name.c_str(), r.particles,
                    r.inter_collisions_last, r.boundary_collisions_last, r.last_update_ms, r.updates,
                    r.thesis_particles, r.thesis_particles ? double(r.particles) / r.thesis_particles : 0.0,
                    r.stop_reason == "budget" ? "" : ("  (" + r.stop_reason + ")").c_str());
        std::fflush(stdout);
        results.push_back(r);
    }
    if (!o.json_path.empty()) {
        nlohmann::ordered_json rows = nlohmann::ordered_json::array();
        for (const bench::GroundResult& r : results) {
            rows.push_back({{"id", r.id},
                            {"name", r.name},
                            {"inter_collisions", r.inter_collisions},
                            {"collider", r.collider},
                            {"boundary", r.boundary},
                            {"particles", r.particles},
                            {"inter_collisions_last_update", r.inter_collisions_last},
                            {"boundary_collisions_last_update", r.boundary_collisions_last},
                            {"last_update_ms", r.last_update_ms},
                            {"median_last_60_updates_ms", r.median_last_second_ms},
                            {"updates", r.updates},
                            {"wall_seconds", r.wall_seconds},
                            {"stop_reason", r.stop_reason},
                            {"thesis_particles", r.thesis_particles}});
        }
        nlohmann::ordered_json root = {
            {"benchmark", "testing-grounds"},
            {"config", o.config},
            {"solver", o.solver},
            {"threads", o.threads},
            {"collision_scheme", o.scheme},
            {"collision_iterations", iterations},
            {"collision_substeps", substeps},
            {"budget_ms", o.budget_ms},
            {"stop_rule", "the run ends after 3 consecutive updates over budget (a single slow update is ignored)"},
            {"results", rows}};
        if (bench::write_result_file(kGrounds, o.json_path, root.dump(2) + "\n") != 0) return 1;
    }
    if (!o.chart_path.empty()) {
        const std::string chart = bench::testing_grounds_svg(
            results, "Testing grounds: particles per " + std::to_string(int(o.budget_ms + 0.5)) + " ms update, " +
                         std::to_string(o.threads) + " thread(s), " + o.solver + " solver");
        if (bench::write_result_file(kGrounds, o.chart_path, chart) != 0) return 1;
    }
    return 0;
}

}  // namespace

void add_bench_command(CLI::App& app, int& exit_code) {
    CLI::App* bench =
        app.add_subcommand("bench", "Measure Mote: the thesis's testing grounds, scaling, quality, many emitters");
    bench->require_subcommand(1);

    auto g = std::make_shared<GroundsOptions>();
    CLI::App* grounds = bench->add_subcommand("testing-grounds", "The thesis's twelve simulations (Table 9)");
    grounds->add_option("--config", g->config, "Testing-grounds configuration file")->check(CLI::ExistingFile);
    grounds->add_option("--solver", g->solver, "reference or grid")->check(CLI::IsMember({"reference", "grid"}));
    grounds->add_option("--threads", g->threads, "Threads (1 = the calling thread only)")
        ->transform(whole_number(1, 256));
    grounds->add_option("--iterations", g->iterations, "Collision passes per substep (quality)")
        ->transform(whole_number(1, 64));
    grounds->add_option("--substeps", g->substeps, "Collision substeps per update (quality)")
        ->transform(whole_number(1, 64));
    grounds->add_option("--scheme", g->scheme, "gauss_seidel or jacobi")
        ->check(CLI::IsMember({"gauss_seidel", "jacobi"}));
    grounds->add_option("--budget-ms", g->budget_ms, "Update budget in milliseconds")
        ->transform(real_number(0.1, 10000.0));
    grounds->add_option("--time-limit", g->time_limit_s, "Seconds at most per simulation")
        ->transform(real_number(1.0, 1e6));
    grounds->add_option("--only", g->only, "Run only these configuration ids")->transform(whole_number(1, 1000));
    grounds->add_option("--json", g->json_path, "Write the results as JSON");
    grounds->add_option("--chart", g->chart_path, "Write an SVG bar chart");
    grounds->callback([g, &exit_code] {
        exit_code =
            bench::check_result_files(kGrounds, {{"--json", g->json_path}, {"--chart", g->chart_path}}, {g->config});
        if (exit_code == 0) exit_code = run_grounds(*g);
    });

    auto s = std::make_shared<bench::ScalingOptions>();
    s->threads = std::max(2u, std::thread::hardware_concurrency());
    CLI::App* scaling = bench->add_subcommand("scaling", "ms per step against particle count, N threads against 1");
    scaling->add_option("--threads", s->threads, "Threads to compare with one")->transform(whole_number(1, 256));
    scaling->add_option("--iterations", s->iterations, "Collision passes per substep (quality)")
        ->transform(whole_number(1, 64));
    scaling->add_option("--substeps", s->substeps, "Collision substeps per update (quality)")
        ->transform(whole_number(1, 64));
    scaling->add_option("--json", s->json_path, "Write the results as JSON");
    scaling->add_flag("--quick", s->quick, "Small counts only (a smoke test)");
    scaling->add_flag("--no-triad", s->no_triad,
                      "Skip the memory-bandwidth floor (a STREAM triad over 3 x 64 MiB) measured first");
    scaling->callback([s, &exit_code] {
        exit_code = bench::check_result_files("mote bench scaling", {{"--json", s->json_path}}, {});
        if (exit_code == 0) exit_code = bench::run_scaling(*s);
    });

    auto e = std::make_shared<bench::EmittersOptions>();
    e->scene = std::string(MOTE_SOURCE_DIR) + "/scenes/fountain.scene.json";
    CLI::App* emitters = bench->add_subcommand(
        "emitters", "Many small effects: K fountains in one world, ms per frame on 1 thread and on N, same bits");
    emitters->add_option("--copies", e->copies, "Copies of the fountain, 5 m apart on a square grid (default 400)")
        ->transform(whole_number(1, 100000));
    emitters->add_option("--threads", e->threads, "Threads to compare with one (default 2)")
        ->transform(whole_number(1, 256));
    emitters->add_option("--warmup", e->warmup, "Frames before timing (default 180, 3 s)")
        ->transform(whole_number(0, 100000));
    emitters->add_option("--frames", e->frames, "Timed frames (default 60)")->transform(whole_number(1, 100000));
    emitters->add_option("--json", e->json_path, "Write the results as JSON");
    emitters->add_flag("--quick", e->quick, "16 copies, 30 warm-up and 10 timed frames (a smoke test)");
    emitters->footer(
        "Exit status 1 when the state hash after the run differs between 1 and N threads, or when a copy's particles\n"
        "leave its 5 m square (the copies must not touch).");
    emitters->callback([e, &exit_code] {
        exit_code = bench::check_result_files("mote bench emitters", {{"--json", e->json_path}}, {e->scene});
        if (exit_code == 0) exit_code = bench::run_emitters(*e);
    });

    auto gr = std::make_shared<bench::GroupsOptions>();
    CLI::App* groups = bench->add_subcommand(
        "groups", "What a collision group costs: two piles alone, in one group, and as one emitter, ms per frame");
    groups->add_option("--sizes", gr->sizes, "Grains per emitter (default 2000 8000 32000)")
        ->transform(whole_number(2, 1000000));
    groups->add_option("--threads", gr->threads, "Threads to compare with one (default 2)")
        ->transform(whole_number(1, 256));
    groups->add_option("--warmup", gr->warmup, "Frames before timing (default 90)")->transform(whole_number(0, 100000));
    groups->add_option("--frames", gr->frames, "Timed frames (default 30)")->transform(whole_number(1, 100000));
    groups->add_option("--json", gr->json_path, "Write the results as JSON");
    groups->add_flag("--quick", gr->quick, "1,000 grains per emitter, 20 warm-up and 5 timed frames (a smoke test)");
    groups->footer("Exit status 1 when a group's state hash differs between 1 and N threads.");
    groups->callback([gr, &exit_code] {
        exit_code = bench::check_result_files("mote bench groups", {{"--json", gr->json_path}}, {});
        if (exit_code == 0) exit_code = bench::run_groups(*gr);
    });

    auto fo = std::make_shared<bench::ForcesOptions>();
    fo->threads = std::max(2u, std::thread::hardware_concurrency());
    CLI::App* forces = bench->add_subcommand(
        "forces", "What each force module costs: N points in free fall with each one on, ms per step beside gravity's");
    forces->add_option("--particles", fo->particles, "Points (default 1,000,000)")
        ->transform(whole_number(1, 100000000));
    forces->add_option("--threads", fo->threads, "Threads to compare with one")->transform(whole_number(1, 256));
    forces->add_option("--steps", fo->steps, "Timed steps per row (default 30)")->transform(whole_number(1, 100000));
    forces->add_option("--json", fo->json_path, "Write the results as JSON");
    forces->add_flag("--quick", fo->quick, "50,000 points, 5 timed steps (a smoke test)");
    forces->footer("Exit status 1 when a row's state hash differs between 1 and N threads.");
    forces->callback([fo, &exit_code] {
        exit_code = bench::check_result_files("mote bench forces", {{"--json", fo->json_path}}, {});
        if (exit_code == 0) exit_code = bench::run_forces(*fo);
    });

    auto c = std::make_shared<bench::CollidersOptions>();
    CLI::App* colliders = bench->add_subcommand(
        "colliders",
        "What world colliders cost: rain on 0, 10, 100 and 1,000 colliders, ms per frame on 1 thread and N");
    colliders->add_option("--particles", c->particles, "Particles (default 200000)")
        ->transform(whole_number(1, 10000000));
    colliders->add_option("--counts", c->counts, "Collider counts to run (default 0 10 100 1000)")
        ->transform(whole_number(0, 100000));
    colliders->add_option("--threads", c->threads, "Threads to compare with one (default 2)")
        ->transform(whole_number(1, 256));
    colliders->add_option("--warmup", c->warmup, "Frames before timing (default 60)")
        ->transform(whole_number(0, 100000));
    colliders->add_option("--frames", c->frames, "Timed frames (default 60)")->transform(whole_number(1, 100000));
    colliders->add_flag("--inter", c->inter, "The particles collide with each other too, at the default quality");
    colliders->add_option("--json", c->json_path, "Write the results as JSON");
    colliders->add_flag("--quick", c->quick, "20,000 particles, 10 warm-up and 5 timed frames (a smoke test)");
    colliders->footer("Exit status 1 when a count's state hash differs between 1 and N threads.");
    colliders->callback([c, &exit_code] {
        exit_code = bench::check_result_files("mote bench colliders", {{"--json", c->json_path}}, {});
        if (exit_code == 0) exit_code = bench::run_colliders(*c);
    });

    auto q = std::make_shared<bench::QualityOptions>();
    CLI::App* quality = bench->add_subcommand("quality", "How each collision setting settles a pile 20 deep");
    quality->add_option("--threads", q->threads, "Threads")->transform(whole_number(1, 256));
    quality->add_option("--json", q->json_path, "Write the results as JSON");
    quality->add_flag("--quick", q->quick, "A small pile only (a smoke test)");
    quality->add_option("--depenetration", q->max_depenetration_speed, "Max depenetration speed in m/s")
        ->transform(real_number(0.001, 1000.0));
    quality->add_option("--only", q->only,
                        "One setting, as scheme:iterations:substeps, the counts in [1, 64] (e.g. gauss_seidel:2:8)");
    quality->callback([q, &exit_code] {
        exit_code = bench::check_result_files("mote bench quality", {{"--json", q->json_path}}, {});
        if (exit_code == 0) exit_code = bench::run_quality(*q);
    });
}

}  // namespace mote::cli
