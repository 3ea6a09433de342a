#pragma once
/// The widgets every panel builds its fields from. A field is one value of a
/// draft (an EmitterDesc, a RenderDesc, a placement, the world settings)
/// named by its validation path ("spawning.rate"): its tooltip gives the path,
/// the unit and the range documented in the headers, and the draft's problem
/// of that path is drawn beside it in red.
///
/// A Form collects what the user did in one panel this frame: the path of the
/// field that changed (the merge key, so that a drag becomes one undo step)
/// and whether a gesture ended (the widget was released: the editor seals the
/// step). apply() hands that to the editor:
///
///     EmitterDesc draft = *instance->emitter;
///     Form form(editor.problems(uid));
///     form.drag("Rate", "spawning.rate", draft.spawning.rate, {"particles/s", ">= 0"});
///     apply(editor, form, [&](const std::string& key) { editor.edit_emitter(uid, draft, key); });

#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

#include "mote/math.hpp"
#include "mote/render/curve.hpp"
#include "mote/validate.hpp"
#include "mote/value.hpp"

#include "editor.hpp"

namespace mote::editor::ui {

/// What a field's tooltip says besides its path. Either may be empty.
struct FieldInfo {
    const char* unit = "";   ///< "m/s", "s", "kg"; empty for plain numbers
    const char* range = "";  ///< "> 0", "0 .. 1", as the headers' /// comments state it
    const char* note = "";   ///< one more sentence when the label is not enough
};

class Form {
public:
    /// `problems`: the draft's problems, their paths relative to what the
    /// form edits (as Editor::problems gives them).
    explicit Form(std::vector<Problem> problems = {});

    bool checkbox(const char* label, const std::string& path, bool& value, const FieldInfo& info = {});
    bool drag(const char* label, const std::string& path, float& value, const FieldInfo& info, float speed = 0.01f,
              float min = 0.0f, float max = 0.0f, const char* format = "%.3f");
    bool drag(const char* label, const std::string& path, vec3& value, const FieldInfo& info, float speed = 0.01f,
              float min = 0.0f, float max = 0.0f, const char* format = "%.3f");
    bool drag(const char* label, const std::string& path, std::uint32_t& value, const FieldInfo& info,
              float speed = 1.0f, std::uint32_t min = 0, std::uint32_t max = 0);
    /// A whole number typed in (seeds).
    bool input(const char* label, const std::string& path, std::uint64_t& value, const FieldInfo& info);
    bool slider(const char* label, const std::string& path, float& value, const FieldInfo& info, float min, float max,
                const char* format = "%.3f");
    /// An angle kept in radians, shown and typed in degrees.
    bool degrees(const char* label, const std::string& path, float& radians, const FieldInfo& info,
                 float speed_degrees = 0.5f, float min_degrees = 0.0f, float max_degrees = 0.0f);
    /// An orientation as Euler angles in degrees (x, then y, then z about the
    /// world axes, as files write them). The angles being dragged are kept
    /// while the quaternion is the one they made, so that a drag through 90
    /// degrees does not jump to an equivalent triple.
    bool euler_degrees(const char* label, const std::string& path, quat& value, const FieldInfo& info);
    /// Linear RGB; `hdr` lets values go above 1 (additive glow).
    bool color(const char* label, const std::string& path, vec3& value, const FieldInfo& info, bool hdr = false);
    /// A linear colour that may pass 1, edited as a colour (its brightest
    /// channel 1 once past 1) and an intensity multiplying it: how VFX tools
    /// pick a glow. One field, one undo step per gesture.
    bool hdr_color(const char* label, const std::string& path, vec3& value, const FieldInfo& info);
    bool text(const char* label, const std::string& path, std::string& value, const FieldInfo& info);
    /// An enum as a combo box; `names` in the enum's order.
    template <typename Enum>
    bool combo(const char* label, const std::string& path, Enum& value, std::initializer_list<const char*> names,
               const FieldInfo& info = {}) {
        int index = static_cast<int>(value);
        if (!combo_index(label, path, index, names, info)) return false;
        value = static_cast<Enum>(index);
        return true;
    }
    bool combo_index(const char* label, const std::string& path, int& index, std::initializer_list<const char*> names,
                     const FieldInfo& info);
    /// A FloatValue: "fixed" with its value, or "random" with [min, max].
    bool value(const char* label, const std::string& path, FloatValue& value, const FieldInfo& info,
               float speed = 0.01f, float min = 0.0f, float max = 0.0f);
    /// A curve drawn and edited in place (curve_editor.hpp); values shown over [lo, hi].
    bool curve(const char* label, const std::string& path, render::Curve& curve, const FieldInfo& info, float lo,
               float hi);
    bool gradient(const char* label, const std::string& path, render::Gradient& gradient, const FieldInfo& info);

    /// For a widget the caller drew: its tooltip and problem, and what it did.
    /// `ended` defaults to ImGui's IsItemDeactivatedAfterEdit for the last item.
    bool record(const std::string& path, bool changed, const FieldInfo& info);
    bool record(const std::string& path, bool changed, bool ended, const FieldInfo& info);

    bool changed() const { return !key_.empty(); }
    /// The path of the field that changed this frame: the edit's merge key.
    const std::string& key() const { return key_; }
    /// A widget was released after editing: the undo step is complete.
    bool gesture_ended() const { return ended_; }

    /// The first problem at `path` or inside it ("physics.collider.radius"
    /// matches "physics.collider.radius.value"); null when none.
    const Problem* problem(const std::string& path) const;
    const std::vector<Problem>& problems() const { return problems_; }
    /// Whether a field drawn so far shows `problem`.
    bool shown(const Problem& problem) const;

private:
    void decorate(const std::string& path, const FieldInfo& info);

    std::vector<Problem> problems_;
    std::vector<std::string> drawn_;
    std::string key_;
    bool ended_ = false;
};

/// Hands a form's outcome to the editor: `commit(key)` when a field changed,
/// then Editor::seal() when the gesture ended.
template <typename Commit>
void apply(Editor& editor, const Form& form, Commit&& commit) {
    if (form.changed()) commit(form.key());
    if (form.gesture_ended()) editor.seal();
}

/// The fields of a scripted motion, only its type's (motion_fields.cpp);
/// paths "motion.type", "motion.radius"... `note`: the type's tooltip.
void motion_fields(Form& form, ParentMotion& motion, const char* note);

/// A heading inside a panel: a separator and the title.
void section(const char* title);
/// Grey text that explains, wrapped to the panel.
void hint(const char* text);
/// In red, the form's problems under any of `prefixes` that no field it drew
/// has shown (a rule about two fields together, or a field not drawn).
void other_problems(const Form& form, std::initializer_list<const char*> prefixes);

}  // namespace mote::editor::ui
