#pragma once
/// Runs a parsed --script one command per frame, in the window's frame
/// loop: `frames N` takes N frames of exactly one tick each (Editor::step,
/// never the wall clock), `screenshot` reads the window back after its
/// frame is drawn. Deterministic: the same script on the same scene gives
/// the same simulation whatever the machine's speed.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "context.hpp"
#include "script.hpp"

namespace mote::editor::ui {

class ScriptRunner {
public:
    ScriptRunner() = default;
    explicit ScriptRunner(std::vector<ScriptCommand> commands);

    /// Commands are left to run (the window then ignores the wall clock).
    bool active() const { return next_ < commands_.size() || frames_left_ > 0; }

    /// Before the frame is built: runs the current command (or the current
    /// frame of `frames N`).
    void before_frame(Context& context);
    /// After the frame is drawn, before the buffers swap: the screenshot
    /// the command asked for, of the `width` x `height` framebuffer.
    void after_frame(const Context& context, int width, int height, float pixels_per_point);

    bool quit() const { return quit_; }
    /// 0, or 1 when a command failed.
    int exit_code() const { return failed_ ? 1 : 0; }

private:
    void fail(const ScriptCommand& command, const std::string& why);
    void run(Context& context, const ScriptCommand& command);

    std::vector<ScriptCommand> commands_;
    std::size_t next_ = 0;
    std::uint64_t frames_left_ = 0;
    std::size_t warmup_ = 2;  ///< frames drawn before the first command, so ImGui's layout has settled
    std::string screenshot_;  ///< the path to write after this frame
    bool quit_ = false;
    bool failed_ = false;
};

}  // namespace mote::editor::ui
