// A frame of a World through the headless EGL renderer (mote::render), as
// `mote render` draws one: the scene's view, each instance's look, the
// colliders where their motion has them. The image is an H x W x 4 uint8
// numpy array that owns its pixels (a copy: the renderer reuses its buffer).

#include <nanobind/ndarray.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "errors.hpp"
#include "py_types.hpp"

#ifdef MOTE_PYTHON_WITH_RENDER
#include "mote/render/renderer.hpp"
#endif

namespace nb = nanobind;

namespace mote::python {

#ifdef MOTE_PYTHON_WITH_RENDER
namespace {

namespace fs = std::filesystem;
using Pixels = nb::ndarray<nb::numpy, std::uint8_t, nb::ndim<3>>;

struct PyRenderer {
    std::unique_ptr<render::HeadlessRenderer> headless;
};

void create(PyRenderer* self, int width, int height, int samples) {
    if (width < 1 || height < 1 || width > 16384 || height > 16384) {
        throw UsageError("Renderer: width and height must be in [1, 16384], got " + std::to_string(width) + "x" +
                         std::to_string(height));
    }
    if (samples < 1 || samples > 16)
        throw UsageError("Renderer: samples must be in [1, 16], got " + std::to_string(samples));
    std::string error;
    std::unique_ptr<render::HeadlessRenderer> made = render::HeadlessRenderer::create(width, height, samples, &error);
    // No EGL display (no GPU and no Mesa) is the environment, not a bug: RuntimeError.
    if (!made) throw std::runtime_error("Renderer: no headless OpenGL context: " + error);
    new (self) PyRenderer{std::move(made)};
}

// The instance's look, its texture tried against the scene's folder first
// (docs/render.md), as `mote render` does.
render::RenderDesc look_of(const Instance& i, const fs::path& folder) {
    render::RenderDesc look = i.look != nullptr ? *i.look : render::RenderDesc{};
    const fs::path texture = look.texture.path;
    std::error_code ec;
    if (!texture.empty() && texture.is_relative() && fs::exists(folder / texture, ec)) {
        look.texture.path = (folder / texture).string();
    }
    return look;
}

Pixels draw(PyRenderer& r, PyWorld& w, std::optional<float> yaw, std::optional<float> pitch,
            std::optional<float> distance) {
    w.check_idle("Renderer.render");
    render::ViewDesc view = w.source.file.view;
    constexpr float degrees = std::numbers::pi_v<float> / 180.0f;
    if (yaw) view.camera.yaw = *yaw * degrees;
    if (pitch) view.camera.pitch = *pitch * degrees;
    if (distance) view.camera.distance = *distance;
    std::vector<Problem> problems = render::validate(view, "view");
    std::vector<render::RenderDesc> looks;
    for (const Instance& i : w.instances) {
        looks.push_back(look_of(i, w.source.folder));
        for (Problem& p : render::validate(looks.back(), "render")) problems.push_back(p);
    }
    if (!problems.empty()) throw_problems("Renderer.render", problems);

    const SceneDesc& scene = w.source.file.scene;
    std::vector<SceneCollider> posed = scene.colliders;
    for (std::size_t k = 0; k < posed.size(); ++k) posed[k].transform = collider_pose(scene.colliders[k], w.time);
    render::Renderer& renderer = r.headless->renderer();
    renderer.set_world_colliders(posed);
    renderer.set_volumes(scene.volumes);
    std::vector<render::EmitterDraw> draws;
    for (std::size_t k = 0; k < w.instances.size(); ++k) {
        draws.push_back(render::emitter_draw(w.world(), w.instances[k].id, looks[k]));
    }
    auto* image = new render::Image(r.headless->render(view, draws));
    nb::capsule owner(image, [](void* p) noexcept { delete static_cast<render::Image*>(p); });
    return Pixels(image->pixels.data(),
                  {static_cast<std::size_t>(image->height), static_cast<std::size_t>(image->width), 4}, owner);
}

}  // namespace

void bind_render(nb::module_& m) {
    m.attr("HAS_RENDER") = true;
    nb::class_<PyRenderer>(m, "Renderer", "the headless EGL renderer: images of a World")
        .def("__init__", &create, nb::arg("width") = 640, nb::arg("height") = 360, nb::arg("samples") = 1,
             "RuntimeError when no headless OpenGL context can be made")
        .def_prop_ro("width", [](const PyRenderer& r) { return r.headless->width(); })
        .def_prop_ro("height", [](const PyRenderer& r) { return r.headless->height(); })
        .def_prop_ro("context", [](const PyRenderer& r) { return r.headless->context().description(); })
        .def("render", &draw, nb::arg("world"), nb::arg("yaw") = nb::none(), nb::arg("pitch") = nb::none(),
             nb::arg("distance") = nb::none(),
             "the world now as an H x W x 4 uint8 RGBA array, first row at the top; yaw and pitch in degrees, "
             "distance in metres override the scene's camera");
}

#else

void bind_render(nb::module_& m) { m.attr("HAS_RENDER") = false; }

#endif

}  // namespace mote::python
