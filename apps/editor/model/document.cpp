#include "document.hpp"

#include <algorithm>
#include <map>

namespace mote::editor {

std::optional<std::size_t> Document::index_of(InstanceUid uid) const {
    const auto it = std::find(uids.begin(), uids.end(), uid);
    if (uid == 0 || it == uids.end()) return std::nullopt;
    return static_cast<std::size_t>(it - uids.begin());
}

SceneEmitter* Document::instance(InstanceUid uid) {
    const std::optional<std::size_t> k = index_of(uid);
    return k ? &file.scene.emitters[*k] : nullptr;
}

const SceneEmitter* Document::instance(InstanceUid uid) const {
    const std::optional<std::size_t> k = index_of(uid);
    return k ? &file.scene.emitters[*k] : nullptr;
}

std::shared_ptr<render::RenderDesc> Document::look(InstanceUid uid) const {
    const std::optional<std::size_t> k = index_of(uid);
    return k && *k < file.looks.size() ? file.looks[*k] : nullptr;
}

const std::string& Document::look_path(InstanceUid uid) const {
    static const std::string none;
    const std::optional<std::size_t> k = index_of(uid);
    return k ? io::look_path_of(file, *k) : none;
}

InstanceUid Document::insert(SceneEmitter instance, std::shared_ptr<render::RenderDesc> look, std::size_t index,
                             std::string look_path) {
    file.looks.resize(uids.size());
    file.look_paths.resize(uids.size());
    index = std::min(index, uids.size());
    const InstanceUid uid = next_uid++;
    const auto at = static_cast<std::ptrdiff_t>(index);
    file.scene.emitters.insert(file.scene.emitters.begin() + at, std::move(instance));
    file.looks.insert(file.looks.begin() + at, std::move(look));
    file.look_paths.insert(file.look_paths.begin() + at, std::move(look_path));
    uids.insert(uids.begin() + at, uid);
    return uid;
}

bool Document::erase(InstanceUid uid) {
    const std::optional<std::size_t> k = index_of(uid);
    if (!k) return false;
    file.looks.resize(uids.size());
    file.look_paths.resize(uids.size());
    const auto at = static_cast<std::ptrdiff_t>(*k);
    file.scene.emitters.erase(file.scene.emitters.begin() + at);
    file.looks.erase(file.looks.begin() + at);
    file.look_paths.erase(file.look_paths.begin() + at);
    uids.erase(uids.begin() + at);
    return true;
}

Document make_document(io::SceneFile file) {
    Document document;
    document.file = std::move(file);
    document.file.looks.resize(document.file.scene.emitters.size());
    document.file.look_paths.resize(document.file.scene.emitters.size());
    for (std::size_t k = 0; k < document.file.scene.emitters.size(); ++k) document.uids.push_back(document.next_uid++);
    return document;
}

namespace {

// Copies each distinct object once, so pointers shared in the source are
// shared in the copy and nothing is shared between source and copy.
template <typename T>
class SharingCopier {
public:
    std::shared_ptr<T> operator()(const std::shared_ptr<T>& source) {
        if (source == nullptr) return nullptr;
        std::shared_ptr<T>& copy = copies_[source.get()];
        if (copy == nullptr) copy = std::make_shared<T>(*source);
        return copy;
    }

private:
    std::map<const T*, std::shared_ptr<T>> copies_;
};

template <typename T>
bool same_value(const std::shared_ptr<T>& a, const std::shared_ptr<T>& b) {
    if (a == nullptr || b == nullptr) return a == b;
    return *a == *b;
}

}  // namespace

Document copy(const Document& document) {
    Document result = document;
    SharingCopier<EmitterDesc> copy_emitter;
    SharingCopier<render::RenderDesc> copy_look;
    for (SceneEmitter& e : result.file.scene.emitters) e.emitter = copy_emitter(e.emitter);
    for (std::shared_ptr<render::RenderDesc>& look : result.file.looks) look = copy_look(look);
    return result;
}

bool same_content(const Document& a, const Document& b) {
    if (a.uids != b.uids || !(a.file.scene == b.file.scene) || !(a.file.view == b.file.view) ||
        a.file.has_view != b.file.has_view || a.file.looks.size() != b.file.looks.size() ||
        a.file.look_paths != b.file.look_paths) {
        return false;
    }
    for (std::size_t k = 0; k < a.file.looks.size(); ++k) {
        if (!same_value(a.file.looks[k], b.file.looks[k])) return false;
    }
    return true;
}

SceneEmitter make_instance(std::string name, const EmitterDesc& desc) {
    SceneEmitter instance;
    instance.name = std::move(name);
    instance.emitter = std::make_shared<EmitterDesc>(desc);
    return instance;
}

}  // namespace mote::editor
