#include "light_tiles.hpp"

#include <algorithm>
#include <cmath>

#include <glm/vec4.hpp>

namespace mote::render {
namespace {

struct TileRect {
    int x0 = 0, y0 = 0, x1 = -1, y1 = -1;  // inclusive; x1 < x0: no tile
};

// The tiles the light's range sphere can cover: the screen box around its
// bounding cube's eight projected corners (none when the box is off screen
// or wholly behind the eye, all tiles when only part of it is).
TileRect tiles_of(const Light& light, const glm::mat4& view_proj, int width, int height, int columns, int rows) {
    const TileRect all{0, 0, columns - 1, rows - 1};
    if (!(light.range > 0.0f)) return {};
    if (!std::isfinite(light.range)) return all;
    float lo_x = 1e30f, lo_y = 1e30f, hi_x = -1e30f, hi_y = -1e30f;
    int behind = 0;
    for (int k = 0; k < 8; ++k) {
        const vec3 corner =
            light.position + light.range * vec3{k & 1 ? 1.0f : -1.0f, k & 2 ? 1.0f : -1.0f, k & 4 ? 1.0f : -1.0f};
        const glm::vec4 clip = view_proj * glm::vec4(corner, 1.0f);
        if (!(clip.w > 1e-6f)) {
            ++behind;
            continue;
        }
        lo_x = std::min(lo_x, clip.x / clip.w), hi_x = std::max(hi_x, clip.x / clip.w);
        lo_y = std::min(lo_y, clip.y / clip.w), hi_y = std::max(hi_y, clip.y / clip.w);
    }
    if (behind == 8) return {};
    if (behind > 0) return all;
    if (hi_x < -1.0f || lo_x > 1.0f || hi_y < -1.0f || lo_y > 1.0f) return {};
    const auto tile = [](float ndc, int pixels, int tiles) {
        const float p = (std::clamp(ndc, -1.0f, 1.0f) * 0.5f + 0.5f) * static_cast<float>(pixels);
        return std::clamp(static_cast<int>(std::floor(p)) / kLightTileSize, 0, tiles - 1);
    };
    return {tile(lo_x, width, columns), tile(lo_y, height, rows), tile(hi_x, width, columns), tile(hi_y, height, rows)};
}

}  // namespace

void LightTiles::build(const LightList& lights, const glm::mat4& view_proj, int width, int height) {
    columns = std::max(1, (width + kLightTileSize - 1) / kLightTileSize);
    rows = std::max(1, (height + kLightTileSize - 1) / kLightTileSize);
    const std::size_t tiles = static_cast<std::size_t>(columns) * static_cast<std::size_t>(rows);
    ranges.assign(2 * tiles, 0);
    rects.resize(4 * lights.lights.size());
    indices.clear();
    binned = false;

    // Count each tile's lights (into the count slots), then lay the tiles out.
    std::size_t total = 0;
    for (std::size_t i = 0; i < lights.lights.size(); ++i) {
        const TileRect r = tiles_of(lights.lights[i], view_proj, width, height, columns, rows);
        std::int32_t* out = &rects[4 * i];
        out[0] = r.x0, out[1] = r.y0, out[2] = r.x1, out[3] = r.y1;
        if (r.x1 < r.x0) continue;
        total += static_cast<std::size_t>(r.x1 - r.x0 + 1) * static_cast<std::size_t>(r.y1 - r.y0 + 1);
        if (total > kMaxLightTileEntries) return;
        for (int y = r.y0; y <= r.y1; ++y) {
            for (int x = r.x0; x <= r.x1; ++x) ++ranges[2 * (static_cast<std::size_t>(y) * columns + x) + 1];
        }
    }
    std::int32_t first = 0;
    for (std::size_t t = 0; t < tiles; ++t) {
        ranges[2 * t] = first;
        first += ranges[2 * t + 1];
        ranges[2 * t + 1] = 0;  // refilled below as the tile's lights are placed
    }
    indices.resize(total);
    for (std::size_t i = 0; i < lights.lights.size(); ++i) {
        const std::int32_t* r = &rects[4 * i];
        for (int y = r[1]; y <= r[3]; ++y) {
            for (int x = r[0]; x <= r[2]; ++x) {
                std::int32_t* range = &ranges[2 * (static_cast<std::size_t>(y) * columns + x)];
                const auto at = static_cast<std::size_t>(range[0]) + static_cast<std::size_t>(range[1]++);
                indices[at] = static_cast<std::int32_t>(i);
            }
        }
    }
    binned = true;
}

}  // namespace mote::render
