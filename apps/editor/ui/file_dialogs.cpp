// Modal popups of the File menu: the open / save-as dialog, the unsaved
// changes question and the error box.

#include "file_dialogs.hpp"

#include <algorithm>
#include <system_error>

#include <imgui.h>
#include <imgui_stdlib.h>

namespace mote::editor::ui {
namespace {

constexpr const char* kDialogPopup = "File###file_dialog";
constexpr const char* kUnsavedPopup = "Unsaved changes";
constexpr const char* kErrorPopup = "Error###error_box";

bool is_mote_file(const std::filesystem::path& path) {
    const std::string ext = path.extension().string();
    return ext == ".json" || ext == ".bin";
}

bool ask_unsaved = false;
bool ask_error = false;
std::string error_title;
std::string error_message;

}  // namespace

void FileDialog::show(Mode mode, const std::filesystem::path& folder, const std::string& name) {
    mode_ = mode;
    std::error_code ec;
    folder_ = folder.empty() ? std::filesystem::current_path(ec) : std::filesystem::absolute(folder, ec);
    folder_ = folder_.lexically_normal();
    folder_text_ = folder_.string();
    name_ = name;
    replace_.clear();
    request_ = true;
    list_folder();
}

void FileDialog::list_folder() {
    entries_.clear();
    list_error_.clear();
    std::error_code ec;
    std::filesystem::directory_iterator it(folder_, std::filesystem::directory_options::skip_permission_denied, ec);
    if (ec) {
        list_error_ = "cannot list " + folder_.string() + ": " + ec.message();
        return;
    }
    for (const std::filesystem::directory_entry& e : it) {
        const std::string name = e.path().filename().string();
        if (name.empty() || name[0] == '.') continue;
        const bool folder = e.is_directory(ec);
        if (folder || (e.is_regular_file(ec) && is_mote_file(e.path()))) entries_.push_back({name, folder});
    }
    std::sort(entries_.begin(), entries_.end(),
              [](const Entry& a, const Entry& b) { return a.folder != b.folder ? a.folder : a.name < b.name; });
}

std::optional<std::filesystem::path> FileDialog::chosen() const {
    if (name_.empty()) return std::nullopt;
    std::filesystem::path path(name_);
    if (path.is_relative()) path = folder_ / path;
    if (mode_ == Mode::save && path.extension().empty()) path += ".scene.json";
    return path.lexically_normal();
}

std::optional<std::filesystem::path> FileDialog::draw() {
    if (request_) {
        ImGui::OpenPopup(kDialogPopup);
        request_ = false;
        visible_ = true;
    }
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowSize(ImVec2{std::min(640.0f, display.x * 0.9f), std::min(460.0f, display.y * 0.8f)},
                             ImGuiCond_Appearing);
    ImGui::SetNextWindowPos(ImVec2{display.x * 0.5f, display.y * 0.5f}, ImGuiCond_Appearing, ImVec2{0.5f, 0.5f});
    std::optional<std::filesystem::path> result;
    bool open = true;
    const char* title = mode_ == Mode::open ? "Open###file_dialog" : "Save as###file_dialog";
    if (!ImGui::BeginPopupModal(title, &open)) {
        visible_ = false;
        return std::nullopt;
    }
    ImGui::SetNextItemWidth(-1.0f);
    if (ImGui::InputText("##folder", &folder_text_, ImGuiInputTextFlags_EnterReturnsTrue)) {
        folder_ = std::filesystem::path(folder_text_).lexically_normal();
        list_folder();
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("the folder listed; type one and press Enter");

    const float footer = ImGui::GetFrameHeightWithSpacing() * 3.0f;
    bool confirm = false;
    if (ImGui::BeginChild("##entries", ImVec2{0.0f, -footer}, true)) {
        if (ImGui::Selectable("../", false, ImGuiSelectableFlags_AllowDoubleClick)) {
            folder_ = folder_.parent_path();
            folder_text_ = folder_.string();
            list_folder();
        }
        if (!list_error_.empty()) ImGui::TextColored(ImVec4{1.0f, 0.35f, 0.3f, 1.0f}, "%s", list_error_.c_str());
        std::optional<std::filesystem::path> enter;
        for (const Entry& e : entries_) {
            if (e.folder) {
                if (ImGui::Selectable((e.name + "/").c_str(), false)) enter = folder_ / e.name;
            } else if (ImGui::Selectable(e.name.c_str(), name_ == e.name, ImGuiSelectableFlags_AllowDoubleClick)) {
                name_ = e.name;
                if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) confirm = true;
            }
        }
        if (enter) {
            folder_ = enter->lexically_normal();
            folder_text_ = folder_.string();
            list_folder();
        }
    }
    ImGui::EndChild();

    ImGui::SetNextItemWidth(-1.0f);
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    if (ImGui::InputTextWithHint("##name", mode_ == Mode::open ? "file to open" : "file name, e.g. my.scene.json",
                                 &name_, ImGuiInputTextFlags_EnterReturnsTrue)) {
        confirm = true;
    }
    if (mode_ == Mode::save) {
        ImGui::TextDisabled(".bin saves binary; name.emitter.json saves an emitter file (one instance)");
    } else {
        ImGui::TextDisabled("scene or emitter files, JSON or binary");
    }
    const bool ready = !name_.empty();
    ImGui::BeginDisabled(!ready);
    if (ImGui::Button(mode_ == Mode::open ? "Open" : "Save", ImVec2{120.0f, 0.0f})) confirm = true;
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (ImGui::Button("Cancel", ImVec2{120.0f, 0.0f}) || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
        open = false;
    }
    if (confirm && ready) {
        const std::optional<std::filesystem::path> path = chosen();
        std::error_code ec;
        if (mode_ == Mode::save && path && std::filesystem::exists(*path, ec) && replace_ != *path) {
            replace_ = *path;  // a user's file is never replaced without asking
        } else {
            result = path;
            open = false;
        }
    }
    if (open && mode_ == Mode::save && !replace_.empty() && chosen() == replace_) {
        ImGui::TextColored(ImVec4{1.0f, 0.55f, 0.3f, 1.0f}, "%s exists.", replace_.filename().string().c_str());
        ImGui::SameLine();
        if (ImGui::Button("Replace it")) {
            result = replace_;
            open = false;
        }
    }
    if (!open) {
        ImGui::CloseCurrentPopup();
        visible_ = false;
    }
    ImGui::EndPopup();
    return result;
}

void ask_unsaved_changes() { ask_unsaved = true; }

UnsavedChoice unsaved_changes_modal(const std::string& document) {
    if (ask_unsaved) {
        ImGui::OpenPopup(kUnsavedPopup);
        ask_unsaved = false;
    }
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos(ImVec2{display.x * 0.5f, display.y * 0.5f}, ImGuiCond_Appearing, ImVec2{0.5f, 0.5f});
    UnsavedChoice choice = UnsavedChoice::none;
    if (!ImGui::BeginPopupModal(kUnsavedPopup, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return choice;
    ImGui::Text("%s has unsaved changes.", document.c_str());
    ImGui::Text("Save them first?");
    ImGui::Spacing();
    if (ImGui::Button("Save", ImVec2{110.0f, 0.0f})) choice = UnsavedChoice::save;
    ImGui::SameLine();
    if (ImGui::Button("Discard", ImVec2{110.0f, 0.0f})) choice = UnsavedChoice::discard;
    ImGui::SameLine();
    if (ImGui::Button("Cancel", ImVec2{110.0f, 0.0f}) || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
        choice = UnsavedChoice::cancel;
    }
    if (choice != UnsavedChoice::none) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
    return choice;
}

void show_error(const std::string& title, const std::string& message) {
    error_title = title;
    error_message = message;
    ask_error = true;
}

void error_modal() {
    if (ask_error) {
        ImGui::OpenPopup(kErrorPopup);
        ask_error = false;
    }
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos(ImVec2{display.x * 0.5f, display.y * 0.5f}, ImGuiCond_Appearing, ImVec2{0.5f, 0.5f});
    ImGui::SetNextWindowSizeConstraints(ImVec2{300.0f, 0.0f}, ImVec2{display.x * 0.8f, display.y * 0.8f});
    const std::string title = error_title + "###error_box";
    if (!ImGui::BeginPopupModal(title.c_str(), nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
    ImGui::PushTextWrapPos(display.x * 0.75f);
    ImGui::TextUnformatted(error_message.c_str());
    ImGui::PopTextWrapPos();
    if (ImGui::Button("OK", ImVec2{120.0f, 0.0f}) || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter))) {
        ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
}

}  // namespace mote::editor::ui
