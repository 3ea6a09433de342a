// PNG files through stb_image and stb_image_write (Debian's libstb builds
// their implementations into libstb.so, so only the declarations are included).

#include "mote/render/image.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <stb_image.h>
#include <stb_image_write.h>

namespace mote::render {

std::string encode_png(const Image& image) {
    if (image.empty()) return {};
    // Renders are opaque: drop alpha so viewers do not show a checkerboard where
    // additive particles left the framebuffer's alpha below 1.
    std::vector<std::uint8_t> rgb(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 3u);
    for (std::size_t i = 0, n = rgb.size() / 3; i < n; ++i) std::memcpy(&rgb[i * 3], &image.pixels[i * 4], 3);
    std::string bytes;
    auto append = [](void* context, void* data, int size) {
        static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
    };
    if (stbi_write_png_to_func(append, &bytes, image.width, image.height, 3, rgb.data(), image.width * 3) == 0) {
        return {};
    }
    return bytes;
}

std::string write_png(const std::string& path, const Image& image) {
    if (image.empty()) return "cannot write an empty image to '" + path + "'";
    const std::string bytes = encode_png(image);
    std::FILE* file = bytes.empty() ? nullptr : std::fopen(path.c_str(), "wb");
    if (file == nullptr) return "cannot write '" + path + "'";
    const bool written = std::fwrite(bytes.data(), 1, bytes.size(), file) == bytes.size();
    if (std::fclose(file) != 0 || !written) return "cannot write '" + path + "'";
    return {};
}

Image read_png(const std::string& path, std::string* error) {
    int w = 0, h = 0, channels = 0;
    stbi_uc* data = stbi_load(path.c_str(), &w, &h, &channels, 4);
    if (data == nullptr) {
        if (error)
            *error = "cannot read '" + path + "': " + (stbi_failure_reason() ? stbi_failure_reason() : "unknown error");
        return {};
    }
    Image image(w, h);
    std::memcpy(image.pixels.data(), data, image.pixels.size());
    stbi_image_free(data);
    return image;
}

namespace {

// The per-channel differences of pixel (x, y) of `a` from its best match in
// `b` within `shift` pixels; the best match has the smallest largest channel.
std::array<int, 3> best_match(const Image& a, const Image& b, int x, int y, int shift) {
    const Rgba8 p = a.at(x, y);
    std::array<int, 3> best{255, 255, 255};
    int best_max = 256;
    for (int dy = -shift; dy <= shift; ++dy) {
        for (int dx = -shift; dx <= shift; ++dx) {
            const int qx = x + dx, qy = y + dy;
            if (qx < 0 || qy < 0 || qx >= b.width || qy >= b.height) continue;
            const Rgba8 q = b.at(qx, qy);
            const std::array<int, 3> d{std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b)};
            const int m = std::max({d[0], d[1], d[2]});
            if (m < best_max) {
                best_max = m;
                best = d;
            }
        }
    }
    return best;
}

}  // namespace

ImageDifference compare(const Image& a, const Image& b, int shift) {
    ImageDifference d;
    d.same_size = a.width == b.width && a.height == b.height && a.pixels.size() == b.pixels.size();
    if (!d.same_size || a.empty()) return d;
    shift = std::max(shift, 0);
    std::uint64_t sum = 0;
    for (int y = 0; y < a.height; ++y) {
        for (int x = 0; x < a.width; ++x) {
            std::array<int, 3> diff = best_match(a, b, x, y, shift);
            if (shift > 0) {
                const std::array<int, 3> back = best_match(b, a, x, y, shift);
                if (std::max({back[0], back[1], back[2]}) > std::max({diff[0], diff[1], diff[2]})) diff = back;
            }
            for (int c : diff) {
                sum += static_cast<std::uint64_t>(c);
                d.max = std::max(d.max, c);
            }
            if (diff[0] != 0 || diff[1] != 0 || diff[2] != 0) ++d.differing;
        }
    }
    d.mean = static_cast<double>(sum) / (3.0 * static_cast<double>(a.width) * static_cast<double>(a.height));
    return d;
}

}  // namespace mote::render
