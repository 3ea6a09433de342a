#include "info_command.hpp"

#include <charconv>
#include <cstdint>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "mote/io/emitter_file.hpp"
#include "mote/io/hash.hpp"
#include "mote/io/look_file.hpp"
#include "mote/io/resource_cache.hpp"
#include "mote/io/scene_file.hpp"
#include "mote/io/snapshot_file.hpp"

#include "file_kind.hpp"

namespace mote::cli {
namespace {

using Json = nlohmann::ordered_json;

struct InfoOptions {
    std::string file;
    bool json = false;
};

// Enumerator names as files write them.
std::string_view name(SpawnMode m) {
    return m == SpawnMode::single ? "single" : m == SpawnMode::burst ? "burst" : "flow";
}
std::string_view name(ColliderType t) {
    return t == ColliderType::none ? "none" : t == ColliderType::point ? "point" : "sphere";
}
std::string_view name(BoundaryEffect e) { return e == BoundaryEffect::contain ? "contain" : "kill"; }
std::string_view name(SimulationSpace s) { return s == SimulationSpace::local ? "local" : "global"; }
std::string_view name(BoundaryType t) {
    switch (t) {
        case BoundaryType::none: return "none";
        case BoundaryType::plane: return "plane";
        case BoundaryType::sphere: return "sphere";
        case BoundaryType::box: return "box";
    }
    return "none";
}
std::string_view name(Lifetime::Mode m) {
    return m == Lifetime::Mode::infinite ? "infinite" : m == Lifetime::Mode::fixed ? "fixed" : "random";
}
std::string_view name(IntervalMode m) {
    return m == IntervalMode::none ? "none" : m == IntervalMode::intermittent ? "intermittent" : "custom";
}

std::string number(float v) {
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
    return std::string(buffer, result.ptr);
}

std::string number(const FloatValue& v) {
    return v.is_random() ? number(v.min) + ".." + number(v.max) : number(v.value);
}

// What one emitter resource does, as JSON; the text line is made from it.
Json emitter_json(const EmitterDesc& d) {
    const Spawning& s = d.spawning;
    const Lifetime& l = d.instantiation.lifetime;
    const Collider& c = d.physics.collider;
    const Boundary& b = d.physics.boundary;
    Json j;
    j["spawn_mode"] = name(s.mode);
    if (s.mode == SpawnMode::flow) j["rate"] = s.rate;
    if (s.mode != SpawnMode::flow) j["count"] = s.count;
    if (s.mode == SpawnMode::burst) j["burst_period"] = s.burst_period;
    j["interval"] = name(s.interval.mode);
    j["max_particles"] = s.max_particles;
    j["lifetime"] = {{"mode", name(l.mode)}};
    if (l.mode == Lifetime::Mode::fixed) j["lifetime"]["value"] = l.value;
    if (l.mode == Lifetime::Mode::random) {
        j["lifetime"]["min"] = l.min;
        j["lifetime"]["max"] = l.max;
    }
    j["collider"] = {
        {"type", name(c.type)}, {"inter_collisions", c.inter_collisions}, {"collision_group", c.collision_group}};
    if (c.type == ColliderType::sphere) j["collider"]["radius"] = number(c.radius);
    j["boundary"] = {{"type", name(b.type)}, {"effect", name(b.effect)}};
    j["space"] = name(d.space.space);
    j["seed"] = d.seed;
    return j;
}

std::string emitter_line(const EmitterDesc& d) {
    const Spawning& s = d.spawning;
    std::string line;
    switch (s.mode) {
        case SpawnMode::flow: line = "flow " + number(s.rate) + "/s"; break;
        case SpawnMode::burst:
            line = "burst " + std::to_string(s.count) + " every " + number(s.burst_period) + " s";
            break;
        case SpawnMode::single: line = "single " + std::to_string(s.count) + " per cycle"; break;
    }
    if (s.interval.mode != IntervalMode::none) line += " (" + std::string(name(s.interval.mode)) + ")";
    line += ", max " + std::to_string(s.max_particles) + " particles";
    const Lifetime& l = d.instantiation.lifetime;
    if (l.mode == Lifetime::Mode::infinite)
        line += ", lifetime infinite";
    else if (l.mode == Lifetime::Mode::fixed)
        line += ", lifetime " + number(l.value) + " s";
    else
        line += ", lifetime " + number(l.min) + ".." + number(l.max) + " s";
    const Collider& c = d.physics.collider;
    line += ", collider " + std::string(name(c.type));
    if (c.type == ColliderType::sphere) line += " r " + number(c.radius) + " m";
    if (c.type != ColliderType::none && c.inter_collisions) line += " with inter-collisions";
    if (c.collision_group != 0) line += " (collision group " + std::to_string(c.collision_group) + ")";
    const Boundary& b = d.physics.boundary;
    line += ", boundary " + std::string(name(b.type));
    if (b.type != BoundaryType::none) line += " " + std::string(name(b.effect));
    line += ", " + std::string(name(d.space.space)) + " space";
    return line;
}

Json world_json(const SceneWorld& w) {
    Json j;
    j["update_mode"] = to_string(w.update_mode);
    j["fixed_dt"] = w.fixed_dt;
    j["max_substeps"] = w.max_substeps;
    j["solver"] = to_string(w.solver);
    j["collision_iterations"] = w.collision_iterations;
    j["collision_substeps"] = w.collision_substeps;
    j["collision_scheme"] = to_string(w.collision_scheme);
    j["bounds_method"] = to_string(w.bounds_method);
    j["threads"] = w.threads ? Json(*w.threads) : Json(nullptr);
    return j;
}

std::string world_line(const SceneWorld& w) {
    std::string line = "world: " + std::string(to_string(w.update_mode)) + ", fixed dt " + number(w.fixed_dt) +
                       " s, at most " + std::to_string(w.max_substeps) + " substeps, solver " +
                       std::string(to_string(w.solver)) + " (" + std::to_string(w.collision_iterations) +
                       " iterations x " + std::to_string(w.collision_substeps) + " substeps, " +
                       std::string(to_string(w.collision_scheme)) + "), bounds " +
                       std::string(to_string(w.bounds_method)) + ", threads ";
    line += w.threads ? (*w.threads == 0 ? "one per core" : std::to_string(*w.threads)) : "the host's";
    return line;
}

void print_diagnostics(const std::vector<io::Diagnostic>& diagnostics) {
    for (const io::Diagnostic& d : diagnostics) std::cerr << "mote info: " << d.message() << "\n";
}

// A look's resource: where it came from and its content hash; what it draws
// as a look file writes it (the writer knows the enumerators' names).
Json look_json(const render::RenderDesc& look, const std::string& path) {
    const Json fields = Json::parse(io::write_look_json(look));
    Json j;
    j["source"] = path.empty() ? std::string("inline") : path;
    j["hash"] = io::to_hex(io::content_hash(look));
    j["visible"] = fields["visible"];
    j["shape"] = fields["shape"];
    j["blending"] = fields["blending"];
    return j;
}

// "look quad, additive, from looks/spark.look.json, hash 0123456789abcdef".
std::string look_line(const Json& look) {
    const std::string source = look["source"].get<std::string>();
    return "look " + look["shape"].get<std::string>() + ", " + look["blending"].get<std::string>() +
           (look["visible"].get<bool>() ? "" : ", hidden") + (source == "inline" ? ", inline" : ", from " + source) +
           ", hash " + look["hash"].get<std::string>();
}

// The instance's sub-emitter links, only when it has some (older outputs stay as they were).
void add_sub_emitters(Json& j, const SceneEmitter& e) {
    if (e.sub_emitters.empty()) return;
    Json list = Json::array();
    for (const SceneSubEmitter& l : e.sub_emitters) {
        const SubEmitterDesc& s = l.settings;
        list.push_back({{"emitter", l.emitter},
                        {"trigger", std::string(to_string(s.trigger))},
                        {"count_min", s.count_min},
                        {"count_max", s.count_max},
                        {"probability", s.probability},
                        {"inherit_velocity", s.inherit_velocity},
                        {"max_per_parent", s.max_per_parent}});
    }
    j["sub_emitters"] = std::move(list);
}

// "    on death: 150..220 of sparks, probability 1".
std::string sub_emitter_line(const SceneSubEmitter& l) {
    const SubEmitterDesc& s = l.settings;
    std::string count = std::to_string(s.count_min);
    if (s.count_max != s.count_min) count += ".." + std::to_string(s.count_max);
    std::string line = "    on " + std::string(to_string(s.trigger)) + ": " + count + " of " + l.emitter +
                       ", probability " + number(s.probability);
    if (s.max_per_parent > 0) line += ", at most " + std::to_string(s.max_per_parent) + " per parent";
    return line;
}

// The scene's instances, with what a snapshot adds about each.
Json scene_emitters(const SceneDesc& scene, const io::SceneFile* render, const WorldState* state) {
    Json list = Json::array();
    for (std::size_t k = 0; k < scene.emitters.size(); ++k) {
        const SceneEmitter& e = scene.emitters[k];
        Json j;
        j["name"] = e.name;
        j["source"] = e.emitter_path.empty() ? std::string("inline") : e.emitter_path;
        if (e.emitter != nullptr) {
            j.update(emitter_json(*e.emitter));
            j["hash"] = io::to_hex(io::content_hash(*e.emitter));
        }
        add_sub_emitters(j, e);
        if (render != nullptr && k < render->looks.size()) {
            const auto& look = render->looks[k];
            j["has_look"] = look != nullptr;
            j["look"] = look != nullptr ? look_json(*look, io::look_path_of(*render, k)) : Json(nullptr);
        }
        if (state != nullptr && k < state->emitters.size()) {
            j["state"] = to_string(state->emitters[k].state);
            j["alive"] = state->emitters[k].particles.x.size();
        }
        list.push_back(std::move(j));
    }
    return list;
}

std::string motion_name(ParentMotion::Type type) {
    switch (type) {
        case ParentMotion::Type::none: return "none";
        case ParentMotion::Type::circle: return "circle";
        case ParentMotion::Type::line: return "line";
    }
    return "none";
}

// The scene's world colliders, one object each.
Json scene_colliders(const SceneDesc& scene) {
    Json list = Json::array();
    for (const SceneCollider& c : scene.colliders) {
        Json j;
        j["name"] = c.name;
        j["shape"] = std::string(to_string(c.collider.shape));
        j["kinematic"] = c.collider.kinematic;
        j["layer"] = c.collider.layer;
        j["motion"] = motion_name(c.motion.type);
        if (const auto& h = c.collider.heightfield; h != nullptr && c.collider.shape == ColliderShape::heightfield) {
            j["columns"] = h->columns();
            j["rows"] = h->rows();
            j["cell_size"] = Json::array({h->cell_x(), h->cell_z()});
        }
        if (const auto& m = c.collider.mesh; m != nullptr && c.collider.shape == ColliderShape::mesh) {
            j["mesh"] = c.mesh_path;
            j["triangles"] = m->triangle_count();
            j["hash"] = io::to_hex(io::content_hash(*m));
        }
        list.push_back(std::move(j));
    }
    return list;
}

// The scene's kill and trigger volumes, one object each.
Json scene_volumes(const SceneDesc& scene) {
    Json list = Json::array();
    for (const SceneVolume& v : scene.volumes) {
        Json j;
        j["name"] = v.name;
        j["kind"] = std::string(to_string(v.volume.kind));
        j["shape"] = std::string(to_string(v.volume.shape));
        j["layer"] = v.volume.layer;
        list.push_back(std::move(j));
    }
    return list;
}

// "goal: trigger box, layer 0".
std::string volume_line(const SceneVolume& v) {
    return "  " + (v.name.empty() ? std::string("(unnamed)") : v.name) + ": " + std::string(to_string(v.volume.kind)) +
           " " + std::string(to_string(v.volume.shape)) + ", layer " + std::to_string(v.volume.layer);
}

// What a heightfield or mesh holds: " 65 x 65 samples" or " 4 triangles (meshes/roof.obj)".
std::string geometry_summary(const SceneCollider& c) {
    if (const auto& h = c.collider.heightfield; h != nullptr && c.collider.shape == ColliderShape::heightfield) {
        return " " + std::to_string(h->columns()) + " x " + std::to_string(h->rows()) + " samples";
    }
    if (const auto& m = c.collider.mesh; m != nullptr && c.collider.shape == ColliderShape::mesh) {
        return " " + std::to_string(m->triangle_count()) + " triangles" +
               (c.mesh_path.empty() ? std::string() : " (" + c.mesh_path + ")") + " hash " +
               io::to_hex(io::content_hash(*m));
    }
    return "";
}

// "floor: plane, static, layer 0"; "paddle: box, kinematic, layer 0, moving on a line";
// "hill: heightfield 65 x 65 samples, static, layer 0".
std::string collider_line(const SceneCollider& c) {
    const std::string moving = c.motion.type == ParentMotion::Type::circle ? ", moving on a circle"
                               : c.motion.type == ParentMotion::Type::line ? ", moving on a line"
                                                                           : "";
    return "  " + (c.name.empty() ? std::string("(unnamed)") : c.name) + ": " +
           std::string(to_string(c.collider.shape)) + geometry_summary(c) +
           (c.collider.kinematic ? ", kinematic" : ", static") + ", layer " + std::to_string(c.collider.layer) + moving;
}

void print_text(const Json& info, const std::vector<std::string>& lines) {
    std::cout << info["file"].get<std::string>() << ": " << info["kind"].get<std::string>() << ", "
              << (info["encoding"] == "json" ? "JSON" : "binary") << ", version "
              << (info["version"].is_null() ? std::string("?") : std::to_string(info["version"].get<std::uint32_t>()))
              << ", " << info["bytes"].get<std::uintmax_t>() << " bytes"
              << (info["generator"].is_null() ? std::string() : ", written by " + info["generator"].get<std::string>())
              << "\n";
    for (const std::string& line : lines) std::cout << line << "\n";
}

int info(const InfoOptions& o) {
    std::string error;
    const std::optional<FileHeader> header = sniff_file(o.file, error);
    if (!header) {
        std::cerr << "mote info: " << o.file << ": " << error << "\n";
        return 1;
    }
    Json j;
    j["file"] = o.file;
    j["kind"] = to_string(header->kind);
    j["encoding"] = header->binary ? "binary" : "json";
    j["version"] = header->version ? Json(*header->version) : Json(nullptr);
    j["bytes"] = header->bytes;
    j["generator"] = nullptr;  // the file's, once read (version 5)
    std::vector<std::string> lines;
    auto set_generator = [&](const std::string& generator) {
        if (!generator.empty()) j["generator"] = generator;
    };

    auto list_emitters = [&](const Json& emitters, const SceneDesc& scene, const WorldState* state) {
        lines.push_back(std::to_string(scene.emitters.size()) +
                        (scene.emitters.size() == 1 ? " emitter:" : " emitters:"));
        for (std::size_t k = 0; k < scene.emitters.size(); ++k) {
            const SceneEmitter& e = scene.emitters[k];
            std::string line = "  " + (e.name.empty() ? std::string("(unnamed)") : e.name) + ": ";
            if (e.emitter != nullptr) line += emitter_line(*e.emitter);
            line += e.emitter_path.empty() ? ", inline" : ", from " + e.emitter_path;
            if (emitters[k].contains("hash")) line += ", hash " + emitters[k]["hash"].get<std::string>();
            if (emitters[k].contains("look") && !emitters[k]["look"].is_null())
                line += "; " + look_line(emitters[k]["look"]);
            if (state != nullptr && k < state->emitters.size()) {
                line += "; " + std::to_string(emitters[k]["alive"].get<std::size_t>()) + " particles alive, " +
                        emitters[k]["state"].get<std::string>();
            }
            lines.push_back(line);
            for (const SceneSubEmitter& l : e.sub_emitters) lines.push_back(sub_emitter_line(l));
        }
        if (!scene.colliders.empty()) {
            lines.push_back(std::to_string(scene.colliders.size()) +
                            (scene.colliders.size() == 1 ? " collider:" : " colliders:"));
            for (const SceneCollider& c : scene.colliders) lines.push_back(collider_line(c));
        }
        if (scene.volumes.empty()) return;
        lines.push_back(std::to_string(scene.volumes.size()) + (scene.volumes.size() == 1 ? " volume:" : " volumes:"));
        for (const SceneVolume& v : scene.volumes) lines.push_back(volume_line(v));
    };

    switch (header->kind) {
        case FileKind::emitter: {
            const io::Loaded<io::EmitterFile> loaded = io::load_emitter_file(o.file);
            print_diagnostics(loaded.diagnostics);
            if (!loaded.ok()) return 1;
            set_generator(loaded.generator);
            const EmitterDesc& d = *loaded.value->emitter;
            j["emitter"] = emitter_json(d);
            j["emitter"]["hash"] = io::to_hex(io::content_hash(d));
            j["emitter"]["has_look"] = loaded.value->render != nullptr;
            lines.push_back("emitter: " + emitter_line(d) + ", hash " + j["emitter"]["hash"].get<std::string>());
            if (const auto& look = loaded.value->render) {
                j["look"] = look_json(*look, loaded.value->look_path);
                lines.push_back(look_line(j["look"]));
            } else {
                j["look"] = nullptr;
                lines.push_back("look: none (the default)");
            }
            break;
        }
        case FileKind::look: {
            const io::Loaded<render::RenderDesc> loaded = io::load_look(o.file);
            print_diagnostics(loaded.diagnostics);
            if (!loaded.ok()) return 1;
            set_generator(loaded.generator);
            j["look"] = look_json(*loaded.value, {});
            j["look"].erase("source");
            lines.push_back("look: " + j["look"]["shape"].get<std::string>() + ", " +
                            j["look"]["blending"].get<std::string>() +
                            (j["look"]["visible"].get<bool>() ? "" : ", hidden") + ", hash " +
                            j["look"]["hash"].get<std::string>());
            break;
        }
        case FileKind::scene: {
            io::ResourceCache cache;
            const io::Loaded<io::SceneFile> loaded = io::load_scene_file(o.file, cache);
            print_diagnostics(loaded.diagnostics);
            if (!loaded.ok()) return 1;
            const io::SceneFile& file = *loaded.value;
            set_generator(loaded.generator);
            j["world"] = world_json(file.scene.world);
            j["has_view"] = file.has_view;
            j["emitters"] = scene_emitters(file.scene, &file, nullptr);
            j["colliders"] = scene_colliders(file.scene);
            j["volumes"] = scene_volumes(file.scene);
            lines.push_back(world_line(file.scene.world));
            lines.push_back(std::string("view: ") + (file.has_view ? "given" : "none (the default camera)"));
            list_emitters(j["emitters"], file.scene, nullptr);
            break;
        }
        case FileKind::snapshot: {
            const io::Loaded<io::Snapshot> loaded = io::load_snapshot(o.file);
            print_diagnostics(loaded.diagnostics);
            if (!loaded.ok()) return 1;
            const io::Snapshot& s = *loaded.value;
            set_generator(loaded.generator);
            std::size_t alive = 0;
            for (const EmitterState& e : s.state.emitters) alive += e.particles.x.size();
            j["time"] = s.time;
            j["particles"] = alive;
            j["world"] = world_json(s.scene.world);
            j["emitters"] = scene_emitters(s.scene, nullptr, &s.state);
            j["colliders"] = scene_colliders(s.scene);
            j["volumes"] = scene_volumes(s.scene);
            lines.push_back("time " + number(static_cast<float>(s.time)) + " s, " + std::to_string(alive) +
                            " particles alive");
            lines.push_back(world_line(s.scene.world));
            list_emitters(j["emitters"], s.scene, &s.state);
            break;
        }
    }
    if (o.json) {
        std::cout << j.dump(2) << "\n";
    } else {
        print_text(j, lines);
    }
    return 0;
}

}  // namespace

void add_info_command(CLI::App& app, int& exit_code) {
    auto o = std::make_shared<InfoOptions>();
    CLI::App* cmd =
        app.add_subcommand("info", "Say what an emitter, scene, snapshot or look file holds, in a few lines");
    cmd->add_option("file", o->file, "*.emitter.json/.bin, *.scene.json/.bin, *.snapshot.bin or *.look.json/.bin")
        ->required();
    cmd->add_flag("--json", o->json, "Print it as JSON");
    cmd->callback([o, &exit_code] { exit_code = info(*o); });
}

}  // namespace mote::cli
