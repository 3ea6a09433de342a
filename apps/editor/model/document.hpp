#pragma once
/// The editor's document: what a scene file holds (the scene, its view, the
/// emitters' looks) plus a stable id for each instance, so that the
/// selection and the running world follow an instance through edits, undo
/// and reloads although its index changes.
///
/// Documents are values. copy() deep-copies the emitter descs and looks that
/// the file's instances point to, keeping which instances share one (two
/// instances naming one emitter file share its desc, so an edit to one shows
/// in both, as in the thesis's resource manager).

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "mote/io/scene_file.hpp"

namespace mote::editor {

/// Names one instance for the document's whole life; 0 names none.
using InstanceUid = std::uint64_t;

struct Document {
    io::SceneFile file;
    /// uids[k] names file.scene.emitters[k] (and file.looks[k], and
    /// file.look_paths[k]: the look file it came from, "" for an inline look).
    std::vector<InstanceUid> uids;
    InstanceUid next_uid = 1;

    std::size_t size() const { return uids.size(); }
    std::optional<std::size_t> index_of(InstanceUid uid) const;
    /// Null when no instance has that uid.
    SceneEmitter* instance(InstanceUid uid);
    const SceneEmitter* instance(InstanceUid uid) const;
    /// The instance's look; null when it has none (it draws RenderDesc{}).
    std::shared_ptr<render::RenderDesc> look(InstanceUid uid) const;

    /// The look file the instance's look came from ("" for an inline look).
    const std::string& look_path(InstanceUid uid) const;

    /// Inserts an instance at `index` (the end when past it) and returns its uid.
    InstanceUid insert(SceneEmitter instance, std::shared_ptr<render::RenderDesc> look, std::size_t index,
                       std::string look_path = {});
    /// Removes the instance; false when there is none with that uid.
    bool erase(InstanceUid uid);
};

/// A document for a scene file's contents, with fresh uids.
Document make_document(io::SceneFile file);

/// A deep copy: no desc or look shared with `document`, the same sharing
/// between instances, the same uids.
Document copy(const Document& document);

/// Whether two documents hold the same values (descs and looks compared by
/// value, not by pointer) and the same uids.
bool same_content(const Document& a, const Document& b);

/// An instance of `desc` named `name` at the origin.
SceneEmitter make_instance(std::string name, const EmitterDesc& desc);

}  // namespace mote::editor
