// The emitter preview renders one instance with a renderer of its own into
// its own offscreen target while the window is built, as the viewport does.
// Its camera frames the emitter's bounds and follows them smoothly, so a
// moving or growing emitter stays in view; dragging orbits it.

#include "look_previews.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <epoxy/gl.h>
#include <imgui.h>

#include "mote/render/image.hpp"
#include "mote/render/particle_look.hpp"

namespace mote::editor::ui {
namespace {

constexpr float kOrbitPerPixel = 0.008f;  // radians
constexpr float kFollow = 0.1f;           // of the way to the framing each frame

ImTextureID texture_id(std::uint32_t texture) {
    return reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(texture));
}

bool finite(vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// The target and distance that show the emitter's bounds (or its place and a
// metre around it before it has particles).
void framing(const World& world, EmitterId id, float fov_y, vec3& target, float& distance) {
    const EmitterStats& stats = world.stats(id);
    target = world.transform(id).position;
    float radius = 1.0f;
    if (stats.alive > 0 && finite(stats.bounds.min) && finite(stats.bounds.max)) {
        target = 0.5f * (stats.bounds.min + stats.bounds.max);
        radius = std::max(0.5f * glm::length(stats.bounds.max - stats.bounds.min), 0.25f);
    }
    distance = 1.2f * radius / std::sin(0.5f * fov_y);
}

}  // namespace

std::unique_ptr<LookPreviews> LookPreviews::create(std::string* error) {
    std::unique_ptr<render::Renderer> renderer = render::Renderer::create(error);
    if (!renderer) return nullptr;
    return std::unique_ptr<LookPreviews>(new LookPreviews(std::move(renderer)));
}

LookPreviews::LookPreviews(std::unique_ptr<render::Renderer> renderer) : renderer_(std::move(renderer)) {}

LookPreviews::~LookPreviews() {
    for (const auto& [path, id] : textures_) {
        if (id != 0) glDeleteTextures(1, &id);
    }
}

void LookPreviews::emitter(Context& c, InstanceUid uid, float height) {
    const Simulation& simulation = c.editor.simulation();
    const World& world = simulation.world();
    const EmitterId id = simulation.id(uid);
    const float width = ImGui::GetContentRegionAvail().x;
    if (id.is_null() || !world.is_valid(id) || width < 16.0f) {
        ImGui::TextDisabled("(not in the simulation: fix its problems to preview it)");
        return;
    }
    const Document& doc = c.editor.document();
    vec3 target{0.0f};
    float distance = 1.0f;
    framing(world, id, camera_.fov_y, target, distance);
    if (framed_ != uid) {
        camera_ = doc.file.view.camera;
        camera_.target = target;
        camera_.distance = distance;
        framed_ = uid;
    } else {
        camera_.target += (target - camera_.target) * kFollow;
        camera_.distance += (distance - camera_.distance) * kFollow;
    }
    camera_.distance = std::clamp(camera_.distance, 2.0f * camera_.near_plane, 0.5f * camera_.far_plane);

    static const render::RenderDesc kDefaultLook{};
    const std::shared_ptr<render::RenderDesc> look = doc.look(uid);
    const render::EmitterDraw draw = render::emitter_draw(world, id, look ? *look : kDefaultLook);
    render::ViewDesc view = doc.file.view;
    view.camera = camera_;
    view.debug.ground_grid = view.debug.axes = false;
    const int w = static_cast<int>(width), h = static_cast<int>(height);
    if (target_.bind(w, h)) renderer_->draw(view, {&draw, 1}, w, h);
    OffscreenTarget::unbind();

    const ImVec2 origin = ImGui::GetCursorScreenPos();
    ImGui::InvisibleButton("##emitter_preview", ImVec2{width, height});
    ImGui::GetWindowDrawList()->AddImage(texture_id(target_.texture()), origin,
                                         ImVec2{origin.x + width, origin.y + height}, ImVec2{0, 1}, ImVec2{1, 0});
    if (ImGui::IsItemActive()) {
        const ImVec2 d = ImGui::GetIO().MouseDelta;
        camera_.yaw -= d.x * kOrbitPerPixel;
        camera_.pitch = std::clamp(camera_.pitch + d.y * kOrbitPerPixel, -1.55f, 1.55f);
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("this emitter alone; drag to orbit");
}

std::uint32_t LookPreviews::texture(const std::string& path) {
    const auto found = textures_.find(path);
    if (found != textures_.end()) return found->second;
    const render::Image image = render::read_png(path);
    GLuint id = 0;
    if (!image.empty()) {
        glGenTextures(1, &id);
        glBindTexture(GL_TEXTURE_2D, id);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                     image.pixels.data());
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glBindTexture(GL_TEXTURE_2D, 0);
    }
    textures_.emplace(path, id);
    return id;
}

void LookPreviews::flipbook(const render::RenderDesc& look, float age, float lifetime) {
    const render::FlipbookDesc& f = look.texture.flipbook;
    if (look.texture.kind != render::TextureDesc::Kind::png || look.texture.path.empty()) {
        ImGui::TextDisabled("(a flipbook needs a PNG sheet)");
        return;
    }
    const std::uint32_t sheet = texture(look.texture.path);
    if (sheet == 0) {
        ImGui::TextDisabled("(cannot read %s)", look.texture.path.c_str());
        return;
    }
    const std::uint32_t columns = std::clamp(f.columns, 1u, render::kMaxFlipbookTiles);
    const std::uint32_t rows = std::clamp(f.rows, 1u, render::kMaxFlipbookTiles);
    const float side = std::min(ImGui::GetContentRegionAvail().x, ImGui::GetFontSize() * 10.0f);
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    ImGui::Dummy(ImVec2{side, side});
    ImDrawList* draw = ImGui::GetWindowDrawList();
    draw->AddImage(texture_id(sheet), origin, ImVec2{origin.x + side, origin.y + side});
    const float cw = side / static_cast<float>(columns), ch = side / static_cast<float>(rows);
    for (std::uint32_t k = 1; k < columns; ++k) {
        const float x = origin.x + cw * static_cast<float>(k);
        draw->AddLine(ImVec2{x, origin.y}, ImVec2{x, origin.y + side}, IM_COL32(255, 255, 255, 90));
    }
    for (std::uint32_t k = 1; k < rows; ++k) {
        const float y = origin.y + ch * static_cast<float>(k);
        draw->AddLine(ImVec2{origin.x, y}, ImVec2{origin.x + side, y}, IM_COL32(255, 255, 255, 90));
    }
    // A particle living in a loop: its age, a speed swept through the range, a new id each second.
    const float life = lifetime > 0.0f ? std::fmod(age, lifetime) / lifetime : 0.0f;
    const float sweep = 0.5f + 0.5f * std::sin(age);
    const float speed = f.range.from + (f.range.to - f.range.from) * sweep;
    const render::FlipbookFrame frame = render::flipbook_frame(
        f, life, lifetime > 0.0f ? std::fmod(age, lifetime) : age, speed, static_cast<std::uint32_t>(age));
    auto outline = [&](std::uint32_t index, ImU32 color) {
        const std::uint32_t column = index % columns, row = index / columns;  // a whole row
        const float x = origin.x + cw * static_cast<float>(column);
        const float y = origin.y + ch * static_cast<float>(row);
        draw->AddRect(ImVec2{x, y}, ImVec2{x + cw, y + ch}, color, 0.0f, 0, 2.0f);
    };
    if (frame.blend > 0.0f) {
        outline(frame.second, IM_COL32(255, 200, 40, static_cast<int>(255.0f * frame.blend)));
    }
    outline(frame.first, IM_COL32(255, 200, 40, 255));
    ImGui::TextDisabled("frame %u of %u", frame.first, render::flipbook_frames(f));
}

}  // namespace mote::editor::ui
