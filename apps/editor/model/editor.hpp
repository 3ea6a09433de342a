#pragma once
/// The editor without its window: the open document and its file, undo and
/// redo, the selection, the world that plays it, the timeline, live reload
/// and the profiler. Every change a user can make is a method here; the
/// ImGui layer (apps/editor/ui) only draws this state and calls these
/// methods, so all of it is tested without a window (tests/editor).

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mote/io/format.hpp"
#include "mote/render/camera.hpp"

#include "document.hpp"
#include "file_watch.hpp"
#include "history.hpp"
#include "profiler.hpp"
#include "simulation.hpp"

namespace mote::editor {

/// What the open document was read from and is saved to.
enum class FileKind {
    scene,    ///< a scene file: every instance, the view
    emitter,  ///< an emitter file, shown as a scene of its one instance
};

struct OpenFile {
    std::filesystem::path path;  ///< empty for a new, never saved document
    io::Format format = io::Format::json;
    FileKind kind = FileKind::scene;
};

/// The scene's play state (the thesis's scene playback: play saves the
/// scene, stop restores it).
enum class ScenePlay { editing, playing, paused };
std::string_view to_string(ScenePlay play);

/// The grid a new heightfield collider starts with: flat at local y = 0,
/// 17 x 17 samples 0.25 m apart (4 m square), for the artist to reshape in
/// a file and respace or scale here.
std::shared_ptr<const HeightfieldShape> default_heightfield();

class Editor {
public:
    /// An empty, untitled scene.
    Editor();

    // Document and file -------------------------------------------------
    const Document& document() const { return history_.current(); }
    const OpenFile& file() const { return file_; }
    bool dirty() const { return history_.dirty(); }
    /// "fountain.scene.json* - mote-editor" (the star marks unsaved changes).
    std::string title() const;

    /// A new, empty scene (no instance). Unsaved changes are the caller's
    /// to ask about (dirty()).
    void new_scene();
    /// Opens a scene or emitter file, JSON or binary. On failure the open
    /// document is kept and the message names every problem.
    bool open(const std::filesystem::path& path, std::string* error = nullptr);
    /// Saves to the open file; a new document needs save_as. Refused, the
    /// file untouched and the message saying why: a document with problems
    /// (it would not load), an emitter file with other than one instance,
    /// and any save while the scene plays (stop drops what was edited).
    bool save(std::string* error = nullptr);
    /// Saves to `path`, in JSON or binary by its extension (".bin": binary),
    /// as a scene, or as an emitter file when `path` ends in .emitter.json or
    /// .emitter.bin and the document has exactly one instance.
    bool save_as(const std::filesystem::path& path, std::string* error = nullptr);

    // Edits (each one undoable) ------------------------------------------
    // Edits with the same `merge_key` one after another, with no seal()
    // between, become one undo step: a slider's drag.
    void edit_emitter(InstanceUid uid, const EmitterDesc& desc, const std::string& merge_key = {});
    void edit_look(InstanceUid uid, const render::RenderDesc& look, const std::string& merge_key = {});
    /// Transform, velocity and motion of the instance's parent.
    void edit_placement(InstanceUid uid, const Transform& transform, vec3 velocity, const ParentMotion& motion,
                        const std::string& merge_key = {});
    /// The instance's sub-emitter links (mote/sub_emitter.hpp), children by name.
    void edit_sub_emitters(InstanceUid uid, const std::vector<SceneSubEmitter>& links,
                           const std::string& merge_key = {});
    void rename(InstanceUid uid, const std::string& name);
    void edit_world(const SceneWorld& world, const std::string& merge_key = {});
    void edit_view(const render::ViewDesc& view, const std::string& merge_key = {});
    /// New instances from a preset (mote::presets): one for an emitter
    /// preset, every instance of a scene preset with its placement, motion
    /// and look (one undo step). Returns the first's uid and selects it; 0,
    /// with `error`, for an unknown or broken preset.
    InstanceUid create_from_preset(const std::string& preset, std::string* error = nullptr);
    /// A new instance of `desc`, selected.
    InstanceUid create(const std::string& name, const EmitterDesc& desc, const render::RenderDesc& look);
    /// A copy of the instance with its own desc and look, placed after it, selected.
    InstanceUid duplicate(InstanceUid uid);
    void remove(InstanceUid uid);
    /// Ends the current gesture (see History::seal).
    void seal() { history_.seal(); }

    // World colliders (editor_colliders.cpp), by index in the scene's list,
    // which is the order particles meet them in. Each edit is undoable.
    /// A collider of `shape` with the defaults, at the end of the list,
    /// named after its shape, selected. Returns its index.
    std::size_t add_collider(ColliderShape shape);
    /// A copy placed after it, selected; nothing (and nullopt) for a bad index.
    std::optional<std::size_t> duplicate_collider(std::size_t index);
    void remove_collider(std::size_t index);
    void rename_collider(std::size_t index, const std::string& name);
    /// Shape, dimensions, material, layer, transform and motion at once (a
    /// form's draft); the name too.
    void edit_collider(std::size_t index, const SceneCollider& collider, const std::string& merge_key = {});
    /// Problems of the collider, paths relative to it ("radius",
    /// "transform.position", "motion.period"), then those of its last
    /// refused geometry edit (below) until the document next changes.
    std::vector<Problem> collider_problems(std::size_t index) const;

    // Collider geometry (editor_collider_geometry.cpp). The shapes are
    // immutable and shared, so each edit makes a new one through the core's
    // factories; one whose rules refuse the values changes nothing, and its
    // problems show in collider_problems() beside the field.
    /// The heightfield's samples respaced `cell_x` along x and `cell_z` along
    /// z (unit: m, > 0). Problems at "heightfield.cell_size.x"/".z".
    bool set_heightfield_cell_size(std::size_t index, float cell_x, float cell_z, const std::string& merge_key = {});
    /// Every height multiplied by `factor` (about the collider's local y = 0).
    /// Problems at "heightfield.height_scale" (finite, every height stays finite).
    bool scale_heightfield_heights(std::size_t index, float factor);
    /// Reads the mesh file at `mesh_path` (relative to the scene file's
    /// folder, '/' separators; for an untitled scene, to the working folder)
    /// through io, and sets the collider's mesh and path as one step. A file
    /// that does not load changes nothing; its reason is the problem at
    /// "mesh" ("must be a mesh file that loads (No such file or directory),
    /// got \"roof.obj\"") and in `error`. Reading the same path again takes in a changed file.
    bool load_collider_mesh(std::size_t index, const std::string& mesh_path, std::string* error = nullptr);
    /// Where the collider's mesh file is on disk.
    std::filesystem::path mesh_file_path(const std::string& mesh_path) const;
    /// The selected collider; selecting one clears the instance selection and
    /// selecting an instance clears this.
    std::optional<std::size_t> selected_collider() const { return selected_collider_; }
    void select_collider(std::optional<std::size_t> index);
    /// The first collider with that name.
    std::optional<std::size_t> find_collider(const std::string& name) const;

    // World force fields (editor_force_fields.cpp), by index in the scene's
    // list, as colliders are. Each edit is undoable.
    /// A field of `kind` with the defaults at the end of the list, named after its kind. Returns its index.
    std::size_t add_force_field(ForceFieldKind kind);
    void remove_force_field(std::size_t index);
    /// Desc, name and transform at once (a form's draft).
    void edit_force_field(std::size_t index, const SceneForceField& field, const std::string& merge_key = {});
    /// Problems of the field, paths relative to it ("field.radius", "transform.position").
    std::vector<Problem> force_field_problems(std::size_t index) const;

    bool undo();
    bool redo();
    const History& history() const { return history_; }

    /// Problems of the instance: its emitter's with the emitter's paths
    /// ("physics.collider.radius.value"), its placement's ("transform.position",
    /// "velocity", "motion.radius") and its look's ("render.size.scale").
    std::vector<Problem> problems(InstanceUid uid) const;
    /// Problems of the world settings ("fixed_dt") and of the view ("camera.distance").
    std::vector<Problem> world_problems() const;
    std::vector<Problem> view_problems() const;

    // Selection ----------------------------------------------------------
    InstanceUid selected() const { return selected_; }
    void select(InstanceUid uid);  ///< 0 clears; an unknown uid clears
    /// The first instance with that name, 0 when none.
    InstanceUid find(const std::string& name) const;

    // Playback -----------------------------------------------------------
    ScenePlay scene_play() const { return play_; }
    /// From editing: remembers the document (the scene is saved) and plays
    /// every instance from the start. From paused: resumes. While the scene
    /// plays, instances that join it (created, duplicated, a delete undone)
    /// start at once when their desc starts on play.
    void play();
    void pause();
    /// Plays the scene again from the start, as it is now (from editing: play()).
    void restart();
    /// Back to editing: the document is what it was when play was pressed
    /// (edits made while playing are dropped, also from undo) and the world
    /// is rebuilt from it, every instance stopped.
    void stop();

    // Per instance, in any mode (a preview while editing).
    void play(InstanceUid uid);
    void pause(InstanceUid uid);
    void stop(InstanceUid uid);
    void restart(InstanceUid uid);

    /// Multiplies wall time in update() (0 .. 16).
    void set_speed(double speed);
    double speed() const { return speed_; }

    /// The timeline: to scene time `seconds` (rounded to a tick), re-simulated
    /// from the nearest keyframe; identical to having played up to there.
    /// Clamped to the timeline, [origin, furthest tick]: it scrubs what was
    /// played (playing, or `frames` in a script, goes further).
    void seek(double seconds);

    /// Once per frame with the wall time since the last: advances the
    /// simulation while playing (whole ticks), records the profiler, and
    /// polls the open files for changes (at most every `poll_interval`).
    void update(double wall_seconds);
    /// Runs exactly `ticks` ticks whatever the wall clock (scripts, tests),
    /// as update() would while playing.
    void step(std::uint32_t ticks);
    /// Whether update() moves time on: the scene plays, or while editing an
    /// instance is previewed. A window may sleep until input when it does not.
    bool advancing() const;

    const Simulation& simulation() const { return simulation_; }
    const Profiler& profiler() const { return profiler_; }

    // Live reload --------------------------------------------------------
    /// Files that make up the document (the scene, the emitter, mesh and
    /// look files it names), as watched for changes. A file whose contents
    /// did not change (touched, saved again alike) is no change.
    const std::vector<std::filesystem::path>& watched_files() const { return watcher_.files(); }
    /// Checks the watched files now (update() calls it every so often).
    /// A changed file is reloaded at once when there are no unsaved changes
    /// and the scene is not playing; otherwise the change waits in
    /// external_change() for reload() or keep_mine(). Returns whether it reloaded.
    bool poll_files();
    /// A change on disk not yet taken in ("" when none): the file's name.
    const std::string& external_change() const { return external_change_; }
    /// Refused while the scene plays (the change waits for stop).
    /// Reloads the document from disk, keeping the camera and the selection
    /// (by uid when the instance count is the same, by name otherwise). An
    /// undo step: undo gives back what was there before.
    bool reload(std::string* error = nullptr);
    /// Ignores the pending change: what is open wins (and is unsaved).
    void keep_mine();
    double poll_interval = 0.25;  ///< seconds between polls in update()

    // View ---------------------------------------------------------------
    /// The viewport's camera. Not part of the document: orbiting marks
    /// nothing unsaved. store_camera() writes it into the document's view.
    render::OrbitCamera camera;
    void store_camera();
    /// Points the camera at the selected instance's particles (or its
    /// position when it has none), at a distance that shows them all.
    void frame_selection();

    /// The last message for the status bar (a save, an error, a reload).
    const std::string& status() const { return status_; }

private:
    void commit(std::string label, Document next, const std::string& merge_key = {});
    void after_document_change();
    void load_document(Document document, OpenFile file);
    void watch_document_files();
    bool save_to(const OpenFile& target, std::string* error);
    std::filesystem::path emitter_file_path(const SceneEmitter& instance) const;
    // Look files (editor_look_files.cpp).
    /// Where instance k's look file is when the scene sits in `folder`.
    std::filesystem::path look_file_path(const Document& doc, std::size_t k, const std::filesystem::path& folder) const;
    /// Every look file the document names, once each.
    std::vector<std::filesystem::path> look_files() const;
    void remember_disk_looks();
    /// Saves the looks from look files that differ from the files on disk.
    bool save_look_files(const std::filesystem::path& folder, std::string* error);
    void select_if_one_came_back(const std::vector<InstanceUid>& before);
    /// Keeps `problems` for collider_problems(index); returns false (the edit refused).
    bool refuse_geometry(std::size_t index, std::vector<Problem> problems);

    History history_;
    OpenFile file_;
    Simulation simulation_;
    Profiler profiler_;
    FileWatcher watcher_;
    InstanceUid selected_ = 0;
    std::optional<std::size_t> selected_collider_;
    /// The last refused geometry edit's problems, of the collider at
    /// refused_geometry_index_; cleared when the document changes.
    std::vector<Problem> refused_geometry_;
    std::size_t refused_geometry_index_ = 0;
    ScenePlay play_ = ScenePlay::editing;
    std::optional<Document> saved_for_play_;
    History::Mark play_mark_;
    bool play_was_dirty_ = false;
    double speed_ = 1.0;
    double since_poll_ = 0.0;
    std::string external_change_;
    std::string status_;
    /// The emitter files the scene names, as they are on disk: a save
    /// rewrites only those that changed.
    std::map<std::string, EmitterDesc> disk_emitters_;
    /// The look files the document names (by their path on disk), as they
    /// are there: a save rewrites only those whose look was edited.
    std::map<std::string, render::RenderDesc> disk_looks_;
};

}  // namespace mote::editor
