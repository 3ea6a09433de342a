// mote-host: Mote embedded in a small game-like program, as a host engine
// would embed it. It owns the window, the frame loop and the threads; Mote
// simulates and draws.
//
//   mote-host SCENE [--frames N] [--threads T] [--headless] [--png FILE] [--size WxH]
//
// Keys: Space plays and pauses, R restarts, Esc quits. --frames N steps N
// frames of exactly 1/60 s (not the wall clock) and prints the state hash,
// which matches `mote run SCENE --frames N`. --headless draws offscreen
// through EGL instead of a GLFW window; --png writes the last frame.

#include <charconv>
#include <cstdio>
#include <memory>
#include <mote/render/image.hpp>
#include <mote/render/renderer.hpp>
#include <mote/version.hpp>
#include <optional>
#include <string>
#include <string_view>

#include <GLFW/glfw3.h>

#include "job_system.hpp"
#include "scene_player.hpp"

namespace {

constexpr float kFixedFrame = 1.0f / 60.0f;
constexpr float kLongestFrame = 0.1f;  // a stalled frame (a breakpoint, a drag) steps no more than this

struct Options {
    std::string scene;
    std::optional<long> frames;
    std::uint32_t threads = 2;
    bool headless = false;
    std::string png;
    int width = 960;
    int height = 540;
};

bool parse_number(std::string_view text, long& out) {
    const char* end = text.data() + text.size();
    const auto [at, error] = std::from_chars(text.data(), end, out);
    return error == std::errc{} && at == end;
}

std::optional<Options> parse(int argc, char** argv) {
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string_view arg = argv[i];
        const bool has_value = i + 1 < argc;
        long n = 0;
        if (arg == "--frames" && has_value && parse_number(argv[i + 1], n) && n >= 0) {
            o.frames = n;
            ++i;
        } else if (arg == "--threads" && has_value && parse_number(argv[i + 1], n) && n >= 1 && n <= 256) {
            o.threads = static_cast<std::uint32_t>(n);
            ++i;
        } else if (arg == "--headless") {
            o.headless = true;
        } else if (arg == "--png" && has_value) {
            o.png = argv[++i];
        } else if (arg == "--size" && has_value && std::sscanf(argv[i + 1], "%dx%d", &o.width, &o.height) == 2 &&
                   o.width > 0 && o.height > 0 && o.width <= 8192 && o.height <= 8192) {
            ++i;
        } else if (!arg.starts_with("--") && o.scene.empty()) {
            o.scene = arg;
        } else {
            std::fprintf(stderr, "mote-host: bad argument '%s'\n", argv[i]);
            return std::nullopt;
        }
    }
    if (o.scene.empty()) {
        std::fprintf(stderr,
                     "usage: mote-host SCENE [--frames N] [--threads T] [--headless] [--png FILE] [--size WxH]\n");
        return std::nullopt;
    }
    return o;
}

void report(const host::ScenePlayer& player, long frames) {
    std::printf("frames %ld, alive %u, state hash %016llx\n", frames, player.alive(),
                static_cast<unsigned long long>(player.state_hash()));
}

int save_png(const std::string& path, const mote::render::Image& image) {
    if (path.empty()) return 0;
    const std::string error = mote::render::write_png(path, image);
    if (error.empty()) return 0;
    std::fprintf(stderr, "mote-host: %s\n", error.c_str());
    return 1;
}

int run_headless(const Options& o, host::ScenePlayer& player) {
    std::string error;
    std::unique_ptr<mote::render::HeadlessRenderer> renderer =
        mote::render::HeadlessRenderer::create(o.width, o.height, 1, &error);
    if (!renderer) {
        std::fprintf(stderr, "mote-host: %s\n", error.c_str());
        return 1;
    }
    const long frames = o.frames.value_or(600);
    mote::render::Image image;
    for (long f = 0; f < frames; ++f) {
        player.step(kFixedFrame);
        renderer->render(player.view(), player.draws(), image);
    }
    report(player, frames);
    return save_png(o.png, image);
}

void on_key(GLFWwindow* window, int key, int /*scancode*/, int action, int /*mods*/) {
    if (action != GLFW_PRESS) return;
    auto* player = static_cast<host::ScenePlayer*>(glfwGetWindowUserPointer(window));
    if (key == GLFW_KEY_SPACE) player->toggle_pause();
    if (key == GLFW_KEY_R) player->restart();
    if (key == GLFW_KEY_ESCAPE) glfwSetWindowShouldClose(window, GLFW_TRUE);
}

int run_window(const Options& o, host::ScenePlayer& player) {
    if (!glfwInit()) {
        std::fprintf(stderr, "mote-host: no display for a window (try --headless)\n");
        return 1;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    const std::string title = "mote-host " + std::string(mote::kVersion) + ": " + o.scene;
    GLFWwindow* window = glfwCreateWindow(o.width, o.height, title.c_str(), nullptr, nullptr);
    if (window == nullptr) {
        std::fprintf(stderr, "mote-host: no OpenGL 3.3 window\n");
        glfwTerminate();
        return 1;
    }
    glfwMakeContextCurrent(window);
    glfwSwapInterval(o.frames ? 0 : 1);
    glfwSetWindowUserPointer(window, &player);
    glfwSetKeyCallback(window, on_key);

    std::string error;
    std::unique_ptr<mote::render::Renderer> renderer = mote::render::Renderer::create(&error);
    int status = 0;
    long frames = 0;
    if (!renderer) {
        std::fprintf(stderr, "mote-host: %s\n", error.c_str());
        status = 1;
    }
    double last = glfwGetTime();
    while (renderer && !glfwWindowShouldClose(window) && (!o.frames || frames < *o.frames)) {
        glfwPollEvents();
        const double now = glfwGetTime();
        const float wall = static_cast<float>(now - last);
        last = now;
        player.step(o.frames ? kFixedFrame : (wall < kLongestFrame ? wall : kLongestFrame));
        int width = 0;
        int height = 0;
        glfwGetFramebufferSize(window, &width, &height);
        player.draw(*renderer, width, height);
        glfwSwapBuffers(window);
        ++frames;
    }
    if (renderer) report(player, frames);
    renderer.reset();  // its GL objects go while the context lives
    glfwDestroyWindow(window);
    glfwTerminate();
    return status;
}

}  // namespace

int main(int argc, char** argv) {
    const std::optional<Options> options = parse(argc, argv);
    if (!options) return 2;
    host::JobSystem jobs(options->threads);
    std::string error;
    std::unique_ptr<host::ScenePlayer> player = host::ScenePlayer::open(options->scene, jobs, error);
    if (!player) {
        std::fprintf(stderr, "mote-host: %s: cannot play it:\n%s", options->scene.c_str(), error.c_str());
        return 1;
    }
    return options->headless ? run_headless(*options, *player) : run_window(*options, *player);
}
