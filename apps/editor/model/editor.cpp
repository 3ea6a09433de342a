#include "editor.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <set>

#include "mote/io/emitter_file.hpp"
#include "mote/io/resource_cache.hpp"
#ifdef MOTE_EDITOR_PRESETS
#include "mote/presets/presets.hpp"
#endif

namespace mote::editor {
namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

io::Format format_for(const std::filesystem::path& path) {
    return path.extension() == ".bin" ? io::Format::binary : io::Format::json;
}

bool names_emitter_file(const std::filesystem::path& path) {
    const std::string name = path.filename().string();
    return ends_with(name, ".emitter.json") || ends_with(name, ".emitter.bin");
}

// The editor opens files to fix them: values are read as they are and the
// workspace shows their problems beside the fields.
io::ReadOptions editor_read_options() {
    io::ReadOptions options;
    options.validate = false;
    return options;
}

std::string join_messages(const std::vector<io::Diagnostic>& diagnostics) {
    std::string text;
    for (const io::Diagnostic& d : diagnostics) {
        if (d.severity != io::Severity::error) continue;
        if (!text.empty()) text += "\n";
        text += d.message();
    }
    return text;
}

/// "Edit collider radius" for the merge key "physics.collider.radius.value":
/// the last two meaningful parts of the field's path, in words.
std::string edit_label(const std::string& merge_key, const std::string& fallback) {
    if (merge_key.empty()) return "Edit " + fallback;
    std::vector<std::string> parts;
    std::string part;
    for (const char c : merge_key + ".") {
        if (c != '.') {
            part += c == '_' ? ' ' : c;
            continue;
        }
        const bool filler = part == "value" || part == "min" || part == "max" || part == "emitter" ||
                            part == "render" || part == "physics" || part == "instantiation" || part.empty();
        if (!filler || parts.empty()) parts.push_back(part);
        part.clear();
    }
    std::string text = parts.size() >= 2 ? parts[parts.size() - 2] + " " + parts.back() : parts.back();
    return "Edit " + (text.empty() ? fallback : text);
}

void set(std::string* out, const std::string& value) {
    if (out != nullptr) *out = value;
}

/// A scene of the file's one emitter, named after the file.
io::SceneFile scene_of_emitter(const std::filesystem::path& path, io::EmitterFile file) {
    io::SceneFile scene;
    std::string name = path.filename().string();
    name = name.substr(0, name.find('.'));
    SceneEmitter instance;
    instance.name = name.empty() ? "emitter" : name;
    instance.emitter = std::move(file.emitter);
    scene.scene.emitters.push_back(std::move(instance));
    scene.looks.push_back(std::move(file.render));
    scene.look_paths.push_back(std::move(file.look_path));
    return scene;
}

/// The document `file` holds, or nullopt with every error in `error`.
std::optional<Document> read_document(const OpenFile& file, std::string* error) {
    if (file.kind == FileKind::emitter) {
        io::Loaded<io::EmitterFile> loaded = io::load_emitter_file(file.path, editor_read_options());
        if (!loaded.ok()) {
            set(error, join_messages(loaded.diagnostics));
            return std::nullopt;
        }
        return make_document(scene_of_emitter(file.path, std::move(*loaded.value)));
    }
    io::ResourceCache cache;
    io::Loaded<io::SceneFile> loaded = io::load_scene_file(file.path, cache, editor_read_options());
    if (!loaded.ok()) {
        set(error, join_messages(loaded.diagnostics));
        return std::nullopt;
    }
    return make_document(std::move(*loaded.value));
}

}  // namespace

std::string_view to_string(ScenePlay play) {
    switch (play) {
        case ScenePlay::editing: return "editing";
        case ScenePlay::playing: return "playing";
        case ScenePlay::paused: return "paused";
    }
    return "?";
}

Editor::Editor() : history_(Document{}) { simulation_.rebuild(document()); }

std::string Editor::title() const {
    const std::string name = file_.path.empty() ? "untitled" : file_.path.filename().string();
    return name + (dirty() ? "*" : "") + " - mote-editor";
}

// File ----------------------------------------------------------------------

void Editor::new_scene() {
    load_document(Document{}, OpenFile{});
    history_.mark_saved();
    status_ = "new scene";
}

bool Editor::open(const std::filesystem::path& path, std::string* error) {
    OpenFile target{path, format_for(path), names_emitter_file(path) ? FileKind::emitter : FileKind::scene};
    std::optional<Document> document = read_document(target, error);
    if (!document) {
        status_ = "cannot open " + path.string();
        return false;
    }
    load_document(std::move(*document), std::move(target));
    camera = this->document().file.view.camera;
    select(this->document().size() > 0 ? this->document().uids.front() : 0);
    status_ = "opened " + path.string();
    return true;
}

void Editor::load_document(Document document, OpenFile file) {
    if (play_ != ScenePlay::editing) {
        play_ = ScenePlay::editing;
        saved_for_play_.reset();
    }
    file_ = std::move(file);
    history_.reset(std::move(document));
    selected_ = 0;
    selected_collider_.reset();
    refused_geometry_.clear();
    external_change_.clear();
    disk_emitters_.clear();
    for (const SceneEmitter& e : this->document().file.scene.emitters) {
        if (e.emitter_path.empty() || e.emitter == nullptr) continue;
        disk_emitters_[e.emitter_path] = *e.emitter;
    }
    remember_disk_looks();
    simulation_.rebuild(this->document());
    profiler_.clear();
    watch_document_files();
}

std::filesystem::path Editor::emitter_file_path(const SceneEmitter& instance) const {
    return file_.path.parent_path() / std::filesystem::path(instance.emitter_path);
}

void Editor::watch_document_files() {
    std::vector<std::filesystem::path> files;
    if (!file_.path.empty()) {
        files.push_back(file_.path);
        if (file_.kind == FileKind::scene && file_.format == io::Format::json) {
            std::set<std::string> seen;
            for (const SceneEmitter& e : document().file.scene.emitters) {
                if (!e.emitter_path.empty() && seen.insert(e.emitter_path).second) {
                    files.push_back(emitter_file_path(e));
                }
            }
            // A mesh file changed on disk reloads the scene as an emitter file does.
            for (const SceneCollider& c : document().file.scene.colliders) {
                if (!c.mesh_path.empty() && seen.insert(c.mesh_path).second)
                    files.push_back(mesh_file_path(c.mesh_path));
            }
        }
        // So does a look file: every instance sharing it takes the new look.
        if (file_.format == io::Format::json) {
            for (std::filesystem::path& look : look_files()) files.push_back(std::move(look));
        }
    }
    watcher_.watch(std::move(files));
}

bool Editor::save(std::string* error) {
    if (file_.path.empty()) {
        set(error, "the scene has no file yet: use Save As");
        status_ = "not saved: no file yet";
        return false;
    }
    return save_to(file_, error);
}

bool Editor::save_as(const std::filesystem::path& path, std::string* error) {
    const OpenFile target{path, format_for(path), names_emitter_file(path) ? FileKind::emitter : FileKind::scene};
    return save_to(target, error);
}

bool Editor::save_to(const OpenFile& target, std::string* error) {
    const auto refuse = [&](const std::string& message) {
        set(error, message);
        status_ = "not saved: " + message;
        return false;
    };
    if (play_ != ScenePlay::editing) {
        // Stop rewinds to the scene as play found it: a save now would put on
        // disk values that the editor then drops.
        return refuse("the scene is playing: stop first (edits made while playing are not kept)");
    }
    if (target.kind == FileKind::emitter && document().size() != 1) {
        return refuse("an emitter file holds one emitter; the scene has " + std::to_string(document().size()) +
                      ": save it as a .scene.json or .scene.bin");
    }
    const Document& doc = document();
    std::vector<Problem> problems = validate(doc.file.scene);
    for (std::size_t k = 0; k < doc.size(); ++k) {
        if (doc.file.looks[k] == nullptr) continue;
        const std::string prefix = "emitters[" + std::to_string(k) + "].emitter.render";
        for (Problem& p : render::validate(*doc.file.looks[k], prefix)) problems.push_back(std::move(p));
    }
    for (Problem& p : render::validate(doc.file.view, "view")) problems.push_back(std::move(p));
    if (!problems.empty()) {
        std::string message = "not saved: " + std::to_string(problems.size()) + " problem(s), the file would not load:";
        for (const Problem& p : problems) message += "\n" + p.message();
        set(error, message);
        status_ = "not saved: " + problems.front().message();
        return false;
    }

    io::SaveResult saved;
    const auto folder_of = [](const std::filesystem::path& p) { return std::filesystem::absolute(p).parent_path(); };
    const bool same_folder = file_.path.empty() || folder_of(target.path) == folder_of(file_.path);
    const bool has_look_paths = std::any_of(doc.file.look_paths.begin(), doc.file.look_paths.end(),
                                            [](const std::string& p) { return !p.empty(); });
    if (target.kind == FileKind::emitter) {
        const bool keeps_look_path = target.format == io::Format::json && same_folder;
        if (!keeps_look_path && has_look_paths) {
            // Elsewhere, or in a binary file, the look is stored in the file
            // (as emitters are in a scene; an undo step).
            Document next = copy(doc);
            next.file.look_paths.assign(next.size(), std::string());
            commit("Store the look in the file", std::move(next));
            history_.seal();
            disk_looks_.clear();
        }
        if (!save_look_files(target.path.parent_path(), error)) return false;
        const Document& now = document();
        io::EmitterFile file{now.file.scene.emitters.front().emitter, now.file.looks.front(),
                             io::look_path_of(now.file, 0)};
        saved = io::save_emitter(target.path, file, target.format);
    } else {
        const bool keeps_paths = target.format == io::Format::json && same_folder && file_.kind == FileKind::scene;
        if (!keeps_paths &&
            (has_look_paths || std::any_of(doc.file.scene.emitters.begin(), doc.file.scene.emitters.end(),
                                           [](const SceneEmitter& e) { return !e.emitter_path.empty(); }))) {
            // Elsewhere, or in a binary file, the relative paths would point
            // at nothing: the scene takes its emitters and looks inline (an undo step).
            Document next = copy(doc);
            for (SceneEmitter& e : next.file.scene.emitters) e.emitter_path.clear();
            next.file.look_paths.assign(next.size(), std::string());
            commit("Store emitters in the scene", std::move(next));
            history_.seal();
            disk_emitters_.clear();
            disk_looks_.clear();
        }
        // Look files first: the scene and emitter files name them.
        if (!save_look_files(target.path.parent_path(), error)) return false;
        const io::SceneFile& scene = document().file;
        std::map<std::string, bool> written;
        for (std::size_t k = 0; k < scene.scene.emitters.size(); ++k) {
            // Emitter files the scene names are saved beside it, those that changed only.
            const SceneEmitter& e = scene.scene.emitters[k];
            if (e.emitter_path.empty() || written.contains(e.emitter_path)) continue;
            written[e.emitter_path] = true;
            const auto on_disk = disk_emitters_.find(e.emitter_path);
            if (on_disk != disk_emitters_.end() && on_disk->second == *e.emitter) continue;
            const std::filesystem::path path = target.path.parent_path() / std::filesystem::path(e.emitter_path);
            io::Loaded<io::EmitterFile> old = io::load_emitter_file(path, editor_read_options());
            io::EmitterFile file{e.emitter, scene.looks[k], io::look_path_of(scene, k)};
            if (file.render == nullptr && old.ok()) {
                file.render = old.value->render;
                file.look_path = old.value->look_path;
            }
            const io::SaveResult emitter_saved = io::save_emitter(path, file, format_for(path));
            if (!emitter_saved.ok()) {
                set(error, emitter_saved.error);
                status_ = emitter_saved.error;
                return false;
            }
            disk_emitters_[e.emitter_path] = *e.emitter;
            watcher_.acknowledge(path);
        }
        saved = io::save_scene(target.path, scene, target.format);
    }
    if (!saved.ok()) {
        set(error, saved.error);
        status_ = saved.error;
        return false;
    }
    file_ = target;
    history_.mark_saved();
    watch_document_files();
    status_ = "saved " + target.path.string();
    return true;
}

// Edits ---------------------------------------------------------------------

void Editor::commit(std::string label, Document next, const std::string& merge_key) {
    history_.record(std::move(label), std::move(next), merge_key);
    after_document_change();
}

void Editor::after_document_change() {
    refused_geometry_.clear();
    simulation_.sync(document());
    if (selected_ != 0 && !document().index_of(selected_)) selected_ = 0;
    if (selected_collider_ && *selected_collider_ >= document().file.scene.colliders.size()) {
        selected_collider_.reset();
    }
}

void Editor::edit_emitter(InstanceUid uid, const EmitterDesc& desc, const std::string& merge_key) {
    const SceneEmitter* instance = document().instance(uid);
    if (instance == nullptr || (instance->emitter != nullptr && *instance->emitter == desc)) return;
    Document next = copy(document());
    SceneEmitter& target = *next.instance(uid);
    if (target.emitter == nullptr) target.emitter = std::make_shared<EmitterDesc>();
    *target.emitter = desc;  // every instance sharing this desc changes with it
    commit(edit_label(merge_key, "emitter"), std::move(next), merge_key);
}

void Editor::edit_look(InstanceUid uid, const render::RenderDesc& look, const std::string& merge_key) {
    const std::optional<std::size_t> k = document().index_of(uid);
    if (!k) return;
    const std::shared_ptr<render::RenderDesc> old = document().look(uid);
    if (old != nullptr ? *old == look : look == render::RenderDesc{}) return;
    Document next = copy(document());
    std::shared_ptr<render::RenderDesc>& target = next.file.looks[*k];
    if (target == nullptr) target = std::make_shared<render::RenderDesc>();
    *target = look;
    commit(edit_label(merge_key, "look"), std::move(next), merge_key);
}

void Editor::edit_placement(InstanceUid uid, const Transform& transform, vec3 velocity, const ParentMotion& motion,
                            const std::string& merge_key) {
    const SceneEmitter* instance = document().instance(uid);
    if (instance == nullptr) return;
    if (instance->transform.position == transform.position &&
        instance->transform.orientation == transform.orientation && instance->velocity == velocity &&
        instance->motion == motion) {
        return;
    }
    Document next = copy(document());
    SceneEmitter& target = *next.instance(uid);
    target.transform = transform;
    target.velocity = velocity;
    target.motion = motion;
    commit("Move " + instance->name, std::move(next), merge_key.empty() ? std::string{} : merge_key);
}

void Editor::edit_sub_emitters(InstanceUid uid, const std::vector<SceneSubEmitter>& links,
                               const std::string& merge_key) {
    const SceneEmitter* instance = document().instance(uid);
    if (instance == nullptr || instance->sub_emitters == links) return;
    Document next = copy(document());
    next.instance(uid)->sub_emitters = links;
    commit("Edit the sub-emitters of " + instance->name, std::move(next), merge_key);
}

void Editor::rename(InstanceUid uid, const std::string& name) {
    const SceneEmitter* instance = document().instance(uid);
    if (instance == nullptr || instance->name == name) return;
    Document next = copy(document());
    next.instance(uid)->name = name;
    commit("Rename " + instance->name + " to " + name, std::move(next));
}

void Editor::edit_world(const SceneWorld& world, const std::string& merge_key) {
    if (document().file.scene.world == world) return;
    Document next = copy(document());
    next.file.scene.world = world;
    commit(edit_label(merge_key, "physics settings"), std::move(next), merge_key);
}

void Editor::edit_view(const render::ViewDesc& view, const std::string& merge_key) {
    if (document().file.view == view && document().file.has_view) return;
    Document next = copy(document());
    next.file.view = view;
    next.file.has_view = true;
    commit(edit_label(merge_key, "view"), std::move(next), merge_key);
}

void Editor::store_camera() {
    render::ViewDesc view = document().file.view;
    view.camera = camera;
    edit_view(view, "");
}

InstanceUid Editor::create(const std::string& name, const EmitterDesc& desc, const render::RenderDesc& look) {
    Document next = copy(document());
    const InstanceUid uid =
        next.insert(make_instance(name, desc), std::make_shared<render::RenderDesc>(look), next.size());
    commit("Create " + name, std::move(next));
    select(uid);
    return uid;
}

InstanceUid Editor::create_from_preset(const std::string& preset, std::string* error) {
#ifdef MOTE_EDITOR_PRESETS
    const presets::Preset* found = presets::find(preset);
    if (found == nullptr) {
        std::string names;
        for (const presets::Preset& p : presets::all()) names += (names.empty() ? "" : ", ") + std::string(p.name);
        set(error, "no preset named \"" + preset + "\" (there are: " + names + ")");
        return 0;
    }
    const std::string label = std::string(found->file_name);
    if (found->kind == presets::Kind::emitter) {
        io::Loaded<io::EmitterFile> loaded = io::read_emitter_file_json(found->text, label);
        if (!loaded.ok()) {
            set(error, join_messages(loaded.diagnostics));
            return 0;
        }
        const render::RenderDesc look = loaded.value->render ? *loaded.value->render : render::RenderDesc{};
        return create(preset, *loaded.value->emitter, look);
    }
    const io::EmitterResolver no_files = [](const std::string& path) {
        io::ResolvedEmitter r;
        r.error = "a preset cannot name emitter files (" + path + ")";
        return r;
    };
    io::Loaded<io::SceneFile> loaded = io::read_scene_file_json(found->text, label, no_files);
    if (!loaded.ok() || loaded.value->scene.emitters.empty()) {
        set(error, loaded.ok() ? "the preset has no emitter" : join_messages(loaded.diagnostics));
        return 0;
    }
    // Every instance of the scene, with its placement, motion and look: a
    // scene preset is a set of emitters that belong together (one undo step).
    Document next = copy(document());
    InstanceUid first = 0;
    for (std::size_t k = 0; k < loaded.value->scene.emitters.size(); ++k) {
        SceneEmitter instance = loaded.value->scene.emitters[k];
        if (instance.name.empty()) instance.name = preset;
        const std::shared_ptr<render::RenderDesc>& look = loaded.value->looks[k];
        const InstanceUid uid =
            next.insert(std::move(instance), look ? look : std::make_shared<render::RenderDesc>(), next.size());
        if (first == 0) first = uid;
    }
    commit("Create " + preset, std::move(next));
    select(first);
    return first;
#else
    set(error, "this build has no presets (" + preset + ")");
    return 0;
#endif
}

InstanceUid Editor::duplicate(InstanceUid uid) {
    const std::optional<std::size_t> k = document().index_of(uid);
    if (!k) return 0;
    Document next = copy(document());
    SceneEmitter instance = next.file.scene.emitters[*k];
    instance.name += " copy";
    instance.emitter = std::make_shared<EmitterDesc>(*instance.emitter);  // its own resource
    instance.emitter_path.clear();
    const std::shared_ptr<render::RenderDesc> look = next.file.looks[*k];
    const InstanceUid copy_uid =
        next.insert(std::move(instance), look ? std::make_shared<render::RenderDesc>(*look) : nullptr, *k + 1);
    std::string label = "Duplicate " + next.file.scene.emitters[*k].name;
    commit(std::move(label), std::move(next));
    select(copy_uid);
    return copy_uid;
}

void Editor::remove(InstanceUid uid) {
    const SceneEmitter* instance = document().instance(uid);
    if (instance == nullptr) return;
    const std::string name = instance->name;
    Document next = copy(document());
    next.erase(uid);
    commit("Delete " + name, std::move(next));
}

bool Editor::undo() {
    const std::string label = history_.undo_label();
    const std::vector<InstanceUid> before = document().uids;
    if (!history_.undo()) return false;
    after_document_change();
    select_if_one_came_back(before);
    status_ = "undid " + label;
    return true;
}

bool Editor::redo() {
    const std::string label = history_.redo_label();
    const std::vector<InstanceUid> before = document().uids;
    if (!history_.redo()) return false;
    after_document_change();
    select_if_one_came_back(before);
    status_ = "redid " + label;
    return true;
}

void Editor::select_if_one_came_back(const std::vector<InstanceUid>& before) {
    InstanceUid back = 0;
    for (const InstanceUid uid : document().uids) {
        if (std::find(before.begin(), before.end(), uid) != before.end()) continue;
        if (back != 0) return;  // several: no obvious one
        back = uid;
    }
    if (back != 0) select(back);
}

std::vector<Problem> Editor::problems(InstanceUid uid) const {
    std::vector<Problem> problems;
    const SceneEmitter* instance = document().instance(uid);
    if (instance == nullptr) return problems;
    if (instance->emitter != nullptr) problems = validate(*instance->emitter);
    for (Problem& p : validate_placement(*instance)) problems.push_back(std::move(p));
    // The links' problems are the scene's ("emitters[i].sub_emitters[j]..."): this instance's, relative to it.
    if (const std::optional<std::size_t> index = document().index_of(uid)) {
        const std::string prefix = "emitters[" + std::to_string(*index) + "].";
        for (Problem& p : validate_sub_emitters(document().file.scene)) {
            if (!p.path.starts_with(prefix)) continue;
            p.path.erase(0, prefix.size());
            problems.push_back(std::move(p));
        }
    }
    if (const std::shared_ptr<render::RenderDesc> look = document().look(uid)) {
        for (Problem& p : render::validate(*look, "render")) problems.push_back(std::move(p));
    }
    return problems;
}

std::vector<Problem> Editor::world_problems() const { return validate(document().file.scene.world); }
std::vector<Problem> Editor::view_problems() const { return render::validate(document().file.view); }

// Selection -----------------------------------------------------------------

void Editor::select(InstanceUid uid) {
    selected_ = document().index_of(uid) ? uid : 0;
    if (selected_ != 0) selected_collider_.reset();
}

InstanceUid Editor::find(const std::string& name) const {
    const Document& doc = document();
    for (std::size_t k = 0; k < doc.size(); ++k) {
        if (doc.file.scene.emitters[k].name == name) return doc.uids[k];
    }
    return 0;
}

// Playback ------------------------------------------------------------------

void Editor::play() {
    if (play_ == ScenePlay::paused) {
        play_ = ScenePlay::playing;
        return;
    }
    if (play_ == ScenePlay::playing) return;
    saved_for_play_ = copy(document());
    play_mark_ = history_.mark();
    play_was_dirty_ = history_.dirty();
    history_.seal();
    simulation_.rebuild(document());
    simulation_.play();
    profiler_.clear();
    play_ = ScenePlay::playing;
    status_ = "playing (stop restores the scene)";
}

void Editor::restart() {
    if (play_ == ScenePlay::editing) {
        play();
        return;
    }
    // Play again from the start with the scene as it is now; stop still
    // goes back to the scene as the first play found it.
    simulation_.rebuild(document());
    simulation_.play();
    profiler_.clear();
    play_ = ScenePlay::playing;
    status_ = "restarted";
}

void Editor::pause() {
    if (play_ == ScenePlay::playing) play_ = ScenePlay::paused;
}

void Editor::stop() {
    if (play_ == ScenePlay::editing) return;
    play_ = ScenePlay::editing;
    if (!history_.rewind_to(play_mark_)) {
        // The play-time state fell off the end of the history: put it back alone.
        history_.reset(std::move(*saved_for_play_));
        if (play_was_dirty_) history_.mark_unsaved();
    }
    saved_for_play_.reset();
    if (selected_ != 0 && !document().index_of(selected_)) selected_ = 0;
    simulation_.rebuild(document());
    status_ = "stopped: the scene is as it was when play was pressed";
}

void Editor::play(InstanceUid uid) { simulation_.play(uid); }
void Editor::pause(InstanceUid uid) { simulation_.pause(uid); }
void Editor::stop(InstanceUid uid) { simulation_.stop(uid); }
void Editor::restart(InstanceUid uid) { simulation_.restart(uid); }

void Editor::set_speed(double speed) { speed_ = std::clamp(std::isfinite(speed) ? speed : 1.0, 0.0, 16.0); }

void Editor::seek(double seconds) {
    if (!std::isfinite(seconds) || seconds < 0.0) seconds = 0.0;
    // Clamped before the conversion: a tick count that fits, and a seek that
    // never re-simulates more than was played.
    const double end = static_cast<double>(simulation_.furthest_tick());
    const double ticks = std::min(std::round(seconds / static_cast<double>(simulation_.tick_dt())), end);
    simulation_.seek(static_cast<std::uint64_t>(ticks));
}

bool Editor::advancing() const {
    if (play_ == ScenePlay::playing) return true;
    if (play_ == ScenePlay::paused) return false;
    for (const InstanceUid uid : document().uids) {
        if (simulation_.state(uid) == PlaybackState::playing) return true;  // a preview
    }
    return false;
}

void Editor::update(double wall_seconds) {
    if (advancing()) {
        const auto start = std::chrono::steady_clock::now();
        const std::uint32_t ticks = simulation_.advance(wall_seconds, speed_);
        if (ticks > 0) {
            const double ms =
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
            profiler_.record(simulation_.world(), ms);
        }
    }
    since_poll_ += wall_seconds;
    if (since_poll_ >= poll_interval) {
        since_poll_ = 0.0;
        poll_files();
    }
}

void Editor::step(std::uint32_t ticks) {
    for (std::uint32_t k = 0; k < ticks; ++k) {
        const auto start = std::chrono::steady_clock::now();
        simulation_.step_ticks(1);
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        profiler_.record(simulation_.world(), ms);
    }
}

// Live reload ---------------------------------------------------------------

bool Editor::poll_files() {
    const std::vector<std::filesystem::path> changed = watcher_.poll();
    if (changed.empty()) return false;
    external_change_ = changed.front().filename().string();
    if (dirty() || play_ != ScenePlay::editing) {
        status_ = external_change_ + " changed on disk: reload or keep yours";
        return false;
    }
    std::string error;
    if (!reload(&error)) {
        status_ = "cannot reload " + external_change_ + ": " + error;
        external_change_.clear();
        return false;
    }
    return true;
}

bool Editor::reload(std::string* error) {
    if (file_.path.empty()) {
        set(error, "the scene has no file");
        return false;
    }
    if (play_ != ScenePlay::editing) {
        // Stop would rewind past the reload and the change on disk would be
        // lost from view: it waits until play stops.
        set(error, "the scene is playing: stop first, then reload");
        return false;
    }
    const InstanceUid keep_selected = selected_;
    const std::string selected_name = selected_ != 0 ? document().instance(selected_)->name : std::string{};
    const Document before = document();
    const render::OrbitCamera keep_camera = camera;
    const OpenFile keep_file = file_;

    std::optional<Document> read = read_document(file_, error);
    if (!read) return false;
    Document reloaded = std::move(*read);
    // The same instances keep their uids (and so the selection and their
    // particles) when the file still has as many; otherwise they are new.
    if (reloaded.size() == before.size()) {
        reloaded.uids = before.uids;
        reloaded.next_uid = before.next_uid;
    } else {
        for (InstanceUid& uid : reloaded.uids) uid += before.next_uid;
        reloaded.next_uid += before.next_uid;
    }
    if (file_.kind == FileKind::emitter && !before.file.scene.emitters.empty()) {
        // An emitter file stores no placement: keep the one set here.
        SceneEmitter& e = reloaded.file.scene.emitters.front();
        const SceneEmitter& old = before.file.scene.emitters.front();
        e.name = old.name;
        e.transform = old.transform;
        e.velocity = old.velocity;
        e.motion = old.motion;
    }
    disk_emitters_.clear();
    for (const SceneEmitter& e : reloaded.file.scene.emitters) {
        if (!e.emitter_path.empty() && e.emitter != nullptr) disk_emitters_[e.emitter_path] = *e.emitter;
    }
    history_.seal();
    commit("Reload " + keep_file.path.filename().string(), std::move(reloaded));
    remember_disk_looks();
    history_.seal();
    history_.mark_saved();
    camera = keep_camera;
    if (document().index_of(keep_selected)) {
        selected_ = keep_selected;
    } else {
        selected_ = selected_name.empty() ? 0 : find(selected_name);
    }
    watch_document_files();
    external_change_.clear();
    status_ = "reloaded " + keep_file.path.filename().string();
    return true;
}

void Editor::keep_mine() {
    external_change_.clear();
    history_.mark_unsaved();
    status_ = "kept the open version; the file on disk differs";
}

// View ----------------------------------------------------------------------

void Editor::frame_selection() {
    const EmitterId id = simulation_.id(selected_);
    if (id.is_null()) return;
    const World& world = simulation_.world();
    const EmitterStats& stats = world.stats(id);
    vec3 center = world.transform(id).position;
    float radius = 1.0f;
    const auto finite = [](vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); };
    if (stats.alive > 0 && finite(stats.bounds.min) && finite(stats.bounds.max)) {
        center = 0.5f * (stats.bounds.min + stats.bounds.max);
        radius = std::max(0.5f * glm::length(stats.bounds.max - stats.bounds.min), 0.25f);
    }
    camera.target = center;
    const float half_fov = 0.5f * camera.fov_y;
    camera.distance = std::clamp(1.2f * radius / std::sin(half_fov), 1.5f * camera.near_plane, 0.5f * camera.far_plane);
}

}  // namespace mote::editor
