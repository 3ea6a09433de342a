#include "trail_preview.hpp"

#include <algorithm>

#include <imgui.h>

#include "mote/render/curve.hpp"

namespace mote::editor::ui {
namespace {

// The particle's colour where it is born: what an inheriting trail starts from.
vec3 birth_color(const render::ColorDesc& c) {
    if (c.driver == render::Driver::constant) return c.base;
    if (c.source == render::ColorSource::gradient) return render::evaluate(c.gradient, 0.0f);
    return c.base * render::evaluate(c.curve, 0.0f);
}

ImU32 to_u32(vec3 rgb, float alpha) {
    return ImGui::ColorConvertFloat4ToU32(ImVec4{std::clamp(rgb.x, 0.0f, 1.0f), std::clamp(rgb.y, 0.0f, 1.0f),
                                                 std::clamp(rgb.z, 0.0f, 1.0f), std::clamp(alpha, 0.0f, 1.0f)});
}

}  // namespace

void trail_preview(const char* id, const render::RenderDesc& look) {
    const render::TrailDesc& trail = look.trail;
    const float height = ImGui::GetFontSize() * 2.5f;
    const ImVec2 size{std::max(ImGui::GetContentRegionAvail().x, 120.0f), height};
    const ImVec2 p0 = ImGui::GetCursorScreenPos();
    ImGui::InvisibleButton(id, size);
    const bool hovered = ImGui::IsItemHovered();

    constexpr int kSteps = 64;
    float widest = 1.0f;  // the strip's height is the width multiplier, scaled down when it passes 1
    for (int i = 0; i <= kSteps; ++i) {
        widest = std::max(widest, render::evaluate(trail.width_over_trail, static_cast<float>(i) / kSteps));
    }
    const vec3 tint = trail.inherit_color ? birth_color(look.color) : vec3{1.0f};
    const float opacity = trail.inherit_color ? look.opacity.base : 1.0f;
    const float mid = p0.y + height * 0.5f;
    const float half = height * 0.45f / widest;

    ImDrawList* draw = ImGui::GetWindowDrawList();
    draw->AddRectFilled(p0, ImVec2{p0.x + size.x, p0.y + size.y}, IM_COL32(20, 20, 24, 255));
    for (int i = 0; i < kSteps; ++i) {
        const float a = static_cast<float>(i) / kSteps;
        const float b = static_cast<float>(i + 1) / kSteps;
        const float u = 0.5f * (a + b);
        const float ha = half * render::evaluate(trail.width_over_trail, a);
        const float hb = half * render::evaluate(trail.width_over_trail, b);
        const ImU32 color = to_u32(tint * render::evaluate(trail.color_over_trail, u),
                                   opacity * render::evaluate(trail.opacity_over_trail, u));
        const float xa = p0.x + a * size.x;
        const float xb = p0.x + b * size.x;
        draw->AddQuadFilled(ImVec2{xa, mid - ha}, ImVec2{xb, mid - hb}, ImVec2{xb, mid + hb}, ImVec2{xa, mid + ha},
                            color);
    }
    draw->AddRect(p0, ImVec2{p0.x + size.x, p0.y + size.y}, ImGui::GetColorU32(ImGuiCol_Border));
    if (hovered) {
        ImGui::SetTooltip(trail.mode == render::TrailMode::ribbon
                              ? "the ribbon from its newest particle (left) to its oldest (right)"
                              : "the trail from the particle (left) to the tail, max_time old (right)");
    }
}

}  // namespace mote::editor::ui
