// mote_check_screenshot BEFORE.png AFTER.png [--region X Y W H]
//
// Checks the editor's smoke-test screenshots (tests/editor/smoke.cmake):
//  - AFTER is not blank: many distinct colours, not one flat colour;
//  - inside the region (the viewport's image, as the editor printed it), a
//    substantial number of pixels changed between BEFORE and AFTER to a
//    particle colour: the fountain's particles are orange to yellow and
//    additive, so red is high and clearly above blue.
// Nothing depends on timing or on exact pixels: only on what any correct
// frame shows. Exit status 0 when every check passes, 1 otherwise, 2 for bad usage.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <unordered_set>

#include "mote/render/image.hpp"

namespace {

using mote::render::Image;
using mote::render::Rgba8;

constexpr std::size_t kMinColours = 64;          // a drawn UI has hundreds
constexpr double kMinLumaDeviation = 8.0;        // out of 255
constexpr int kChangedChannel = 40;              // a pixel "changed" when a channel moved this much
constexpr std::size_t kMinParticlePixels = 800;  // 1200 particles of ~9 px across give tens of thousands

bool is_particle_colour(Rgba8 p) { return p.r >= 110 && p.r >= p.b + 50 && p.r + 10 >= p.g; }

struct Region {
    int x = 0, y = 0, w = 0, h = 0;
};

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3 && argc != 8) {
        std::fprintf(stderr, "usage: mote_check_screenshot BEFORE.png AFTER.png [--region X Y W H]\n");
        return 2;
    }
    std::string error;
    const Image before = mote::render::read_png(argv[1], &error);
    if (before.empty()) {
        std::fprintf(stderr, "cannot read %s: %s\n", argv[1], error.c_str());
        return 1;
    }
    const Image after = mote::render::read_png(argv[2], &error);
    if (after.empty()) {
        std::fprintf(stderr, "cannot read %s: %s\n", argv[2], error.c_str());
        return 1;
    }
    if (before.width != after.width || before.height != after.height) {
        std::fprintf(stderr, "the screenshots differ in size: %dx%d and %dx%d\n", before.width, before.height,
                     after.width, after.height);
        return 1;
    }
    Region region{0, 0, after.width, after.height};
    if (argc == 8) {
        if (std::string(argv[3]) != "--region") {
            std::fprintf(stderr, "expected --region, got %s\n", argv[3]);
            return 2;
        }
        region = {std::atoi(argv[4]), std::atoi(argv[5]), std::atoi(argv[6]), std::atoi(argv[7])};
        const int x1 = std::min(region.x + region.w, after.width);
        const int y1 = std::min(region.y + region.h, after.height);
        region.x = std::clamp(region.x, 0, after.width);
        region.y = std::clamp(region.y, 0, after.height);
        region.w = x1 - region.x;
        region.h = y1 - region.y;
        if (region.w <= 0 || region.h <= 0) {
            std::fprintf(stderr, "the region %s %s %s %s is outside the %dx%d image\n", argv[4], argv[5], argv[6],
                         argv[7], after.width, after.height);
            return 1;
        }
    }

    bool ok = true;
    // Not blank.
    std::unordered_set<std::uint32_t> colours;
    double sum = 0.0;
    double sum2 = 0.0;
    for (int y = 0; y < after.height; ++y) {
        for (int x = 0; x < after.width; ++x) {
            const Rgba8 p = after.at(x, y);
            colours.insert(static_cast<std::uint32_t>(p.r) << 16 | static_cast<std::uint32_t>(p.g) << 8 | p.b);
            const double luma = 0.2126 * p.r + 0.7152 * p.g + 0.0722 * p.b;
            sum += luma;
            sum2 += luma * luma;
        }
    }
    const double n = static_cast<double>(after.width) * after.height;
    const double deviation = std::sqrt(std::max(sum2 / n - (sum / n) * (sum / n), 0.0));
    std::printf("%s: %dx%d, %zu distinct colours, luma deviation %.1f\n", argv[2], after.width, after.height,
                colours.size(), deviation);
    if (colours.size() < kMinColours) {
        std::printf("FAIL: fewer than %zu distinct colours: blank or nearly\n", kMinColours);
        ok = false;
    }
    if (deviation < kMinLumaDeviation) {
        std::printf("FAIL: luma deviation under %.1f: a uniform image\n", kMinLumaDeviation);
        ok = false;
    }

    // The particles, in the region.
    std::size_t changed = 0;
    std::size_t particles = 0;
    for (int y = region.y; y < region.y + region.h; ++y) {
        for (int x = region.x; x < region.x + region.w; ++x) {
            const Rgba8 a = before.at(x, y);
            const Rgba8 b = after.at(x, y);
            const int d = std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
            if (d < kChangedChannel) continue;
            ++changed;
            if (is_particle_colour(b)) ++particles;
        }
    }
    std::printf("region %d,%d %dx%d: %zu pixels changed, %zu of them to a particle colour (need %zu)\n", region.x,
                region.y, region.w, region.h, changed, particles, kMinParticlePixels);
    if (particles < kMinParticlePixels) {
        std::printf("FAIL: too few particle-coloured pixels appeared in the region\n");
        ok = false;
    }
    return ok ? 0 : 1;
}
