#include "textures.hpp"

#include <cmath>
#include <cstdint>
#include <vector>

#include "mote/render/image.hpp"

namespace mote::render {
namespace {

constexpr int kSoftRoundSize = 64;

gl::Texture upload_rgba(int width, int height, const std::uint8_t* pixels, GLenum format = GL_RGBA8) {
    gl::Texture texture = gl::make_texture();
    glBindTexture(GL_TEXTURE_2D, texture.get());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(format), width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    glGenerateMipmap(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, 0);
    return texture;
}

}  // namespace

float soft_round_alpha(float r) {
    if (!(r < 1.0f)) return 0.0f;
    const float f = 1.0f - r * r;
    return f * f;
}

TextureCache::TextureCache() {
    std::vector<std::uint8_t> pixels(std::size_t{kSoftRoundSize} * kSoftRoundSize * 4);
    for (int y = 0; y < kSoftRoundSize; ++y) {
        for (int x = 0; x < kSoftRoundSize; ++x) {
            // Texel centres, so the disc is symmetric and its edge texels are 0.
            const float half = 0.5f * kSoftRoundSize;
            const float dx = (static_cast<float>(x) + 0.5f - half) / half;
            const float dy = (static_cast<float>(y) + 0.5f - half) / half;
            const float a = soft_round_alpha(std::sqrt(dx * dx + dy * dy));
            std::uint8_t* p = &pixels[(static_cast<std::size_t>(y) * kSoftRoundSize + static_cast<std::size_t>(x)) * 4];
            p[0] = p[1] = p[2] = 255;
            p[3] = static_cast<std::uint8_t>(std::lround(a * 255.0f));
        }
    }
    soft_round_ = upload_rgba(kSoftRoundSize, kSoftRoundSize, pixels.data());
}

GLuint TextureCache::png(const std::string& path, bool decode, std::vector<std::string>& warnings) {
    auto it = files_.find({path, decode});
    if (it == files_.end()) {
        std::string error;
        const Image image = read_png(path, &error);
        gl::Texture texture;
        const bool reported = files_.contains({path, !decode});
        if (image.empty()) {
            if (!reported) warnings.push_back("texture " + error + "; drawing the soft round default instead");
        } else {
            texture = upload_rgba(image.width, image.height, image.pixels.data(), decode ? GL_SRGB8_ALPHA8 : GL_RGBA8);
        }
        it = files_.emplace(std::pair{path, decode}, std::move(texture)).first;
    }
    return it->second ? it->second.get() : soft_round_.get();
}

}  // namespace mote::render
