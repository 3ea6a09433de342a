#pragma once
/// A framebuffer object with a colour texture and a depth buffer: the
/// viewport renders the scene into it and ImGui shows the texture.

#include <cstdint>

namespace mote::editor::ui {

class OffscreenTarget {
public:
    OffscreenTarget() = default;
    ~OffscreenTarget();
    OffscreenTarget(const OffscreenTarget&) = delete;
    OffscreenTarget& operator=(const OffscreenTarget&) = delete;

    /// Makes the buffers `width` x `height` pixels (kept when the size is
    /// unchanged) and binds the framebuffer. False when it is incomplete.
    bool bind(int width, int height);
    /// Binds the window's framebuffer again.
    static void unbind();

    std::uint32_t texture() const { return texture_; }
    int width() const { return width_; }
    int height() const { return height_; }

private:
    void release();

    std::uint32_t framebuffer_ = 0;
    std::uint32_t texture_ = 0;
    std::uint32_t depth_ = 0;
    int width_ = 0;
    int height_ = 0;
};

}  // namespace mote::editor::ui
