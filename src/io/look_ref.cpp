#include "look_ref.hpp"

namespace mote::io::detail {

void LookRefs::read(const Json& node, const std::string& path, std::shared_ptr<render::RenderDesc>& look,
                    std::string& look_path) {
    look_path.clear();
    if (node.is_object()) {
        look = std::make_shared<render::RenderDesc>();
        if (r_.read(node, path, *look) && meshes_ != nullptr) meshes_->resolve(r_, path, *look);
        return;
    }
    look = nullptr;
    if (!node.is_string()) {
        r_.type_error(node, path, "must be a look object or a path to a look file (a string)");
        r_.mark_failed(path);
        return;
    }
    const std::string& file = node.get_ref<const std::string&>();
    if (file.empty()) {
        r_.error_at(path, "must not be an empty path", "\"\"");
        r_.mark_failed(path);
        return;
    }
    look_path = file;
    look = resolve(path, file);
}

std::shared_ptr<render::RenderDesc> LookRefs::resolve(const std::string& path, const std::string& file) {
    if (const auto done = resolved_.find(file); done != resolved_.end()) {
        if (done->second == nullptr) r_.mark_failed(path);
        return done->second;
    }
    ResolvedLook found;
    if (resolve_)
        found = resolve_(file);
    else
        found.error = "this reader was given no way to open look files";
    if (!found.error.empty()) r_.error_at(path, "cannot read \"" + file + "\": " + found.error);
    r_.sink().append(found.diagnostics);
    if (found.look == nullptr) {
        // A file that read but had errors: say which reference it failed.
        if (found.error.empty()) r_.error_at(path, "cannot use \"" + file + "\": the look file has errors");
        r_.mark_failed(path);
    }
    return resolved_[file] = found.look;
}

}  // namespace mote::io::detail
