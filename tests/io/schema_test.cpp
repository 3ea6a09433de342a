// The JSON Schemas (schema/) and the format document (docs/file-format.md)
// describe exactly the fields the writers write: no field missing, none left
// over. (tests/schema/check_schemas.py checks the samples against the schemas, and
// the schemas' ranges against `mote validate`.)

#include <fstream>
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "mote/io/emitter_file.hpp"
#include "mote/io/look_file.hpp"
#include "mote/io/scene_file.hpp"

#include "samples.hpp"
#include "temp_folder.hpp"

namespace mote::io {
namespace {

using nlohmann::json;
const std::filesystem::path kRoot = MOTE_SOURCE_DIR;

bool same(const json& a, const json& b);

json load(const std::string& name) { return json::parse(testing::read_text(kRoot / "schema" / name)); }

class Schemas {
public:
    Schemas()
        : files_{{"mote.emitter.schema.json", load("mote.emitter.schema.json")},
                 {"mote.scene.schema.json", load("mote.scene.schema.json")},
                 {"mote.look.schema.json", load("mote.look.schema.json")}} {}

    // Walks `instance` with the schema `node` of file `file`, recording
    // every problem as "path: ..." in `problems`.
    void check(const json& instance, const json& node, const std::string& file, const std::string& path,
               std::vector<std::string>& problems) const {
        if (defaults_ && node.contains("default") && !same(node["default"], instance)) {
            problems.push_back(path + ": the schema's default " + node["default"].dump() + " is not the writer's " +
                               instance.dump());
        }
        auto [schema, in] = resolve(node, file);
        if (schema->contains("oneOf") || schema->contains("anyOf")) {
            const json& options = schema->contains("oneOf") ? (*schema)["oneOf"] : (*schema)["anyOf"];
            for (const json& option : options) {
                auto [o, o_file] = resolve(option, in);
                if (matches(instance, *o)) return check(instance, option, in, path, problems);
            }
            problems.push_back(path + ": no alternative of the schema fits " + instance.dump());
            return;
        }
        if (!instance.is_object()) {
            if (instance.is_array() && schema->contains("items") && (*schema)["items"].is_object()) {
                for (std::size_t k = 0; k < instance.size(); ++k) {
                    check(instance[k], (*schema)["items"], in, path + "[" + std::to_string(k) + "]", problems);
                }
            }
            return;
        }
        if (!schema->contains("properties")) {
            problems.push_back(path + ": the schema has no properties for this object");
            return;
        }
        const json& properties = (*schema)["properties"];
        if (schema->value("additionalProperties", true) != false) {
            problems.push_back(path + ": the schema must refuse unknown fields (additionalProperties: false)");
        }
        for (const auto& [key, value] : instance.items()) {
            const std::string child = path.empty() ? key : path + "." + key;
            if (!properties.contains(key))
                problems.push_back(child + ": written but not in the schema");
            else
                check(value, properties[key], in, child, problems);
        }
        for (const auto& [key, value] : properties.items()) {
            if (!instance.contains(key) && !key.starts_with("$"))
                problems.push_back((path.empty() ? key : path + "." + key) + ": in the schema, never written");
        }
    }

    const json& root(const std::string& file) const { return files_.at(file); }
    /// Also compare every "default" with the instance (which must be a default desc).
    void check_defaults(bool on) { defaults_ = on; }

private:
    std::pair<const json*, std::string> resolve(const json& node, std::string file) const {
        const json* at = &node;
        while (at->contains("$ref")) {
            const std::string ref = (*at)["$ref"];
            const auto hash = ref.find('#');
            if (hash > 0) file = ref.substr(0, hash);
            at = &files_.at(file).at(json::json_pointer(ref.substr(hash + 1)));
        }
        return {at, file};
    }

    static bool matches(const json& instance, const json& schema) {
        const std::string type = schema.value("type", "");
        if (type == "number") return instance.is_number();
        if (type == "integer") return instance.is_number_integer();
        if (type == "string") return instance.is_string();
        if (type == "null") return instance.is_null();
        if (type == "boolean") return instance.is_boolean();
        if (type == "array") return instance.is_array();
        if (type == "object") {
            if (!instance.is_object()) return false;
            for (const auto& key : schema.value("required", json::array())) {
                if (!instance.contains(key.get<std::string>())) return false;
            }
            return true;
        }
        return false;
    }

    std::map<std::string, json> files_;
    bool defaults_ = false;
};

// Equal as a file means it: numbers compared as the floats they become.
bool same(const json& a, const json& b) {
    if (a.is_number() && b.is_number()) return a.get<float>() == b.get<float>();
    if (a.is_array() && b.is_array()) {
        if (a.size() != b.size()) return false;
        for (std::size_t k = 0; k < a.size(); ++k) {
            if (!same(a[k], b[k])) return false;
        }
        return true;
    }
    if (a.is_object() && b.is_object()) {
        if (a.size() != b.size()) return false;
        for (const auto& [key, value] : a.items()) {
            if (!b.contains(key) || !same(value, b[key])) return false;
        }
        return true;
    }
    return a == b;
}

std::vector<std::string> leaf_paths(const json& j, const std::string& path) {
    std::vector<std::string> out;
    if (j.is_object()) {
        for (const auto& [key, value] : j.items()) {
            for (std::string& p : leaf_paths(value, path.empty() ? key : path + "." + key)) out.push_back(std::move(p));
        }
    } else {
        out.push_back(path);
    }
    return out;
}

// A look whose curves and gradient have keys, so that their items are checked too.
std::shared_ptr<render::RenderDesc> look_with_keys() {
    auto look = std::make_shared<render::RenderDesc>();
    look->size.over_lifetime.keys = {{0.0f, 1.0f}, {1.0f, 0.5f}};
    look->color.gradient.keys = {{0.0f, vec3{1.0f}}, {1.0f, vec3{0.5f, 0.2f, 0.1f}}};
    look->color.curve.keys = {{0.5f, 2.0f}};
    look->opacity.curve.keys = {{0.0f, 1.0f}, {1.0f, 0.0f}};
    return look;
}

EmitterFile with_look(const EmitterDesc& desc, std::shared_ptr<render::RenderDesc> look) {
    return {std::make_shared<EmitterDesc>(desc), std::move(look)};
}

SceneDesc scene_with_every_kind_of_field() {
    SceneDesc scene = testing::sample_scene();
    scene.emitters[2].emitter->physics.collider.mass = FloatValue::random(1.0f, 2.0f);
    SceneCollider roof;  // a mesh collider: written as its file's path
    roof.collider.shape = ColliderShape::mesh;
    roof.mesh_path = "meshes/roof.obj";
    scene.colliders.push_back(roof);
    return scene;
}

TEST(Schema, DescribesEveryFieldTheEmitterWriterWrites) {
    const Schemas schemas;
    std::vector<std::string> problems;
    for (const EmitterDesc& desc : {EmitterDesc{}, testing::sample_fountain(), testing::sample_sparks()}) {
        const json written = json::parse(write_emitter_json(with_look(desc, look_with_keys())));
        schemas.check(written, schemas.root("mote.emitter.schema.json"), "mote.emitter.schema.json", "", problems);
    }
    std::set<std::string> unique(problems.begin(), problems.end());
    for (const std::string& p : unique) ADD_FAILURE() << p;
}

TEST(Schema, DescribesEveryFieldTheLookWriterWrites) {
    const Schemas schemas;
    std::vector<std::string> problems;
    const json written = json::parse(write_look_json(*look_with_keys()));
    schemas.check(written, schemas.root("mote.look.schema.json"), "mote.look.schema.json", "", problems);
    // A "render" naming a look file is the other alternative of the emitter schema's.
    EmitterFile named = with_look(EmitterDesc{}, look_with_keys());
    named.look_path = "looks/spark.look.json";
    schemas.check(json::parse(write_emitter_json(named)), schemas.root("mote.emitter.schema.json"),
                  "mote.emitter.schema.json", "", problems);
    std::set<std::string> unique(problems.begin(), problems.end());
    for (const std::string& p : unique) ADD_FAILURE() << p;
}

TEST(Schema, DescribesEveryFieldTheSceneWriterWrites) {
    const Schemas schemas;
    std::vector<std::string> problems;
    SceneFile file{scene_with_every_kind_of_field(), {}, true, {}};
    file.looks.assign(file.scene.emitters.size(), look_with_keys());
    const json written = json::parse(write_scene_json(file));
    schemas.check(written, schemas.root("mote.scene.schema.json"), "mote.scene.schema.json", "", problems);
    std::set<std::string> unique(problems.begin(), problems.end());
    for (const std::string& p : unique) ADD_FAILURE() << p;
}

// The defaults of the core's structs, as the writers write them, and as the
// schema and the document state them: a default changed in C++ shows here.
json default_instance() {
    SceneDesc scene;
    scene.emitters.push_back({});
    return json::parse(write_scene_json(scene))["emitters"][0];
}

TEST(Schema, StatesTheDefaultsOfTheCode) {
    Schemas schemas;
    schemas.check_defaults(true);
    std::vector<std::string> problems;
    schemas.check(json::parse(write_emitter_json(with_look({}, std::make_shared<render::RenderDesc>()))),
                  schemas.root("mote.emitter.schema.json"), "mote.emitter.schema.json", "", problems);
    schemas.check(json::parse(write_scene_json(SceneFile{{}, {}, true, {}})), schemas.root("mote.scene.schema.json"),
                  "mote.scene.schema.json", "", problems);
    SceneFile one{{}, {}, true, {std::make_shared<render::RenderDesc>()}};
    one.scene.emitters.push_back({"", {}, {}, {}, std::make_shared<EmitterDesc>(), ""});
    one.scene.colliders.push_back({});
    schemas.check(json::parse(write_scene_json(one)), schemas.root("mote.scene.schema.json"), "mote.scene.schema.json",
                  "", problems);
    for (const std::string& p : problems) {
        // The lists' defaults are empty, these are not.
        if (p.rfind("emitters:", 0) != 0 && p.rfind("colliders:", 0) != 0) ADD_FAILURE() << p;
    }
}

TEST(Schema, TheFormatDocumentStatesTheDefaultsOfTheCode) {
    const std::string doc = testing::read_text(kRoot / "docs/file-format.md");
    const json emitter = json::parse(write_emitter_json(with_look({}, std::make_shared<render::RenderDesc>())));
    const json world = json::parse(write_scene_json(SceneDesc{}))["world"];
    const json view = json::parse(write_scene_json(SceneFile{{}, {}, true, {}}))["view"];
    const json instance = default_instance();
    int rows = 0;
    std::size_t at = 0;
    while ((at = doc.find("\n| `", at)) != std::string::npos) {
        at += 4;
        const std::size_t path_end = doc.find('`', at);
        const std::string path = doc.substr(at, path_end - at);
        const std::size_t type_end = doc.find(" | ", path_end + 4);
        const std::size_t default_start = type_end + 3;
        if (doc.compare(default_start, 1, "`") != 0) continue;  // (required), or not a field table
        const std::size_t default_end = doc.find("` |", default_start + 1);
        const std::string stated = doc.substr(default_start + 1, default_end - default_start - 1);
        const json* base = &emitter;
        std::string rest = path;
        if (path.rfind("world.", 0) == 0)
            base = &world, rest = path.substr(6);
        else if (path.rfind("view.", 0) == 0)
            base = &view, rest = path.substr(5);
        else if (path.rfind("emitters[].", 0) == 0)
            base = &instance, rest = path.substr(11);
        json::json_pointer pointer("/" + rest);
        for (std::size_t dot; (dot = rest.find('.')) != std::string::npos;) rest[dot] = '/';
        pointer = json::json_pointer("/" + rest);
        if (!base->contains(pointer)) continue;  // not a field path (another table)
        EXPECT_TRUE(same(json::parse(stated), base->at(pointer)))
            << path << ": the document says " << stated << ", the code " << base->at(pointer).dump();
        ++rows;
    }
    EXPECT_GE(rows, 130);
}

TEST(Schema, TheFormatDocumentNamesEveryField) {
    const std::string doc = testing::read_text(kRoot / "docs/file-format.md");
    std::set<std::string> paths;
    for (const std::string& p :
         leaf_paths(json::parse(write_emitter_json(with_look(testing::sample_fountain(), look_with_keys()))), "")) {
        paths.insert(p);
    }
    const json scene = json::parse(write_scene_json(SceneFile{{}, {}, true, {}}));
    for (const std::string& p : leaf_paths(scene["world"], "world")) paths.insert(p);
    for (const std::string& p : leaf_paths(scene["view"], "view")) paths.insert(p);
    SceneDesc one;
    one.emitters.push_back({"x", {}, {}, {}, std::make_shared<EmitterDesc>(), "x.json"});
    const json instance = json::parse(write_scene_json(one))["emitters"][0];
    for (const std::string& p : leaf_paths(instance, "emitters[]")) paths.insert(p);
    for (const std::string& p : paths) {
        // FloatValues appear as the field itself: `physics.collider.mass`.
        std::string field = p;
        for (const char* suffix : {".value", ".min", ".max"}) {
            if (field.ends_with(suffix) && field.find("collider") != std::string::npos)
                field.erase(field.size() - std::string(suffix).size());
            if (field.ends_with(suffix) && field.find("per_axis") != std::string::npos)
                field.erase(field.size() - std::string(suffix).size());
            // Version 7's values: the initial speed, rotation and size.
            for (const char* value :
                 {"velocity.speed.", "rotation.angle.", "rotation.angular_velocity.", "size.value."}) {
                if (field.ends_with(suffix) && field.find(value) != std::string::npos) {
                    field.erase(field.size() - std::string(suffix).size());
                }
            }
        }
        // Curves and gradients too: `render.opacity.curve`, not its keys.
        if (field.ends_with(".keys")) field.erase(field.size() - 5);
        EXPECT_NE(doc.find("`" + field + "`"), std::string::npos) << field << " is not documented";
    }
}

}  // namespace
}  // namespace mote::io
