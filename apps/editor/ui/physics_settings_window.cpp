// The "Physics settings" window: the scene's world settings (SceneWorld:
// the time stepper, the solver and its quality, threads, bounds), each an
// undoable edit.

#include <string>

#include <imgui.h>

#include "field_widgets.hpp"
#include "layout.hpp"
#include "windows.hpp"

namespace mote::editor::ui {

void physics_settings_window(Context& c) {
    if (!c.ui.windows.physics_settings) return;
    place_next_window(Pane::physics_settings, c.ui.reset_layout);
    if (!ImGui::Begin("Physics settings", &c.ui.windows.physics_settings)) {
        ImGui::End();
        return;
    }
    Editor& editor = c.editor;
    SceneWorld w = editor.document().file.scene.world;
    Form f(editor.world_problems());
    ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x * 0.5f);
    section("Time stepper");
    f.combo("Update mode", "update_mode", w.update_mode, {"engine par", "fixed update", "fixed time step"},
            {"", "",
             "engine par: one update of the frame's dt; fixed update: whole fixed steps as one update; "
             "fixed time step: one update per fixed step"});
    if (w.update_mode != UpdateMode::engine_par) {
        f.drag("Fixed dt", "fixed_dt", w.fixed_dt, {"s", "(0, 1]"}, 0.0005f, 0.0001f, 1.0f, "%.5f");
        f.drag("Substep cap", "max_substeps", w.max_substeps,
               {"steps", "1 .. 1000", "most fixed steps one frame may run; the rest is dropped"}, 0.2f, 1, 1000);
    }
    section("Inter-collisions");
    f.combo("Solver", "solver", w.solver, {"reference", "grid"},
            {"", "", "reference: the thesis's all-pairs loop; grid: a hashed uniform grid with coloured cells"});
    f.drag("Iterations", "collision_iterations", w.collision_iterations,
           {"passes", "1 .. 64", "collision passes per substep, each followed by the boundary"}, 0.1f, 1, 64);
    f.drag("Substeps", "collision_substeps", w.collision_substeps,
           {"substeps", "1 .. 64", "integrate, collide and bounce this many times per update"}, 0.1f, 1, 64);
    f.combo("Scheme", "collision_scheme", w.collision_scheme, {"Gauss-Seidel", "Jacobi"},
            {"", "", "Gauss-Seidel: later pairs see earlier ones; Jacobi: averaged corrections"});
    f.drag("Restitution threshold", "restitution_threshold", w.restitution_threshold,
           {"m/s", ">= 0", "contacts closing slower than this do not bounce"}, 0.01f, 0.0f, 100.0f);
    f.drag("Max depenetration", "max_depenetration_speed", w.max_depenetration_speed,
           {"m/s", "> 0", "deep overlaps separate no faster than this"}, 0.05f, 0.0f, 1000.0f);
    section("Other");
    f.combo("Bounds", "bounds_method", w.bounds_method, {"exact", "max distance"},
            {"", "", "exact: min and max over every particle; max distance: a cube, cheaper and looser"});
    bool own_threads = w.threads.has_value();
    if (f.checkbox("Set threads", "threads", own_threads, {"", "", "off: the world's default (1)"})) {
        w.threads = own_threads ? std::optional<std::uint32_t>(1u) : std::nullopt;
    }
    if (w.threads) {
        f.drag("Threads", "threads", *w.threads,
               {"threads", "0 .. 256", "0: as many as the machine runs; results do not depend on it"}, 0.1f, 0, 256);
    }
    ImGui::PopItemWidth();
    apply(editor, f, [&](const std::string& key) { editor.edit_world(w, key); });
    other_problems(f, {""});
    ImGui::End();
}

}  // namespace mote::editor::ui
