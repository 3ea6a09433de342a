#pragma once
// `mote render`: simulates a scene headless and writes the requested frames
// as PNG images (and, with ffmpeg installed, a video), through mote::render
// on an EGL context with no display.

#include <optional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace mote::cli {

struct RenderOptions {
    std::string scene;                  // empty: the built-in fountain
    std::optional<int> frame;           // one frame: the image after this many steps
    std::optional<std::string> frames;  // "A:B", both included
    std::string size = "640x360";       // "WxH" in pixels
    std::string output;                 // -o FILE.png (one frame)
    std::string out_dir;                // --out DIR: DIR/frame_00042.png
    std::string video;                  // --video FILE.mp4 (with --frames, needs ffmpeg)
    float dt = 1.0f / 60.0f;            // frame time (unit: s)
    int samples = 4;                    // multisampling; 1 turns it off
    std::vector<std::string> debug;     // debug geometry to draw, or "none"
    std::optional<float> yaw, pitch;    // camera (unit: degrees)
    std::optional<float> distance;      // camera (unit: m)
};

/// Adds the `render` subcommand to `app`; its callback stores the exit code in `exit_code`.
void add_render_command(CLI::App& app, int& exit_code);

int render_scene(const RenderOptions& options);

}  // namespace mote::cli
