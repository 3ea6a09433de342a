// The curve and gradient widgets. Each is one invisible button over a canvas
// drawn with the window's draw list; which key is dragged or selected lives
// in ImGui's per-window storage under the widget's ID, as ImGui's own
// widgets keep their state.

#include "curve_editor.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>

#include <imgui.h>

namespace mote::editor::ui {
namespace {

constexpr float kKeyRadius = 4.5f;
constexpr float kPickRadius = 7.0f;

struct WidgetState {
    ImGuiStorage* storage;
    ImGuiID id;
    int dragging() const { return storage->GetInt(id, -1); }
    void set_dragging(int k) { storage->SetInt(id, k); }
    int selected() const { return storage->GetInt(id + 1, -1); }
    void set_selected(int k) { storage->SetInt(id + 1, k); }
    bool moved() const { return storage->GetBool(id + 2, false); }
    void set_moved(bool m) { storage->SetBool(id + 2, m); }
};

ImU32 to_u32(glm::vec3 c) {
    return ImGui::ColorConvertFloat4ToU32(
        ImVec4{std::clamp(c.x, 0.0f, 1.0f), std::clamp(c.y, 0.0f, 1.0f), std::clamp(c.z, 0.0f, 1.0f), 1.0f});
}

/// The t range key k may move in so the keys stay sorted.
template <typename Key>
void neighbour_bounds(const std::vector<Key>& keys, std::size_t k, float& lo, float& hi) {
    lo = k > 0 ? keys[k - 1].t : 0.0f;
    hi = k + 1 < keys.size() ? keys[k + 1].t : 1.0f;
    lo = std::min(lo, 1.0f);
    hi = std::max(hi, lo);
}

/// The key nearest `mouse` on screen within the pick radius, or -1.
/// The clicks curves and gradients share: a double-click on empty space adds
/// `new_key()` in t order (at most kMaxCurveKeys), a click on key `under`
/// starts dragging it, a right-click deletes it. Call while hovered.
template <typename Key, typename NewKey>
void key_clicks(std::vector<Key>& keys, int under, WidgetState& state, CurveEdit& edit, NewKey new_key) {
    if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left) && under < 0 && keys.size() < render::kMaxCurveKeys) {
        const Key key = new_key();
        const auto at =
            std::upper_bound(keys.begin(), keys.end(), key.t, [](float t, const Key& k) { return t < k.t; });
        const auto inserted = keys.insert(at, key);
        state.set_selected(static_cast<int>(inserted - keys.begin()));
        state.set_dragging(-1);
        edit.changed = edit.ended = true;
    } else if (ImGui::IsMouseClicked(ImGuiMouseButton_Left) && under >= 0) {
        state.set_dragging(under);
        state.set_selected(under);
        state.set_moved(false);
    } else if (ImGui::IsMouseClicked(ImGuiMouseButton_Right) && under >= 0) {
        keys.erase(keys.begin() + under);
        state.set_selected(-1);
        state.set_dragging(-1);
        edit.changed = edit.ended = true;
    }
}

template <typename Position>
int pick(std::size_t count, ImVec2 mouse, Position position) {
    int best = -1;
    float best_d2 = kPickRadius * kPickRadius;
    for (std::size_t k = 0; k < count; ++k) {
        const ImVec2 p = position(k);
        const float dx = p.x - mouse.x;
        const float dy = p.y - mouse.y;
        const float d2 = dx * dx + dy * dy;
        if (d2 <= best_d2) {
            best_d2 = d2;
            best = static_cast<int>(k);
        }
    }
    return best;
}

}  // namespace

CurveEdit curve_editor(const char* id, render::Curve& curve, float lo, float hi) {
    CurveEdit edit;
    std::vector<render::CurveKey>& keys = curve.keys;
    for (const render::CurveKey& k : keys) hi = std::max(hi, k.value);  // a key typed above the range stays visible
    const float span = hi > lo ? hi - lo : 1.0f;

    const ImVec2 size{std::max(ImGui::GetContentRegionAvail().x, 120.0f), ImGui::GetFontSize() * 7.0f};
    const ImVec2 p0 = ImGui::GetCursorScreenPos();
    const ImVec2 p1{p0.x + size.x, p0.y + size.y};
    ImGui::InvisibleButton(id, size, ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
    const bool hovered = ImGui::IsItemHovered();
    WidgetState state{ImGui::GetStateStorage(), ImGui::GetID(id)};

    // Keys are placed inside an inset, so the ones at the ends stay whole.
    const ImVec2 q0{p0.x + kPickRadius, p0.y + kPickRadius};
    const ImVec2 inner{size.x - 2.0f * kPickRadius, size.y - 2.0f * kPickRadius};
    const float bottom = q0.y + inner.y;
    auto to_screen = [&](float t, float v) {
        return ImVec2{q0.x + std::clamp(t, 0.0f, 1.0f) * inner.x, bottom - (v - lo) / span * inner.y};
    };
    auto key_at = [&](std::size_t k) { return to_screen(keys[k].t, keys[k].value); };
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    const float mouse_t = std::clamp((mouse.x - q0.x) / inner.x, 0.0f, 1.0f);
    const float mouse_v = std::clamp(lo + (bottom - mouse.y) / inner.y * span, lo, hi);

    // Interaction.
    const int under = hovered ? pick(keys.size(), mouse, key_at) : -1;
    if (hovered) key_clicks(keys, under, state, edit, [&] { return render::CurveKey{mouse_t, mouse_v}; });
    const int dragging = state.dragging();
    if (dragging >= 0 && dragging < static_cast<int>(keys.size())) {
        if (ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
            if (ImGui::GetIO().MouseDelta.x != 0.0f || ImGui::GetIO().MouseDelta.y != 0.0f) {
                float t_lo = 0.0f;
                float t_hi = 1.0f;
                neighbour_bounds(keys, static_cast<std::size_t>(dragging), t_lo, t_hi);
                render::CurveKey& k = keys[static_cast<std::size_t>(dragging)];
                k.t = std::clamp(mouse_t, t_lo, t_hi);
                k.value = mouse_v;
                state.set_moved(true);
                edit.changed = true;
            }
        } else {
            edit.ended = state.moved();
            state.set_dragging(-1);
        }
    } else if (dragging >= 0) {
        state.set_dragging(-1);
    }

    // Drawing: background, quarter grid, the curve held flat past its end keys, the keys.
    ImDrawList* draw = ImGui::GetWindowDrawList();
    draw->AddRectFilled(p0, p1, ImGui::GetColorU32(ImGuiCol_FrameBg), 3.0f);
    const ImU32 grid = ImGui::GetColorU32(ImGuiCol_Border);
    for (int i = 0; i <= 4; ++i) {
        const float x = q0.x + inner.x * static_cast<float>(i) / 4.0f;
        const float y = q0.y + inner.y * static_cast<float>(i) / 4.0f;
        draw->AddLine(ImVec2{x, p0.y}, ImVec2{x, p1.y}, grid);
        draw->AddLine(ImVec2{p0.x, y}, ImVec2{p1.x, y}, grid);
    }
    const ImU32 line = ImGui::GetColorU32(ImGuiCol_PlotLines);
    draw->PushClipRect(p0, p1, true);
    if (keys.empty()) {
        draw->AddLine(to_screen(0.0f, 1.0f), to_screen(1.0f, 1.0f), line, 1.5f);
    } else {
        draw->AddLine(to_screen(0.0f, keys.front().value), key_at(0), line, 1.5f);
        for (std::size_t k = 0; k + 1 < keys.size(); ++k) draw->AddLine(key_at(k), key_at(k + 1), line, 1.5f);
        draw->AddLine(key_at(keys.size() - 1), to_screen(1.0f, keys.back().value), line, 1.5f);
    }
    draw->PopClipRect();
    const int selected = state.selected();
    for (std::size_t k = 0; k < keys.size(); ++k) {
        const bool active = static_cast<int>(k) == selected || static_cast<int>(k) == under;
        draw->AddCircleFilled(key_at(k), kKeyRadius,
                              ImGui::GetColorU32(active ? ImGuiCol_PlotLinesHovered : ImGuiCol_Text));
    }
    char range[64];
    std::snprintf(range, sizeof range, "%.2g", static_cast<double>(hi));
    draw->AddText(ImVec2{p0.x + 3.0f, p0.y + 1.0f}, ImGui::GetColorU32(ImGuiCol_TextDisabled), range);
    std::snprintf(range, sizeof range, "%.2g", static_cast<double>(lo));
    draw->AddText(ImVec2{p0.x + 3.0f, p1.y - ImGui::GetFontSize() - 1.0f}, ImGui::GetColorU32(ImGuiCol_TextDisabled),
                  range);
    if (hovered && under < 0 && dragging < 0) {
        ImGui::SetTooltip(keys.empty() ? "empty: 1 everywhere\ndouble-click: add a key"
                                       : "t %.2f, value %.2f\ndouble-click: add a key\ndrag a key: move it\n"
                                         "right-click a key: delete it",
                          static_cast<double>(mouse_t), static_cast<double>(mouse_v));
    }

    // The selected key, typed.
    if (selected >= 0 && selected < static_cast<int>(keys.size())) {
        render::CurveKey& k = keys[static_cast<std::size_t>(selected)];
        float t_lo = 0.0f;
        float t_hi = 1.0f;
        neighbour_bounds(keys, static_cast<std::size_t>(selected), t_lo, t_hi);
        ImGui::PushID(id);
        const float width = ImGui::CalcItemWidth() * 0.5f;
        ImGui::SetNextItemWidth(width);
        if (ImGui::DragFloat("##key_t", &k.t, 0.005f, t_lo, t_hi, "t %.3f", ImGuiSliderFlags_AlwaysClamp)) {
            edit.changed = true;
        }
        edit.ended |= ImGui::IsItemDeactivatedAfterEdit();
        ImGui::SameLine();
        ImGui::SetNextItemWidth(width);
        if (ImGui::DragFloat("##key_value", &k.value, 0.005f, lo, hi, "value %.3f")) edit.changed = true;
        edit.ended |= ImGui::IsItemDeactivatedAfterEdit();
        ImGui::SameLine();
        ImGui::TextDisabled("key %d of %zu", selected + 1, keys.size());
        ImGui::PopID();
    } else {
        ImGui::TextDisabled("%zu keys (at most %zu)", keys.size(), render::kMaxCurveKeys);
    }
    return edit;
}

CurveEdit gradient_editor(const char* id, render::Gradient& gradient) {
    CurveEdit edit;
    std::vector<render::GradientKey>& keys = gradient.keys;
    const float strip = ImGui::GetFontSize() * 1.5f;
    const float marker = ImGui::GetFontSize() * 0.8f;
    const ImVec2 size{std::max(ImGui::GetContentRegionAvail().x, 120.0f), strip + marker};
    const ImVec2 p0 = ImGui::GetCursorScreenPos();
    const ImVec2 p1{p0.x + size.x, p0.y + size.y};
    ImGui::InvisibleButton(id, size, ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
    const bool hovered = ImGui::IsItemHovered();
    WidgetState state{ImGui::GetStateStorage(), ImGui::GetID(id)};

    // The strip is inset by half a marker, so the markers at t = 0 and 1 stay whole.
    const float x0 = p0.x + marker * 0.5f;
    const float width = size.x - marker;
    auto marker_at = [&](std::size_t k) {
        return ImVec2{x0 + std::clamp(keys[k].t, 0.0f, 1.0f) * width, p0.y + strip + marker * 0.5f};
    };
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    const float mouse_t = std::clamp((mouse.x - x0) / width, 0.0f, 1.0f);
    // Markers are picked by x alone anywhere over the widget: they are small.
    const int under = hovered ? pick(keys.size(), ImVec2{mouse.x, p0.y + strip + marker * 0.5f}, marker_at) : -1;

    if (hovered) {
        key_clicks(keys, under, state, edit, [&] {
            return render::GradientKey{mouse_t, render::evaluate(gradient, mouse_t)};
        });
    }
    const int dragging = state.dragging();
    if (dragging >= 0 && dragging < static_cast<int>(keys.size())) {
        if (ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
            if (ImGui::GetIO().MouseDelta.x != 0.0f) {
                float t_lo = 0.0f;
                float t_hi = 1.0f;
                neighbour_bounds(keys, static_cast<std::size_t>(dragging), t_lo, t_hi);
                keys[static_cast<std::size_t>(dragging)].t = std::clamp(mouse_t, t_lo, t_hi);
                state.set_moved(true);
                edit.changed = true;
            }
        } else {
            edit.ended = state.moved();
            state.set_dragging(-1);
        }
    } else if (dragging >= 0) {
        state.set_dragging(-1);
    }

    ImDrawList* draw = ImGui::GetWindowDrawList();
    constexpr int kSteps = 64;
    for (int i = 0; i < kSteps; ++i) {
        const float a = static_cast<float>(i) / kSteps;
        const float b = static_cast<float>(i + 1) / kSteps;
        const ImU32 ca = to_u32(render::evaluate(gradient, a));
        const ImU32 cb = to_u32(render::evaluate(gradient, b));
        draw->AddRectFilledMultiColor(ImVec2{x0 + a * width, p0.y}, ImVec2{x0 + b * width, p0.y + strip}, ca, cb, cb,
                                      ca);
    }
    draw->AddRect(ImVec2{x0, p0.y}, ImVec2{x0 + width, p0.y + strip}, ImGui::GetColorU32(ImGuiCol_Border));
    const int selected = state.selected();
    for (std::size_t k = 0; k < keys.size(); ++k) {
        const ImVec2 c = marker_at(k);
        const float h = marker * 0.5f;
        const bool active = static_cast<int>(k) == selected || static_cast<int>(k) == under;
        draw->AddTriangleFilled(ImVec2{c.x, c.y - h}, ImVec2{c.x - h, c.y + h}, ImVec2{c.x + h, c.y + h},
                                to_u32(keys[k].color));
        draw->AddTriangle(ImVec2{c.x, c.y - h}, ImVec2{c.x - h, c.y + h}, ImVec2{c.x + h, c.y + h},
                          ImGui::GetColorU32(active ? ImGuiCol_PlotLinesHovered : ImGuiCol_Text), active ? 2.0f : 1.0f);
    }
    if (hovered && under < 0 && dragging < 0) {
        ImGui::SetTooltip(keys.empty() ? "empty: white everywhere\ndouble-click: add a key"
                                       : "t %.2f\ndouble-click: add a key\ndrag a marker: move it\n"
                                         "right-click a marker: delete it",
                          static_cast<double>(mouse_t));
    }

    if (selected >= 0 && selected < static_cast<int>(keys.size())) {
        render::GradientKey& k = keys[static_cast<std::size_t>(selected)];
        float t_lo = 0.0f;
        float t_hi = 1.0f;
        neighbour_bounds(keys, static_cast<std::size_t>(selected), t_lo, t_hi);
        ImGui::PushID(id);
        ImGui::SetNextItemWidth(ImGui::GetFontSize() * 5.0f);
        if (ImGui::DragFloat("##t", &k.t, 0.005f, t_lo, t_hi, "t %.3f", ImGuiSliderFlags_AlwaysClamp)) {
            edit.changed = true;
        }
        edit.ended |= ImGui::IsItemDeactivatedAfterEdit();
        ImGui::SameLine();
        ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x);
        if (ImGui::ColorEdit3("##color", &k.color.x, ImGuiColorEditFlags_Float | ImGuiColorEditFlags_HDR)) {
            edit.changed = true;
        }
        edit.ended |= ImGui::IsItemDeactivatedAfterEdit();
        ImGui::PopID();
    } else {
        ImGui::TextDisabled("%zu keys (at most %zu)", keys.size(), render::kMaxCurveKeys);
    }
    return edit;
}

}  // namespace mote::editor::ui
