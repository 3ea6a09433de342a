#include "events_log.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <random>

#include <nlohmann/json.hpp>

#include "writable.hpp"

namespace mote::cli {
namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

Json vec(vec3 v) { return Json::array({v.x, v.y, v.z}); }

// The handle's place in the scene's list (-1: not one of them).
template <class Id>
std::int64_t index_of(const std::vector<Id>& ids, Id id) {
    const auto it = std::find(ids.begin(), ids.end(), id);
    return it == ids.end() ? -1 : std::int64_t(it - ids.begin());
}

}  // namespace

EventsLog::~EventsLog() {
    if (file_ == nullptr) return;
    std::fclose(file_);
    std::error_code ec;
    fs::remove(temporary_, ec);
}

std::optional<std::string> EventsLog::open(const fs::path& path, bool force) {
    std::error_code ec;
    if (fs::exists(fs::symlink_status(path, ec)) && !force) return path.string() + " exists; --force replaces it";
    if (std::optional<std::string> why = cannot_save_to(path)) return path.string() + ": " + *why;
    path_ = path;
    std::random_device random;
    temporary_ = path;
    temporary_ += ".tmp-" + std::to_string(random());
    file_ = std::fopen(temporary_.c_str(), "wbx");
    if (file_ == nullptr) return "cannot create " + temporary_.string() + ": " + std::strerror(errno);
    return std::nullopt;
}

void EventsLog::write_step(std::int64_t step, double time, const World& world, const SceneDesc& scene,
                           const BuiltWorld& built) {
    if (file_ == nullptr) return;
    const auto put = [&](Json& j) {
        line_ = j.dump();
        line_ += '\n';
        std::fwrite(line_.data(), 1, line_.size(), file_);
        ++lines_;
    };
    for (std::size_t k = 0; k < built.ids.size(); ++k) {
        const EmitterEvents e = world.events(built.ids[k]);
        const std::string& name = scene.emitters[k].name;
        const auto head = [&](const char* kind, std::uint32_t particle, double emitter_time) {
            return Json{{"step", step},    {"time", time},         {"kind", kind},
                        {"emitter", name}, {"particle", particle}, {"emitter_time", emitter_time}};
        };
        for (const HitEvent& h : e.hits) {
            const bool contact = h.other_particle != kNoParticle;  // particle-particle
            Json j = head(contact ? "contact" : "hit", h.particle, h.time);
            j["position"] = vec(h.position), j["normal"] = vec(h.normal);
            j["normal_speed"] = h.normal_speed, j["impulse"] = h.impulse;
            if (contact) {
                const std::int64_t other = index_of(built.ids, h.other_emitter);
                j["other_emitter"] = other < 0 ? std::string() : scene.emitters[std::size_t(other)].name;
                j["other_particle"] = h.other_particle;
            } else {
                j["collider"] = index_of(built.colliders, h.collider);
            }
            put(j);
        }
        for (const DeathEvent& d : e.deaths) {
            Json j = head("death", d.particle, d.time);
            j["position"] = vec(d.position), j["velocity"] = vec(d.velocity);
            j["cause"] = std::string(to_string(d.cause));
            if (d.cause == DeathCause::kill_volume) j["volume"] = index_of(built.volumes, d.volume);
            put(j);
        }
        for (const TriggerEvent& t : e.triggers) {
            Json j = head(t.change == TriggerChange::enter ? "enter" : "leave", t.particle, t.time);
            j["position"] = vec(t.position);
            j["volume"] = index_of(built.volumes, t.volume);
            put(j);
        }
        if (e.hits_dropped + e.deaths_dropped + e.triggers_dropped > 0) {
            Json j{{"step", step},
                   {"time", time},
                   {"kind", "dropped"},
                   {"emitter", name},
                   {"hits", e.hits_dropped},
                   {"deaths", e.deaths_dropped},
                   {"triggers", e.triggers_dropped}};
            put(j);
        }
    }
}

std::optional<std::string> EventsLog::finish() {
    if (file_ == nullptr) return std::nullopt;
    std::string why;
    if (std::fflush(file_) != 0 || ::fsync(fileno(file_)) != 0) why = std::strerror(errno);
    if (std::fclose(file_) != 0 && why.empty()) why = std::strerror(errno);
    file_ = nullptr;
    std::error_code ec;
    if (why.empty()) {
        fs::rename(temporary_, path_, ec);
        if (ec) why = ec.message();
    }
    if (why.empty()) return std::nullopt;
    fs::remove(temporary_, ec);
    return "cannot save " + path_.string() + ": " + why;
}

}  // namespace mote::cli
