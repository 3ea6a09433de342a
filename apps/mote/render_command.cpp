// `mote render`. Built against mote::render when the build has it
// (MOTE_WITH_RENDER, set by apps/mote/CMakeLists.txt); a build that skips the
// renderer (MOTE_SKIP=render) gets a `render` that says so.

#include "render_command.hpp"

#include <CLI/CLI.hpp>

#ifdef MOTE_WITH_RENDER

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <numbers>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "mote/io/save.hpp"
#include "mote/mote.hpp"
#include "mote/render/renderer.hpp"
#include "mote/scene.hpp"

#include "default_scene.hpp"
#include "input_files.hpp"
#include "number_checks.hpp"
#include "validate_command.hpp"
#include "writable.hpp"

namespace mote::cli {
namespace {

namespace fs = std::filesystem;
using render::RenderDesc;
using render::ViewDesc;

constexpr int kMaxFrame = 10'000'000;  // --frame N and --frames A:B: a long render, never an endless one
constexpr int kMaxImageSide = 16384;   // --size, pixels: what GL implementations take

/// What one render needs: the scene to simulate and how to look at it.
struct RenderScene {
    std::string name;
    SceneDesc scene;
    std::vector<RenderDesc> looks;        // looks[k] draws scene.emitters[k]
    std::vector<std::string> look_paths;  // the look file looks[k] came from, "" inline
    ViewDesc view;
};

/// The built-in fountain: sparks coloured by age, the box they bounce in.
RenderScene builtin_scene() {
    const BuiltinScene builtin = default_scene();
    RenderScene r;
    r.name = "built-in fountain";
    r.scene.world = to_scene_world(builtin.world);
    for (const NamedEmitter& e : builtin.emitters) {
        SceneEmitter s;
        s.name = e.name;
        s.transform = e.transform;
        s.emitter = e.desc;
        r.scene.emitters.push_back(std::move(s));

        RenderDesc look;
        look.size.scale = vec3{1.6f};
        look.size.by_collider = true;  // 1.6 collider diameters: the soft disc's visible core
        look.color.driver = render::Driver::lifetime;
        look.color.gradient = {
            {{0.0f, {1.0f, 0.95f, 0.7f}}, {0.4f, {1.0f, 0.55f, 0.15f}}, {1.0f, {0.6f, 0.1f, 0.05f}}}};
        look.opacity.driver = render::Driver::lifetime;
        look.opacity.curve = {{{0.0f, 1.0f}, {0.8f, 0.8f}, {1.0f, 0.0f}}};
        look.light.mode = render::LightMode::per_particle;
        look.light.color_source = render::LightColor::particle;
        look.light.intensity = 0.0015f;
        look.light.subsample = 16;
        r.looks.push_back(look);
    }
    r.view.camera.target = {0.0f, 1.6f, 0.0f};
    r.view.camera.distance = 9.5f;
    return r;
}

// A scene file through mote::io: its view, and each instance's look (the
// default RenderDesc where the file gives none). Problems are printed as read.
std::optional<RenderScene> load_render_scene(const std::string& path) {
    std::optional<io::SceneFile> file = load_scene_for("render", path);
    if (!file) return std::nullopt;
    RenderScene r;
    r.name = path;
    r.scene = std::move(file->scene);
    r.view = file->view;
    const fs::path folder = fs::path(path).parent_path();
    r.look_paths = file->look_paths;
    r.look_paths.resize(r.scene.emitters.size());
    for (std::size_t k = 0; k < file->looks.size(); ++k) {
        const auto& look = file->looks[k];
        RenderDesc used = look != nullptr ? *look : RenderDesc{};
        // A texture path is tried against the look file's folder, then the
        // scene's (docs/render.md).
        const fs::path texture = used.texture.path;
        std::vector<fs::path> folders;
        if (!r.look_paths[k].empty()) {
            const std::string& emitter = r.scene.emitters[k].emitter_path;
            const fs::path base = emitter.empty() ? folder : (folder / fs::path(emitter)).parent_path();
            folders.push_back((base / fs::path(r.look_paths[k])).parent_path());
        }
        folders.push_back(folder);
        for (const fs::path& f : folders) {
            std::error_code ec;
            if (!texture.empty() && texture.is_relative() && fs::exists(f / texture, ec)) {
                used.texture.path = (f / texture).string();
                break;
            }
        }
        r.looks.push_back(std::move(used));
    }
    return r;
}

// A whole number in [min, max] written in decimal digits and nothing else:
// sscanf's %d would take " 12" and wrap a number past INT_MAX back into
// range (4294967297 reads as 1).
bool parse_whole(std::string_view text, int min, int max, int& value) {
    if (text.empty() || text.find_first_not_of("0123456789") != std::string_view::npos) return false;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    return error == std::errc{} && end == text.data() + text.size() && value >= min && value <= max;
}

// "A<separator>B", both whole numbers in [min, max].
bool parse_pair(std::string_view text, std::string_view separators, int min, int max, int& a, int& b) {
    const std::size_t split = text.find_first_of(separators);
    return split != std::string_view::npos && parse_whole(text.substr(0, split), min, max, a) &&
           parse_whole(text.substr(split + 1), min, max, b);
}

bool parse_size(const std::string& text, int& width, int& height) {
    return parse_pair(text, "xX", 1, kMaxImageSide, width, height);
}

bool parse_range(const std::string& text, int& first, int& last) {
    return parse_pair(text, ":", 0, kMaxFrame, first, last) && last >= first;
}

// Debug switches from names; "none" clears them all.
bool apply_debug(const std::vector<std::string>& names, render::DebugDrawDesc& debug, std::string& error) {
    if (names.empty()) return true;
    debug.colliders = debug.boundary = debug.spawn_shape = debug.bounds = debug.ground_grid = debug.axes = false;
    for (const std::string& n : names) {
        if (n == "none")
            continue;
        else if (n == "colliders")
            debug.colliders = true;
        else if (n == "boundary")
            debug.boundary = true;
        else if (n == "shape")
            debug.spawn_shape = true;
        else if (n == "bounds")
            debug.bounds = true;
        else if (n == "grid")
            debug.ground_grid = true;
        else if (n == "axes")
            debug.axes = true;
        else {
            error = "unknown debug geometry '" + n + "' (colliders, boundary, shape, bounds, grid, axes, none)";
            return false;
        }
    }
    return true;
}

std::string frame_file(const fs::path& dir, int frame) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05d.png", frame);
    return (dir / name).string();
}

bool ffmpeg_available() { return std::system("command -v ffmpeg > /dev/null 2>&1") == 0; }

// Encodes DIR/frame_%05d.png from `first` at 1/dt frames a second. Odd sizes
// are padded by a pixel: H.264 in yuv420p needs even ones.
int encode_video(const fs::path& dir, int first, float dt, const std::string& video) {
    const std::string command = "ffmpeg -y -loglevel error -framerate " + std::to_string(1.0f / dt) +
                                " -start_number " + std::to_string(first) + " -i '" +
                                (dir / "frame_%05d.png").string() +
                                "' -vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2' -pix_fmt yuv420p '" + video + "'";
    if (std::system(command.c_str()) != 0) {
        std::cerr << "mote render: ffmpeg failed: " << command << "\n";
        return 1;
    }
    std::cout << "wrote " << video << "\n";
    return 0;
}

bool is_png_frame_name(const std::string& name) {
    return name.rfind("frame_", 0) == 0 && fs::path(name).extension() == ".png";
}

std::string single_image_path(const RenderOptions& options) {
    return options.output.empty() ? "mote.png" : options.output;
}

// Before the first frame: no image or video may replace a file the render
// reads (the scene, its emitter and look files, a look's texture: exit status 2), nor
// anything that is not a regular file (exit status 1). 0 when all is well.
int check_outputs(const RenderOptions& options, const RenderScene& r, const fs::path& dir, bool sequence) {
    InputFiles inputs;
    if (!options.scene.empty()) {
        inputs.add(options.scene, "the scene read");
        inputs.add_emitter_files(options.scene, r.scene);
        inputs.add_look_files(options.scene, r.scene, r.look_paths);
    }
    for (std::size_t k = 0; k < r.looks.size(); ++k) {
        inputs.add(r.looks[k].texture.path, "the texture of instance '" + r.scene.emitters[k].name + "'");
    }
    std::optional<std::string> clash;
    if (dir.empty())
        clash = inputs.overwritten_by("-o", single_image_path(options));
    else
        clash = inputs.in_folder(options.out_dir.empty() ? "the frames folder" : "--out", dir, is_png_frame_name);
    if (!clash && sequence && !options.video.empty()) clash = inputs.overwritten_by("--video", options.video);
    if (clash) {
        std::cerr << "mote render: " << *clash << "\n";
        return 2;
    }
    std::optional<std::string> why;
    if (dir.empty()) why = cannot_save_to(single_image_path(options));
    if (!why && sequence && !options.video.empty()) why = cannot_save_to(options.video);
    if (why) {
        std::cerr << "mote render: " << *why << "\n";
        return 1;
    }
    return 0;
}

// Frames drawn (not written) before the first one written, so that its
// trails show the max_time of history they would have in a game.
int trail_lead_frames(const std::vector<RenderDesc>& looks, float dt) {
    float longest = 0.0f;
    for (const RenderDesc& look : looks) {
        if (look.visible && look.trail.mode == render::TrailMode::trail)
            longest = std::max(longest, look.trail.max_time);
    }
    return longest > 0.0f ? static_cast<int>(std::ceil(longest / dt)) + 1 : 0;
}

}  // namespace

void add_render_command(CLI::App& app, int& exit_code) {
    auto o = std::make_shared<RenderOptions>();
    CLI::App* cmd = app.add_subcommand("render", "Simulate a scene headless and write frames as PNG images");
    cmd->add_option("scene", o->scene,
                    "Scene file, JSON or binary, with its view and looks (default: the built-in fountain)");
    auto* frame = cmd->add_option("--frame", o->frame, "The frame to render: the image after N steps (default 120)")
                      ->transform(whole_number(0, kMaxFrame));
    auto* frames = cmd->add_option("--frames", o->frames,
                                   "Frames A:B, both included, as a numbered PNG sequence (0 <= A <= B <= 10000000)");
    frame->excludes(frames);
    cmd->add_option("--size", o->size, "Image size WxH in pixels, each in [1, 16384]")->capture_default_str();
    auto* output = cmd->add_option("-o,--output", o->output, "PNG file for one frame (default mote.png)");
    cmd->add_option("--out", o->out_dir, "Folder for the images, named frame_00042.png");
    output->excludes(frames);
    cmd->add_option("--video", o->video, "With --frames: also encode FILE.mp4 (needs ffmpeg)")->needs(frames);
    cmd->add_option("--dt", o->dt, "Frame time in seconds")->transform(real_number(1e-6, 10.0))->capture_default_str();
    cmd->add_option("--samples", o->samples, "Multisampling (1: off)")
        ->transform(whole_number(1, 16))
        ->capture_default_str();
    cmd->add_option("--debug", o->debug, "Debug geometry: colliders, boundary, shape, bounds, grid, axes, or none")
        ->delimiter(',');
    cmd->add_option("--yaw", o->yaw, "Camera yaw about +y in degrees (0: looking along -z)")
        ->transform(real_number(-360.0, 360.0));
    cmd->add_option("--pitch", o->pitch, "Camera elevation in degrees")->transform(real_number(-89.0, 89.0));
    cmd->add_option("--distance", o->distance, "Camera distance from its target in metres")
        ->transform(real_number(1e-3, 1e6));
    cmd->callback([o, &exit_code] { exit_code = render_scene(*o); });
}

int render_scene(const RenderOptions& options) {
    int width = 0, height = 0;
    if (!parse_size(options.size, width, height)) {
        std::cerr << "mote render: --size must be WxH, whole numbers in [1, " << kMaxImageSide << "], got '"
                  << options.size << "'\n";
        return 2;
    }
    int first = options.frame.value_or(120), last = first;
    if (options.frames && !parse_range(*options.frames, first, last)) {
        std::cerr << "mote render: --frames must be A:B, whole numbers with 0 <= A <= B <= " << kMaxFrame << ", got '"
                  << *options.frames << "'\n";
        return 2;
    }
    const bool sequence = options.frames.has_value();
    if (!options.video.empty() && !ffmpeg_available()) {
        std::cerr << "mote render: --video needs ffmpeg on the PATH; the PNG frames can be encoded later\n";
        return 2;
    }
    fs::path dir = options.out_dir;
    if (sequence && dir.empty()) dir = "frames";
    if (!dir.empty()) {
        std::error_code ec;
        fs::create_directories(dir, ec);
        if (ec) {
            std::cerr << "mote render: cannot create '" << dir.string() << "': " << ec.message() << "\n";
            return 1;
        }
    }

    std::string error;
    std::optional<RenderScene> loaded =
        options.scene.empty() ? std::optional<RenderScene>(builtin_scene()) : load_render_scene(options.scene);
    if (!loaded) return 1;  // the file's problems are printed
    RenderScene& r = *loaded;
    constexpr float degrees = std::numbers::pi_v<float> / 180.0f;
    if (options.yaw) r.view.camera.yaw = *options.yaw * degrees;
    if (options.pitch) r.view.camera.pitch = *options.pitch * degrees;
    if (options.distance) r.view.camera.distance = *options.distance;
    if (!apply_debug(options.debug, r.view.debug, error)) {
        std::cerr << "mote render: " << error << "\n";
        return 2;
    }
    std::vector<Problem> problems = render::validate(r.view, "view");
    for (std::size_t k = 0; k < r.looks.size(); ++k) {
        for (Problem& p : render::validate(r.looks[k], "emitters[" + std::to_string(k) + "].render"))
            problems.push_back(p);
    }
    if (!problems.empty()) {
        for (const Problem& p : problems) std::cerr << "mote render: " << p.message() << "\n";
        return 2;
    }

    if (const int refused = check_outputs(options, r, dir, sequence); refused != 0) return refused;

    BuiltWorld built = build_world(r.scene);
    if (!built.problems.empty()) {
        for (const Problem& p : built.problems) std::cerr << "mote render: " << p.message() << "\n";
        return 2;
    }
    std::unique_ptr<render::HeadlessRenderer> renderer =
        render::HeadlessRenderer::create(width, height, options.samples, &error);
    if (!renderer) {
        std::cerr << "mote render: " << error << "\n";
        return 1;
    }
    std::cerr << "mote render: " << r.name << ", " << width << "x" << height << ", "
              << renderer->context().description() << "\n";
    std::vector<SceneCollider> posed = r.scene.colliders;  // drawn where their motion has them
    renderer->renderer().set_volumes(r.scene.volumes);

    World& world = built.world;
    world.play();
    std::vector<render::EmitterDraw> draws(built.ids.size());
    render::Image image;
    double time = 0.0;
    const int drawn_from = std::max(0, first - trail_lead_frames(r.looks, options.dt));
    for (int frame = 0; frame <= last; ++frame) {
        if (frame >= drawn_from) {
            for (std::size_t k = 0; k < posed.size(); ++k)
                posed[k].transform = collider_pose(r.scene.colliders[k], time);
            renderer->renderer().set_world_colliders(posed);
            for (std::size_t k = 0; k < built.ids.size(); ++k) {
                draws[k] = render::emitter_draw(world, built.ids[k], r.looks[k]);
            }
            renderer->render(r.view, draws, image);
        }
        if (frame >= first) {
            const std::string path = dir.empty() ? single_image_path(options) : frame_file(dir, frame);
            if (const std::optional<std::string> why = not_a_regular_file(path)) {
                std::cerr << "mote render: " << *why << "\n";
                return 1;
            }
            // Atomically: a frame is whole or as it was, never half an image.
            if (const io::SaveResult saved = io::save_file(path, render::encode_png(image)); !saved.ok()) {
                std::cerr << "mote render: " << saved.error << "\n";
                return 1;
            }
            if (!sequence) std::cout << "wrote " << path << "\n";
        }
        if (frame == last) break;
        apply_motion(world, r.scene, built.ids, time);
        apply_collider_motion(world, r.scene, built.colliders, time + options.dt);
        world.step(options.dt);
        time += options.dt;
    }
    for (const std::string& w : renderer->renderer().warnings()) std::cerr << "mote render: warning: " << w << "\n";
    if (sequence) {
        std::cout << "wrote " << (last - first + 1) << " frames to " << dir.string() << "\n";
        if (!options.video.empty()) return encode_video(dir, first, options.dt, options.video);
    }
    return 0;
}

}  // namespace mote::cli

#else  // built without mote::render

#include <iostream>

namespace mote::cli {

void add_render_command(CLI::App& app, int& exit_code) {
    CLI::App* cmd = app.add_subcommand("render", "Render frames to PNG (not in this build)");
    cmd->allow_extras();
    cmd->callback([&exit_code] { exit_code = render_scene({}); });
}

int render_scene(const RenderOptions&) {
    std::cerr << "mote render: this mote was built without the renderer (MOTE_SKIP=render)\n";
    return 2;
}

}  // namespace mote::cli

#endif
