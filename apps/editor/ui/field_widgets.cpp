// Fields: one ImGui widget each, inside an ID scope named by the field's
// path (so two "Radius" labels in one panel never share state), followed by
// its tooltip and its problem.

#include "field_widgets.hpp"

#include <algorithm>
#include <cmath>
#include <string_view>
#include <unordered_map>

#include <glm/common.hpp>
#include <imgui.h>
#include <imgui_stdlib.h>

#include "mote/io/angles.hpp"

#include "curve_editor.hpp"

namespace mote::editor::ui {
namespace {

const ImVec4 kProblemColor{1.0f, 0.35f, 0.3f, 1.0f};
const ImVec4 kPathColor{0.6f, 0.62f, 0.68f, 1.0f};

/// Pushes the field's path as the ID for the widgets it draws.
class IdScope {
public:
    explicit IdScope(const std::string& path) { ImGui::PushID(path.c_str()); }
    ~IdScope() { ImGui::PopID(); }
    IdScope(const IdScope&) = delete;
    IdScope& operator=(const IdScope&) = delete;
};

/// Whether `problem` is at `field` or inside it; every path is inside "".
bool matches(std::string_view field, std::string_view problem) {
    if (field.empty()) return true;
    if (problem.size() < field.size() || problem.substr(0, field.size()) != field) return false;
    if (problem.size() == field.size()) return true;
    const char next = problem[field.size()];
    return next == '.' || next == '[';
}

std::string describe(const Problem& p) { return p.value.empty() ? p.rule : p.rule + ", got " + p.value; }

void tooltip(const std::string& path, const FieldInfo& info, const Problem* problem) {
    ImGui::BeginTooltip();
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 28.0f);
    ImGui::TextColored(kPathColor, "%s", path.c_str());
    if (info.unit[0] != '\0') ImGui::Text("unit: %s", info.unit);
    if (info.range[0] != '\0') ImGui::Text("range: %s", info.range);
    if (info.note[0] != '\0') ImGui::TextUnformatted(info.note);
    if (problem) ImGui::TextColored(kProblemColor, "%s", problem->message().c_str());
    ImGui::PopTextWrapPos();
    ImGui::EndTooltip();
}

/// Euler angles being edited, by widget: the quaternion they made and the
/// angles typed, so the next frame shows the same angles.
struct EulerEntry {
    quat made{1.0f, 0.0f, 0.0f, 0.0f};
    vec3 degrees{0.0f};
};
std::unordered_map<ImGuiID, EulerEntry>& euler_cache() {
    static std::unordered_map<ImGuiID, EulerEntry> cache;
    return cache;
}

}  // namespace

Form::Form(std::vector<Problem> problems) : problems_(std::move(problems)) {}

const Problem* Form::problem(const std::string& path) const {
    for (const Problem& p : problems_) {
        if (matches(path, p.path)) return &p;
    }
    return nullptr;
}

bool Form::shown(const Problem& p) const {
    for (const std::string& path : drawn_) {
        if (matches(path, p.path)) return true;
    }
    return false;
}

void Form::decorate(const std::string& path, const FieldInfo& info) {
    drawn_.push_back(path);
    const Problem* p = problem(path);
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) tooltip(path, info, p);
    if (p) {
        // Beside the field when it fits, else on the line under it.
        const std::string text = describe(*p);
        ImGui::SameLine();
        if (ImGui::GetContentRegionAvail().x < ImGui::CalcTextSize(text.c_str()).x) ImGui::NewLine();
        ImGui::PushTextWrapPos(0.0f);
        ImGui::TextColored(kProblemColor, "%s", text.c_str());
        ImGui::PopTextWrapPos();
        if (ImGui::IsItemHovered()) tooltip(path, info, p);
    }
}

bool Form::record(const std::string& path, bool changed, const FieldInfo& info) {
    return record(path, changed, ImGui::IsItemDeactivatedAfterEdit(), info);
}

bool Form::record(const std::string& path, bool changed, bool ended, const FieldInfo& info) {
    decorate(path, info);
    if (changed) key_ = path;
    if (ended) ended_ = true;
    return changed;
}

bool Form::checkbox(const char* label, const std::string& path, bool& value, const FieldInfo& info) {
    IdScope id(path);
    const bool changed = ImGui::Checkbox(label, &value);
    return record(path, changed, changed, info);
}

bool Form::drag(const char* label, const std::string& path, float& value, const FieldInfo& info, float speed, float min,
                float max, const char* format) {
    IdScope id(path);
    const bool changed = ImGui::DragFloat(label, &value, speed, min, max, format);
    return record(path, changed, info);
}

bool Form::drag(const char* label, const std::string& path, vec3& value, const FieldInfo& info, float speed, float min,
                float max, const char* format) {
    IdScope id(path);
    const bool changed = ImGui::DragFloat3(label, &value.x, speed, min, max, format);
    return record(path, changed, info);
}

bool Form::drag(const char* label, const std::string& path, std::uint32_t& value, const FieldInfo& info, float speed,
                std::uint32_t min, std::uint32_t max) {
    IdScope id(path);
    const bool bounded = max > min;
    const bool changed =
        ImGui::DragScalar(label, ImGuiDataType_U32, &value, speed, bounded ? &min : nullptr, bounded ? &max : nullptr);
    return record(path, changed, info);
}

bool Form::input(const char* label, const std::string& path, std::uint64_t& value, const FieldInfo& info) {
    IdScope id(path);
    const bool changed = ImGui::InputScalar(label, ImGuiDataType_U64, &value);
    return record(path, changed, info);
}

bool Form::slider(const char* label, const std::string& path, float& value, const FieldInfo& info, float min, float max,
                  const char* format) {
    IdScope id(path);
    const bool changed = ImGui::SliderFloat(label, &value, min, max, format);
    return record(path, changed, info);
}

bool Form::degrees(const char* label, const std::string& path, float& radians, const FieldInfo& info,
                   float speed_degrees, float min_degrees, float max_degrees) {
    IdScope id(path);
    float shown = io::degrees_from_radians(radians);
    const bool changed = ImGui::DragFloat(label, &shown, speed_degrees, min_degrees, max_degrees, "%.2f deg");
    if (changed) radians = io::radians_from_degrees(shown);
    return record(path, changed, info);
}

bool Form::euler_degrees(const char* label, const std::string& path, quat& value, const FieldInfo& info) {
    IdScope id(path);
    const ImGuiID key = ImGui::GetID(label);
    auto& cache = euler_cache();
    auto found = cache.find(key);
    vec3 angles = found != cache.end() && found->second.made == value ? found->second.degrees
                                                                      : io::euler_degrees_from_quat(value);
    const bool changed = ImGui::DragFloat3(label, &angles.x, 0.5f, 0.0f, 0.0f, "%.1f");
    if (changed) {
        value = io::quat_from_euler_degrees(angles);
        cache[key] = {value, angles};
    }
    return record(path, changed, info);
}

bool Form::color(const char* label, const std::string& path, vec3& value, const FieldInfo& info, bool hdr) {
    IdScope id(path);
    ImGuiColorEditFlags flags = ImGuiColorEditFlags_Float;
    if (hdr) flags |= ImGuiColorEditFlags_HDR;
    const bool changed = ImGui::ColorEdit3(label, &value.x, flags);
    return record(path, changed, info);
}

bool Form::hdr_color(const char* label, const std::string& path, vec3& value, const FieldInfo& info) {
    IdScope id(path);
    const float brightest = std::max({value.x, value.y, value.z});
    float intensity = brightest > 1.0f && std::isfinite(brightest) ? brightest : 1.0f;
    vec3 color = value / intensity;
    ImGui::BeginGroup();
    const float width = ImGui::CalcItemWidth();
    ImGui::SetNextItemWidth(width * 0.62f);
    bool changed = ImGui::ColorEdit3("##color", &color.x, ImGuiColorEditFlags_Float);
    const bool color_ended = ImGui::IsItemDeactivatedAfterEdit();
    ImGui::SameLine(0.0f, ImGui::GetStyle().ItemInnerSpacing.x);
    ImGui::SetNextItemWidth(width * 0.38f - ImGui::GetStyle().ItemInnerSpacing.x);
    changed |=
        ImGui::DragFloat("##intensity", &intensity, 0.02f, 0.0f, 1000.0f, "x %.2f", ImGuiSliderFlags_AlwaysClamp);
    const bool ended = color_ended || ImGui::IsItemDeactivatedAfterEdit();
    ImGui::SameLine(0.0f, ImGui::GetStyle().ItemInnerSpacing.x);
    ImGui::TextUnformatted(label);
    ImGui::EndGroup();
    if (changed) value = glm::clamp(color, vec3{0.0f}, vec3{1.0f}) * std::max(intensity, 0.0f);
    return record(path, changed, ended, info);
}

bool Form::text(const char* label, const std::string& path, std::string& value, const FieldInfo& info) {
    IdScope id(path);
    const bool changed = ImGui::InputText(label, &value);
    return record(path, changed, info);
}

bool Form::combo_index(const char* label, const std::string& path, int& index, std::initializer_list<const char*> names,
                       const FieldInfo& info) {
    IdScope id(path);
    const int count = static_cast<int>(names.size());
    const char* preview = index >= 0 && index < count ? names.begin()[index] : "?";
    bool changed = false;
    if (ImGui::BeginCombo(label, preview)) {
        for (int k = 0; k < count; ++k) {
            const bool selected = k == index;
            if (ImGui::Selectable(names.begin()[k], selected) && !selected) {
                index = k;
                changed = true;
            }
            if (selected) ImGui::SetItemDefaultFocus();
        }
        ImGui::EndCombo();
    }
    return record(path, changed, changed, info);
}

bool Form::value(const char* label, const std::string& path, FloatValue& v, const FieldInfo& info, float speed,
                 float min, float max) {
    IdScope id(path);
    const float mode_width = ImGui::GetFontSize() * 5.0f;
    const float spacing = ImGui::GetStyle().ItemInnerSpacing.x;
    const float width = ImGui::CalcItemWidth();
    bool changed = false;
    bool mode_changed = false;
    ImGui::BeginGroup();
    ImGui::SetNextItemWidth(mode_width);
    int mode = v.is_random() ? 1 : 0;
    if (ImGui::Combo("##mode", &mode, "fixed\0random\0")) {
        v.mode = mode == 1 ? FloatValue::Mode::random : FloatValue::Mode::fixed;
        changed = mode_changed = true;
    }
    ImGui::SameLine(0.0f, spacing);
    ImGui::SetNextItemWidth(width > mode_width + spacing + 20.0f ? width - mode_width - spacing : 20.0f);
    if (v.is_random()) {
        changed |= ImGui::DragFloat2(label, &v.min, speed, min, max, "%.3f");
    } else {
        changed |= ImGui::DragFloat(label, &v.value, speed, min, max, "%.3f");
    }
    ImGui::EndGroup();
    return record(path, changed, mode_changed || ImGui::IsItemDeactivatedAfterEdit(), info);
}

bool Form::curve(const char* label, const std::string& path, render::Curve& c, const FieldInfo& info, float lo,
                 float hi) {
    IdScope id(path);
    ImGui::TextUnformatted(label);
    decorate(path, info);
    const CurveEdit edit = curve_editor("##curve", c, lo, hi);
    if (edit.changed) key_ = path;
    if (edit.ended) ended_ = true;
    return edit.changed;
}

bool Form::gradient(const char* label, const std::string& path, render::Gradient& g, const FieldInfo& info) {
    IdScope id(path);
    ImGui::TextUnformatted(label);
    decorate(path, info);
    const CurveEdit edit = gradient_editor("##gradient", g);
    if (edit.changed) key_ = path;
    if (edit.ended) ended_ = true;
    return edit.changed;
}

void section(const char* title) {
    ImGui::Spacing();
    ImGui::TextColored(ImVec4{0.55f, 0.75f, 1.0f, 1.0f}, "%s", title);
    ImGui::Separator();
}

void hint(const char* text) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
    ImGui::TextWrapped("%s", text);
    ImGui::PopStyleColor();
}

void other_problems(const Form& form, std::initializer_list<const char*> prefixes) {
    bool heading = false;
    for (const Problem& p : form.problems()) {
        bool inside = false;
        for (const char* prefix : prefixes) inside = inside || matches(prefix, p.path);
        if (!inside || form.shown(p)) continue;
        if (!heading) {
            section("Other problems");
            heading = true;
        }
        ImGui::PushTextWrapPos(0.0f);
        ImGui::TextColored(kProblemColor, "%s", p.message().c_str());
        ImGui::PopTextWrapPos();
    }
}

}  // namespace mote::editor::ui
