// The scene is drawn into an offscreen framebuffer while the window is
// built (Renderer::draw binds nothing of ImGui's), then shown as an image
// flipped vertically (OpenGL's rows start at the bottom). The image is one
// invisible button, so ImGui decides who gets the mouse.

#include "viewport_window.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>

#include <epoxy/gl.h>

#include "mote/render/camera.hpp"

#include "field_widgets.hpp"
#include "layout.hpp"

namespace mote::editor::ui {
namespace {

constexpr float kOrbitPerPixel = 0.008f;  // radians
constexpr float kMaxPitch = 1.55f;        // just inside pi/2
constexpr float kZoomPerNotch = 0.88f;

ImTextureID texture_id(std::uint32_t texture) {
    return reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(texture));
}

}  // namespace

std::unique_ptr<Viewport> Viewport::create(std::string* error) {
    std::unique_ptr<render::Renderer> renderer = render::Renderer::create(error);
    if (!renderer) return nullptr;
    return std::unique_ptr<Viewport>(new Viewport(std::move(renderer)));
}

Viewport::Viewport(std::unique_ptr<render::Renderer> renderer) : renderer_(std::move(renderer)) {}

void Viewport::render_scene(const Editor& editor, int width, int height) {
    const Document& doc = editor.document();
    const Simulation& simulation = editor.simulation();
    const World& world = simulation.world();
    static const render::RenderDesc kDefaultLook{};
    draws_.clear();
    particles_ = 0;
    for (const InstanceUid uid : doc.uids) {
        const EmitterId id = simulation.id(uid);
        if (id.is_null() || !world.is_valid(id)) continue;
        const std::shared_ptr<render::RenderDesc> look = doc.look(uid);  // owned by the document, alive this frame
        draws_.push_back(render::emitter_draw(world, id, look ? *look : kDefaultLook));
        particles_ += world.stats(id).alive;
    }
    render::ViewDesc view = doc.file.view;
    view.camera = editor.camera;
    if (!target_.bind(width, height)) {
        OffscreenTarget::unbind();
        return;
    }
    // Where the simulation has them: a collider's motion moves it on the scene clock.
    posed_colliders_ = doc.file.scene.colliders;
    for (SceneCollider& c : posed_colliders_) {
        if (validate(c).empty()) c.transform = collider_pose(c, simulation.time());
    }
    renderer_->set_world_colliders(posed_colliders_);
    renderer_->set_volumes(doc.file.scene.volumes);
    renderer_->draw(view, draws_, width, height);
    OffscreenTarget::unbind();
    const std::span<const std::string> warnings = renderer_->warnings();
    for (; warnings_printed_ < warnings.size(); ++warnings_printed_) {
        std::cerr << "mote-editor: " << warnings[warnings_printed_] << "\n";
    }
}

void Viewport::toolbar(Context& c) {
    Editor& editor = c.editor;
    if (ImGui::Button("Debug drawing")) ImGui::OpenPopup("debug_drawing");
    if (ImGui::BeginPopup("debug_drawing")) {
        render::ViewDesc view = editor.document().file.view;
        render::DebugDrawDesc& d = view.debug;
        Form form(editor.view_problems());
        form.checkbox("Boundaries", "debug.boundary", d.boundary, {"", "", "plane, sphere or box, orange"});
        form.checkbox("Spawn shapes", "debug.spawn_shape", d.spawn_shape, {"", "", "cyan"});
        form.checkbox("Colliders", "debug.colliders", d.colliders, {"", "", "a circle of each sphere collider, green"});
        form.checkbox("Bounds", "debug.bounds", d.bounds, {"", "", "each emitter's EmitterStats::bounds, yellow"});
        form.checkbox("Ground grid", "debug.ground_grid", d.ground_grid);
        form.checkbox("Axes", "debug.axes", d.axes, {"", "", "x red, y green, z blue"});
        ImGui::SetNextItemWidth(ImGui::GetFontSize() * 8.0f);
        form.drag("Grid spacing", "debug.grid_spacing", d.grid_spacing, {"m", "> 0"}, 0.05f, 0.01f, 100.0f);
        ImGui::SetNextItemWidth(ImGui::GetFontSize() * 8.0f);
        form.drag("Grid half size", "debug.grid_half_size", d.grid_half_size, {"m", "> 0"}, 0.1f, 0.1f, 500.0f);
        ImGui::Separator();
        form.checkbox("Ground", "ground.visible", view.ground.visible, {"", "", "the plane particle lights fall on"});
        ImGui::SetNextItemWidth(ImGui::GetFontSize() * 8.0f);
        form.drag("Ground height", "ground.height", view.ground.height, {"m", "finite"}, 0.05f);
        ImGui::SetNextItemWidth(ImGui::GetFontSize() * 12.0f);
        form.color("Background", "background", view.background, {"linear RGB", "each 0 .. 1"});
        ImGui::Separator();
        render::OutputDesc& out = view.output;
        form.checkbox("sRGB output", "output.srgb", out.srgb,
                      {"", "", "encode with the sRGB curve; off: linear values, as files before version 6"});
        form.checkbox("HDR", "output.hdr", out.hdr, {"", "", "light may add past 1, then a tone map"});
        if (out.hdr) {
            ImGui::SetNextItemWidth(ImGui::GetFontSize() * 8.0f);
            form.combo("Tone map", "output.tone_map", out.tone_map, {"clamp", "reinhard", "aces"},
                       {"", "", "clamp clips; reinhard c / (1 + c); aces: filmic"});
            ImGui::SetNextItemWidth(ImGui::GetFontSize() * 8.0f);
            form.drag("Exposure", "output.exposure", out.exposure, {"", "> 0", "light scaled before the tone map"},
                      0.01f, 0.01f, 100.0f);
        }
        apply(editor, form, [&](const std::string& key) { editor.edit_view(view, key); });
        ImGui::EndPopup();
    }
    ImGui::SameLine();
    ImGui::BeginDisabled(editor.selected() == 0);
    if (ImGui::Button("Frame (F)")) editor.frame_selection();
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (ImGui::Button("Store camera")) editor.store_camera();
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("the scene's view takes this camera (saved with the scene)");
    ImGui::SameLine();
    if (ImGui::Button("Reset camera")) editor.camera = editor.document().file.view.camera;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("back to the scene's stored camera");
    ImGui::SameLine();
    ImGui::TextDisabled("(?)");
    if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip("left-drag: orbit\nright- or middle-drag: pan\nwheel: zoom\nF: frame the selection");
    }
}

void Viewport::camera_input(Editor& editor, float height_pixels) {
    render::OrbitCamera& camera = editor.camera;
    const ImGuiIO& io = ImGui::GetIO();
    if (ImGui::IsItemActive() && (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f)) {
        if (ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
            camera.yaw -= io.MouseDelta.x * kOrbitPerPixel;
            camera.pitch = std::clamp(camera.pitch + io.MouseDelta.y * kOrbitPerPixel, -kMaxPitch, kMaxPitch);
        } else if (ImGui::IsMouseDown(ImGuiMouseButton_Right) || ImGui::IsMouseDown(ImGuiMouseButton_Middle)) {
            const glm::mat4 view = render::view_matrix(camera);
            const vec3 right{view[0][0], view[1][0], view[2][0]};
            const vec3 up{view[0][1], view[1][1], view[2][1]};
            const float view_height = 2.0f * camera.distance * std::tan(0.5f * camera.fov_y);  // at the target (m)
            const float per_pixel = view_height / std::max(height_pixels, 1.0f);
            camera.target += (-io.MouseDelta.x * right + io.MouseDelta.y * up) * per_pixel;
        }
    }
    if (ImGui::IsItemHovered() && io.MouseWheel != 0.0f) {
        camera.distance = std::clamp(camera.distance * std::pow(kZoomPerNotch, io.MouseWheel), 2.0f * camera.near_plane,
                                     0.5f * camera.far_plane);
    }
}

void Viewport::overlay(const Context& c, ImVec2 origin) const {
    const Editor& editor = c.editor;
    char text[160];
    std::snprintf(text, sizeof text, "%.1f ms frame, %.2f ms simulation\n%u particles", c.ui.frame_ms,
                  editor.profiler().size() > 0 ? editor.profiler().latest().step_ms : 0.0, particles_);
    ImDrawList* draw = ImGui::GetWindowDrawList();
    const ImVec2 size = ImGui::CalcTextSize(text);
    const ImVec2 at{origin.x + 8.0f, origin.y + 8.0f};
    draw->AddRectFilled(ImVec2{at.x - 4.0f, at.y - 3.0f}, ImVec2{at.x + size.x + 4.0f, at.y + size.y + 3.0f},
                        IM_COL32(0, 0, 0, 140), 3.0f);
    draw->AddText(at, IM_COL32(230, 230, 235, 255), text);
}

void Viewport::draw(Context& c) {
    place_next_window(Pane::viewport, c.ui.reset_layout);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2{4.0f, 4.0f});
    const bool open =
        ImGui::Begin("Viewport", nullptr, ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse);
    ImGui::PopStyleVar();
    if (!open) {
        ImGui::End();
        return;
    }
    toolbar(c);
    // The image in points; the texture in framebuffer pixels (more on HiDPI screens).
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const ImVec2 size{std::max(std::floor(avail.x), 1.0f), std::max(std::floor(avail.y), 1.0f)};
    const ImVec2 scale = ImGui::GetIO().DisplayFramebufferScale;
    render_scene(c.editor, std::max(static_cast<int>(size.x * scale.x), 1),
                 std::max(static_cast<int>(size.y * scale.y), 1));

    const ImVec2 origin = ImGui::GetCursorScreenPos();
    ImGui::InvisibleButton(
        "##scene", size,
        ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight | ImGuiButtonFlags_MouseButtonMiddle);
    camera_input(c.editor, size.y);
    ImGui::GetWindowDrawList()->AddImage(texture_id(target_.texture()), origin,
                                         ImVec2{origin.x + size.x, origin.y + size.y}, ImVec2{0.0f, 1.0f},
                                         ImVec2{1.0f, 0.0f});
    overlay(c, origin);
    c.ui.viewport = {origin.x, origin.y, size.x, size.y};
    ImGui::End();
}

}  // namespace mote::editor::ui
