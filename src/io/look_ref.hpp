#pragma once
// An emitter's "render": a look object, or (version 6) the path of a look
// file, relative to the folder of the file that holds the "render". One
// reader resolves each path once, so emitters naming one file share its look
// even when the resolver does not cache.

#include <map>
#include <memory>
#include <string>

#include "mote/io/look_file.hpp"

#include "json_reader.hpp"
#include "look_mesh_io.hpp"

namespace mote::io::detail {

class LookRefs {
public:
    /// `meshes` gives inline looks their user meshes (a look file's are its
    /// own reader's, against its own folder); null: none resolved.
    LookRefs(JsonReader& reader, const LookResolver& resolve, LookMeshes* meshes = nullptr)
        : r_(reader), resolve_(resolve), meshes_(meshes) {}

    /// Reads `node` at `path` into `look` (null when the file failed) and, for
    /// a path, `look_path`; a failed file is reported at `path` with the look
    /// file's own diagnostics after it.
    void read(const Json& node, const std::string& path, std::shared_ptr<render::RenderDesc>& look,
              std::string& look_path);

private:
    std::shared_ptr<render::RenderDesc> resolve(const std::string& path, const std::string& file);

    JsonReader& r_;
    const LookResolver& resolve_;
    LookMeshes* meshes_;
    std::map<std::string, std::shared_ptr<render::RenderDesc>> resolved_;
};

}  // namespace mote::io::detail
