#pragma once
// The frame's lights binned into screen tiles (forward+ with the binning on
// the CPU): each light goes to the tiles its range sphere can cover on
// screen, so a lit pixel walks only its tile's lights instead of the whole
// list. A light whose sphere lies off screen lights no visible pixel and is
// in no tile. The bins are conservative (the projected box around the
// sphere), so a frame draws exactly what walking every light would.

#include <cstdint>
#include <vector>

#include <glm/mat4x4.hpp>

#include "lights.hpp"

namespace mote::render {

/// Tiles are this many pixels square.
inline constexpr int kLightTileSize = 16;
/// The most light-in-tile entries a frame bins (16 MiB of indices); past it
/// the frame is not binned and every lit pixel walks every light.
inline constexpr std::size_t kMaxLightTileEntries = std::size_t{1} << 22;

struct LightTiles {
    int columns = 0, rows = 0;
    bool binned = false;
    std::vector<std::int32_t> ranges;   ///< per tile (row-major from the bottom): first index, count
    std::vector<std::int32_t> indices;  ///< lights by tile, in light order within a tile
    std::vector<std::int32_t> rects;    ///< scratch: per light its tiles x0, y0, x1, y1 (x1 < x0: none)

    /// Bins `lights` for a `width` x `height` viewport seen through `view_proj`.
    /// Buffers grow to the largest frame seen and are kept.
    void build(const LightList& lights, const glm::mat4& view_proj, int width, int height);
};

}  // namespace mote::render
