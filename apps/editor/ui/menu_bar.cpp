// The main menu bar (File, Edit, Create, Scene, View) and the keyboard
// shortcuts it lists.

#include <string>

#include <GLFW/glfw3.h>
#include <imgui.h>

#include "file_actions.hpp"
#include "windows.hpp"
#ifdef MOTE_EDITOR_PRESETS
#include "mote/presets/presets.hpp"
#endif

namespace mote::editor::ui {
namespace {

std::string undo_label(const Editor& editor) {
    const std::string& label = editor.history().undo_label();
    return label.empty() ? std::string("Undo") : "Undo " + label;
}

std::string redo_label(const Editor& editor) {
    const std::string& label = editor.history().redo_label();
    return label.empty() ? std::string("Redo") : "Redo " + label;
}

void file_menu(Context& c) {
    if (!ImGui::BeginMenu("File")) return;
    if (ImGui::MenuItem("New", "Ctrl+N")) file_new(c);
    if (ImGui::MenuItem("Open...", "Ctrl+O")) file_open_dialog(c);
    if (ImGui::BeginMenu("Open recent", !c.recent.files().empty())) {
        std::filesystem::path chosen;
        for (const std::filesystem::path& file : c.recent.files()) {
            if (ImGui::MenuItem(file.filename().string().c_str())) chosen = file;
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", file.string().c_str());
        }
        ImGui::EndMenu();
        if (!chosen.empty()) file_open(c, chosen);
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Save", "Ctrl+S")) file_save(c);
    if (ImGui::MenuItem("Save as...", "Ctrl+Shift+S")) file_save_as_dialog(c);
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) file_quit(c);
    ImGui::EndMenu();
}

void edit_menu(Context& c) {
    if (!ImGui::BeginMenu("Edit")) return;
    Editor& editor = c.editor;
    if (ImGui::MenuItem(undo_label(editor).c_str(), "Ctrl+Z", false, editor.history().can_undo())) editor.undo();
    if (ImGui::MenuItem(redo_label(editor).c_str(), "Ctrl+Y", false, editor.history().can_redo())) editor.redo();
    ImGui::Separator();
    const InstanceUid selected = editor.selected();
    if (ImGui::MenuItem("Duplicate", "Ctrl+D", false, selected != 0)) editor.duplicate(selected);
    if (ImGui::MenuItem("Delete", "Delete", false, selected != 0)) editor.remove(selected);
    ImGui::EndMenu();
}

void create_menu(Context& c) {
    if (!ImGui::BeginMenu("Create")) return;
    std::string error;
#ifdef MOTE_EDITOR_PRESETS
    for (const presets::Preset& preset : presets::all()) {
        const std::string name(preset.name);
        const std::string kind(presets::to_string(preset.kind));
        if (ImGui::MenuItem(name.c_str(), kind.c_str())) {
            if (c.editor.create_from_preset(name, &error) == 0) show_error("Cannot create " + name, error);
        }
        if (ImGui::IsItemHovered()) {
            const std::string summary(preset.summary);
            ImGui::SetTooltip("%s", summary.c_str());
        }
    }
    ImGui::Separator();
#endif
    if (ImGui::MenuItem("Default emitter")) c.editor.create("emitter", EmitterDesc{}, render::RenderDesc{});
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("an EmitterDesc with every field at its default");
    ImGui::EndMenu();
}

void scene_menu(Context& c) {
    if (!ImGui::BeginMenu("Scene")) return;
    Editor& editor = c.editor;
    const ScenePlay play = editor.scene_play();
    if (ImGui::MenuItem(play == ScenePlay::paused ? "Resume" : "Play", "Ctrl+P", false, play != ScenePlay::playing)) {
        editor.play();
    }
    if (ImGui::MenuItem("Pause", nullptr, false, play == ScenePlay::playing)) editor.pause();
    if (ImGui::MenuItem("Stop", "Ctrl+.", false, play != ScenePlay::editing)) editor.stop();
    ImGui::Separator();
    if (ImGui::MenuItem("Physics settings...", nullptr, c.ui.windows.physics_settings)) {
        c.ui.windows.physics_settings = !c.ui.windows.physics_settings;
    }
    ImGui::EndMenu();
}

void view_menu(Context& c) {
    if (!ImGui::BeginMenu("View")) return;
    WindowToggles& w = c.ui.windows;
    ImGui::MenuItem("Hierarchy", nullptr, &w.hierarchy);
    ImGui::MenuItem("Emitter workspace", nullptr, &w.workspace);
    ImGui::MenuItem("Playback", nullptr, &w.playback);
    ImGui::MenuItem("Timeline", nullptr, &w.timeline);
    ImGui::MenuItem("Profiler", nullptr, &w.profiler);
    ImGui::MenuItem("Physics settings", nullptr, &w.physics_settings);
    ImGui::Separator();
    if (ImGui::MenuItem("Frame selection", "F", false, c.editor.selected() != 0)) c.editor.frame_selection();
    if (ImGui::MenuItem("Store camera in scene")) c.editor.store_camera();
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("the scene file's view takes the viewport's camera (an undo step)");
    if (ImGui::MenuItem("Reset camera")) c.editor.camera = c.editor.document().file.view.camera;
    ImGui::Separator();
    if (ImGui::MenuItem("Reset layout")) c.ui.reset_layout = true;
    ImGui::MenuItem("Dear ImGui demo", nullptr, &w.imgui_demo);
    ImGui::EndMenu();
}

bool pressed(int key) { return ImGui::IsKeyPressed(key, false); }

}  // namespace

void menu_bar(Context& c) {
    if (!ImGui::BeginMainMenuBar()) return;
    file_menu(c);
    edit_menu(c);
    create_menu(c);
    scene_menu(c);
    view_menu(c);
    reload_bar(c);
    ImGui::EndMainMenuBar();
}

void shortcuts(Context& c) {
    const ImGuiIO& io = ImGui::GetIO();
    Editor& editor = c.editor;
    if (ImGui::IsPopupOpen(nullptr, ImGuiPopupFlags_AnyPopupId)) return;  // dialogs have their own keys
    const bool typing = io.WantTextInput;  // text fields have their own Ctrl+Z, F and Delete
    if (io.KeyCtrl) {
        if (pressed(GLFW_KEY_S)) {
            if (io.KeyShift) {
                file_save_as_dialog(c);
            } else {
                file_save(c);
            }
        }
        if (pressed(GLFW_KEY_O)) file_open_dialog(c);
        if (pressed(GLFW_KEY_N)) file_new(c);
        if (pressed(GLFW_KEY_Q)) file_quit(c);
        if (typing) return;
        if (pressed(GLFW_KEY_Z)) {
            if (io.KeyShift) {
                editor.redo();
            } else {
                editor.undo();
            }
        }
        if (pressed(GLFW_KEY_Y)) editor.redo();
        if (pressed(GLFW_KEY_D) && editor.selected() != 0) editor.duplicate(editor.selected());
        if (pressed(GLFW_KEY_P)) {
            if (editor.scene_play() == ScenePlay::playing) {
                editor.pause();
            } else {
                editor.play();
            }
        }
        if (pressed(GLFW_KEY_PERIOD)) editor.stop();
        return;
    }
    if (typing) return;
    if (pressed(GLFW_KEY_F)) editor.frame_selection();
    if (pressed(GLFW_KEY_DELETE) && editor.selected() != 0) editor.remove(editor.selected());
}

}  // namespace mote::editor::ui
