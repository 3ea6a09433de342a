#include "script_runner.hpp"

#include <cmath>
#include <cstring>
#include <iostream>

#include <epoxy/gl.h>

#include "mote/io/save.hpp"
#include "mote/render/image.hpp"

#include "script_commands.hpp"

namespace mote::editor::ui {
namespace {

/// The window's back buffer, rows top to bottom.
render::Image read_back_buffer(int width, int height) {
    render::Image image(width, height);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    std::vector<std::uint8_t> rows(image.pixels.size());
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
    const std::size_t stride = static_cast<std::size_t>(width) * 4u;
    for (int y = 0; y < height; ++y) {
        std::memcpy(image.pixels.data() + static_cast<std::size_t>(y) * stride,
                    rows.data() + static_cast<std::size_t>(height - 1 - y) * stride, stride);
    }
    for (std::size_t i = 3; i < image.pixels.size(); i += 4) image.pixels[i] = 255;
    return image;
}

}  // namespace

ScriptRunner::ScriptRunner(std::vector<ScriptCommand> commands) : commands_(std::move(commands)) {}

void ScriptRunner::fail(const ScriptCommand& command, const std::string& why) {
    std::cerr << "mote-editor: script: \"" << describe(command) << "\": " << why << "\n";
    failed_ = true;
}

void ScriptRunner::before_frame(Context& c) {
    if (warmup_ > 0) {
        --warmup_;
        return;
    }
    if (frames_left_ > 0) {
        c.editor.step(1);
        --frames_left_;
        return;
    }
    if (next_ < commands_.size()) run(c, commands_[next_++]);
}

void ScriptRunner::run(Context& c, const ScriptCommand& command) {
    switch (command.kind) {
        case ScriptCommand::Kind::frames:
            // This frame is the first of them.
            if (command.count > 0) {
                c.editor.step(1);
                frames_left_ = command.count - 1;
            }
            return;
        case ScriptCommand::Kind::screenshot: screenshot_ = command.text; return;
        case ScriptCommand::Kind::quit: quit_ = true; return;
        default: break;
    }
    std::string error;
    if (!run_command(c.editor, command, error)) fail(command, error);
}

void ScriptRunner::after_frame(const Context& c, int width, int height, float pixels_per_point) {
    if (screenshot_.empty()) return;
    const std::string path = std::move(screenshot_);
    screenshot_.clear();
    const render::Image image = read_back_buffer(width, height);
    if (const io::SaveResult saved = io::save_file(path, render::encode_png(image)); !saved.ok()) {
        fail(ScriptCommand{ScriptCommand::Kind::screenshot, 0, 0.0, path}, saved.error);
        return;
    }
    const ViewportRect& v = c.ui.viewport;
    const auto px = [&](float points) { return static_cast<long>(std::lround(points * pixels_per_point)); };
    std::cout << "mote-editor: wrote " << path << " (" << width << "x" << height << "), viewport " << px(v.x) << ","
              << px(v.y) << " " << px(v.width) << "x" << px(v.height) << std::endl;
}

}  // namespace mote::editor::ui
