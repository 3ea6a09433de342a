#pragma once
// Particle textures: the procedural soft disc every quad uses by default,
// and PNG files loaded once per path and kept.

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "gl_objects.hpp"

namespace mote::render {

class TextureCache {
public:
    TextureCache();
    /// The texture for a PNG path, loaded on first use; the soft disc when the
    /// file cannot be read (reported once through `warnings`). `decode` reads
    /// its colours as sRGB-encoded (sampling gives linear light).
    GLuint png(const std::string& path, bool decode, std::vector<std::string>& warnings);
    GLuint soft_round() const { return soft_round_.get(); }

private:
    gl::Texture soft_round_;
    // By path and whether decoded; a failed file maps to an empty handle.
    std::map<std::pair<std::string, bool>, gl::Texture> files_;
};

/// The soft disc's alpha at distance r from its centre, r in texture radii:
/// (1 - r^2)^2, zero at and past the edge (smooth, and 1 only at the centre).
float soft_round_alpha(float r);

}  // namespace mote::render
