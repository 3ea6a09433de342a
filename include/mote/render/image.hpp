#pragma once
/// An 8-bit RGBA image in memory (rows top to bottom), PNG files, and the
/// difference measure the reference-image tests use.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace mote::render {

struct Rgba8 {
    std::uint8_t r = 0, g = 0, b = 0, a = 255;
    bool operator==(const Rgba8&) const = default;
};

struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> pixels;  ///< width * height * 4 bytes, RGBA, first row at the top

    Image() = default;
    Image(int w, int h) : width(w), height(h), pixels(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4u) {}
    bool empty() const { return width <= 0 || height <= 0; }
    Rgba8 at(int x, int y) const {
        const std::size_t i =
            (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 4u;
        return {pixels[i], pixels[i + 1], pixels[i + 2], pixels[i + 3]};
    }
};

/// `image` as the bytes of an RGB PNG file (alpha dropped: renders are
/// opaque); empty for an empty image. The apps save them with
/// io::save_file, which replaces a file atomically.
std::string encode_png(const Image& image);
/// Writes encode_png(image) to `path` in place (for tests and tools: a failed
/// write may leave a partial file). Returns an error message, empty on success.
std::string write_png(const std::string& path, const Image& image);
/// Reads a PNG as RGBA; `error` gets a message on failure and the result is empty.
Image read_png(const std::string& path, std::string* error = nullptr);

/// How far apart two images of equal size are, over the R, G and B channels.
struct ImageDifference {
    bool same_size = false;
    double mean = 0.0;          ///< mean absolute difference per channel (0 .. 255)
    int max = 0;                ///< largest absolute difference of any channel (0 .. 255)
    std::size_t differing = 0;  ///< pixels with any channel different
};

/// Compares pixel by pixel. With `shift` > 0 each pixel is matched with the
/// closest pixel (smallest largest-channel difference) within `shift` pixels
/// in the other image, both ways, and the worse of the two directions counts:
/// an edge or a one-pixel line drawn one pixel over then costs nothing,
/// while a missing particle or a wrong colour still does.
ImageDifference compare(const Image& a, const Image& b, int shift = 0);

}  // namespace mote::render
