// The editor's commands on a collider's geometry (Editor, editor.hpp): a
// heightfield respaced or its heights scaled, a mesh read from its file.
// HeightfieldShape and TriangleMesh are immutable and shared, so an edit
// builds a new one through the core's factory, whose rules decide; a refused
// edit leaves the document as it was and keeps its problems for the form.

#include <cmath>
#include <string>
#include <vector>

#include "mote/format_value.hpp"
#include "mote/io/mesh_file.hpp"

#include "editor.hpp"

namespace mote::editor {
namespace {

std::vector<Problem> prefixed(std::vector<Problem> problems, const std::string& prefix) {
    for (Problem& p : problems) p.path = prefix + "." + p.path;
    return problems;
}

}  // namespace

std::shared_ptr<const HeightfieldShape> default_heightfield() {
    constexpr std::uint32_t kSamples = 17;
    return make_heightfield(kSamples, kSamples, 0.25f, 0.25f, std::vector<float>(kSamples * kSamples, 0.0f));
}

bool Editor::refuse_geometry(std::size_t index, std::vector<Problem> problems) {
    refused_geometry_ = std::move(problems);
    refused_geometry_index_ = index;
    return false;
}

bool Editor::set_heightfield_cell_size(std::size_t index, float cell_x, float cell_z, const std::string& merge_key) {
    const std::vector<SceneCollider>& list = document().file.scene.colliders;
    if (index >= list.size() || list[index].collider.heightfield == nullptr) return false;
    const HeightfieldShape& grid = *list[index].collider.heightfield;
    std::vector<Problem> problems;
    SceneCollider draft = list[index];
    draft.collider.heightfield =
        make_heightfield(grid.columns(), grid.rows(), cell_x, cell_z,
                         std::vector<float>(grid.heights().begin(), grid.heights().end()), &problems);
    if (draft.collider.heightfield == nullptr)
        return refuse_geometry(index, prefixed(std::move(problems), "heightfield"));
    edit_collider(index, draft, merge_key);
    return true;
}

bool Editor::scale_heightfield_heights(std::size_t index, float factor) {
    const std::vector<SceneCollider>& list = document().file.scene.colliders;
    if (index >= list.size() || list[index].collider.heightfield == nullptr) return false;
    const HeightfieldShape& grid = *list[index].collider.heightfield;
    const std::string path = "heightfield.height_scale";
    if (!std::isfinite(factor)) return refuse_geometry(index, {{path, "must be finite", format_value(factor)}});
    std::vector<float> heights(grid.heights().begin(), grid.heights().end());
    for (float& h : heights) h *= factor;
    SceneCollider draft = list[index];
    draft.collider.heightfield =
        make_heightfield(grid.columns(), grid.rows(), grid.cell_x(), grid.cell_z(), std::move(heights));
    if (draft.collider.heightfield == nullptr) {
        return refuse_geometry(index, {{path, "must leave every height finite", format_value(factor)}});
    }
    edit_collider(index, draft, {});
    seal();  // a scale is applied once, never merged with the next
    return true;
}

std::filesystem::path Editor::mesh_file_path(const std::string& mesh_path) const {
    return file_.path.parent_path() / std::filesystem::path(mesh_path);
}

bool Editor::load_collider_mesh(std::size_t index, const std::string& mesh_path, std::string* error) {
    const std::vector<SceneCollider>& list = document().file.scene.colliders;
    if (index >= list.size()) return false;
    const auto refuse = [&](const std::string& rule) {
        const Problem problem{"mesh", rule, "\"" + mesh_path + "\""};
        if (error != nullptr) *error = problem.message();
        status_ = "mesh not loaded: " + problem.message();
        return refuse_geometry(index, {problem});
    };
    if (mesh_path.empty()) return refuse("must name a mesh file (OBJ, PLY, or another assimp reads)");
    io::ResolvedMesh loaded = io::load_mesh(mesh_file_path(mesh_path));
    if (loaded.mesh == nullptr) return refuse("must be a mesh file that loads (" + loaded.error + ")");
    SceneCollider draft = list[index];
    draft.mesh_path = mesh_path;
    draft.collider.mesh = std::move(loaded.mesh);
    const bool changed = !(draft == list[index]);
    edit_collider(index, draft, {});
    seal();
    status_ = (changed ? "loaded " : "unchanged: ") + mesh_path + " (" +
              std::to_string(draft.collider.mesh->triangle_count()) + " triangles)";
    return true;
}

}  // namespace mote::editor
