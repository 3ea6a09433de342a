// `mote bench quality`: a pile 20 particles deep is dropped into a box and
// left to settle; for each collision setting we report how deep touching
// particles still overlap, whether the energy ever rises, and what it costs.

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <optional>
#include <string_view>
#include <system_error>
#include <vector>

#include <nlohmann/json.hpp>

#include "mote/mote.hpp"

#include "lattice.hpp"
#include "result_files.hpp"
#include "scaling.hpp"

namespace mote::bench {
namespace {

struct Setting {
    CollisionScheme scheme;
    std::uint32_t iterations;
    std::uint32_t substeps = 1;
};

// A count of --only: decimal digits in [1, 64], as --iterations and --substeps
// take (sscanf's %u read "-1" as 4294967295 passes).
bool parse_count(std::string_view text, std::uint32_t& count) {
    if (text.empty() || text.find_first_not_of("0123456789") != std::string_view::npos) return false;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), count);
    return error == std::errc{} && end == text.data() + text.size() && count >= 1 && count <= 64;
}

// --only's "scheme:iterations:substeps"; empty unless every part is valid.
std::optional<Setting> parse_setting(std::string_view text) {
    const std::size_t first = text.find(':');
    const std::size_t second = first == std::string_view::npos ? first : text.find(':', first + 1);
    if (second == std::string_view::npos) return std::nullopt;
    Setting setting{CollisionScheme::gauss_seidel, 1, 1};
    const std::string_view scheme = text.substr(0, first);
    if (scheme == "jacobi")
        setting.scheme = CollisionScheme::jacobi;
    else if (scheme != "gauss_seidel")
        return std::nullopt;
    if (!parse_count(text.substr(first + 1, second - first - 1), setting.iterations) ||
        !parse_count(text.substr(second + 1), setting.substeps)) {
        return std::nullopt;
    }
    return setting;
}

struct Outcome {
    double mean_overlap = 0.0, max_overlap = 0.0;
    double energy_start = 0.0, energy_end = 0.0, largest_rise = 0.0;
    double settled_rise = 0.0;  // over the last 40% of the run, once the pile has landed
    double ms_per_step = 0.0;
};

Outcome settle(const Setting& s, const QualityOptions& options, std::uint32_t columns, std::uint32_t layers,
               int steps) {
    const float r = 0.05f;
    WorldDesc wd;
    wd.threads = options.threads;
    if (options.max_depenetration_speed > 0.0f) wd.max_depenetration_speed = options.max_depenetration_speed;
    wd.collision_scheme = s.scheme;
    wd.collision_iterations = s.iterations;
    wd.collision_substeps = s.substeps;
    World world(wd);
    const std::uint32_t n = columns * columns * layers;
    const float width = float(columns) * 2.2f * r + 0.02f;  // the loose lattice fits
    const EmitterDesc d = sphere_pile_desc(n, r, 0.3f, vec3{0.0f}, vec3{width, float(layers) * 2.0f * r * 3.0f, width});
    // Dropped from a loose lattice (gaps of a tenth of a diameter) so it has to
    // fall into place; the jitter is too small to make neighbours overlap, so
    // the start holds no energy that resolving an overlap would release.
    const EmitterId id = place(world, d, lattice(n, columns, 2.2f * r, vec3{0.0f, 0.01f, 0.0f}, 0.004f, 3));

    Outcome o;
    o.energy_start = energy_stats(world, id).total();
    double lowest = o.energy_start;
    double settled_lowest = 1e300;
    const int settled_from = steps * 3 / 5;
    std::vector<double> ms;
    for (int i = 0; i < steps; ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        world.step(1.0f / 60.0f);
        ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
        const double e = energy_stats(world, id).total();
        o.largest_rise = std::max(o.largest_rise, e - lowest);
        lowest = std::min(lowest, e);
        if (i >= settled_from) {
            o.settled_rise = std::max(o.settled_rise, e - std::min(settled_lowest, e));
            settled_lowest = std::min(settled_lowest, e);
        }
    }
    o.energy_end = energy_stats(world, id).total();
    const ContactStats c = contact_stats(world, id);
    o.mean_overlap = c.mean_overlap;
    o.max_overlap = c.max_overlap;
    std::sort(ms.begin(), ms.end());
    o.ms_per_step = ms[ms.size() / 2];
    return o;
}

}  // namespace

int run_quality(const QualityOptions& options) {
    const std::uint32_t columns = options.quick ? 8 : 30, layers = options.quick ? 6 : 20;
    const int steps = options.quick ? 60 : 300;
    std::vector<Setting> settings = {
        {CollisionScheme::gauss_seidel, 1, 1}, {CollisionScheme::gauss_seidel, 8, 1},
        {CollisionScheme::gauss_seidel, 1, 4}, {CollisionScheme::gauss_seidel, 2, 4},
        {CollisionScheme::gauss_seidel, 1, 8}, {CollisionScheme::gauss_seidel, 2, 8},
        {CollisionScheme::jacobi, 1, 1},       {CollisionScheme::jacobi, 2, 8},
    };
    if (options.quick) settings = {{CollisionScheme::gauss_seidel, 1, 1}, {CollisionScheme::jacobi, 2, 2}};
    if (!options.only.empty()) {
        const std::optional<Setting> one = parse_setting(options.only);
        if (!one) {
            std::fprintf(stderr,
                         "mote bench quality: --only: must be scheme:iterations:substeps, the scheme gauss_seidel or "
                         "jacobi, the counts whole numbers in [1, 64], got %s\n",
                         options.only.c_str());
            return 2;
        }
        settings = {*one};
    }
    const WorldDesc defaults;
    std::printf(
        "mote bench quality: a pile %u deep (%u x %u x %u spheres, r = 0.05 m), %d steps of 1/60 s, %u thread(s), "
        "depenetration %.2f m/s\n",
        layers, columns, columns, layers, steps, options.threads,
        options.max_depenetration_speed > 0.0f ? options.max_depenetration_speed : defaults.max_depenetration_speed);
    std::printf("%-13s %6s %9s %13s %12s %14s %15s %12s %11s\n", "scheme", "iters", "substeps", "mean overlap",
                "max overlap", "energy rise J", "settled rise J", "end energy J", "ms/step");
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    for (const Setting& s : settings) {
        const Outcome o = settle(s, options, columns, layers, steps);
        std::printf("%-13s %6u %9u %12.1f%% %11.1f%% %14.2f %15.2f %12.1f %11.3f\n",
                    std::string(to_string(s.scheme)).c_str(), s.iterations, s.substeps, 100.0 * o.mean_overlap,
                    100.0 * o.max_overlap, o.largest_rise, o.settled_rise, o.energy_end, o.ms_per_step);
        std::fflush(stdout);
        rows.push_back({{"scheme", to_string(s.scheme)},
                        {"iterations", s.iterations},
                        {"substeps", s.substeps},
                        {"mean_overlap_fraction_of_radius", o.mean_overlap},
                        {"max_overlap_fraction_of_radius", o.max_overlap},
                        {"energy_start_j", o.energy_start},
                        {"energy_end_j", o.energy_end},
                        {"largest_energy_rise_j", o.largest_rise},
                        {"settled_energy_rise_j", o.settled_rise},
                        {"ms_per_step", o.ms_per_step}});
    }
    if (!options.json_path.empty()) {
        nlohmann::ordered_json root = {{"benchmark", "quality"}, {"pile_depth", layers}, {"results", rows}};
        return write_result_file("mote bench quality", options.json_path, root.dump(2) + "\n");
    }
    return 0;
}

}  // namespace mote::bench
