#pragma once
// Writes described structs (fields.hpp) as JSON objects, every field, in
// declaration order: a saved file is complete and diffs line by line.

#include <optional>
#include <string>
#include <vector>

#include "mote/io/angles.hpp"

#include "enum_names.hpp"
#include "fields.hpp"
#include "json_value.hpp"

namespace mote::io::detail {

class JsonWriter {
public:
    explicit JsonWriter(Json& object) : object_(object) {}

    template <typename T>
    void field(std::string_view name, const T& value) {
        object_[std::string(name)] = to_json(value);
    }
    void angle(std::string_view name, float radians) { object_[std::string(name)] = degrees_from_radians(radians); }
    /// A fixed-or-random value of angles, written as a FloatValue of degrees.
    void angle(std::string_view name, const FloatValue& radians) {
        FloatValue degrees = radians;
        degrees.value = degrees_from_radians(radians.value);
        degrees.min = degrees_from_radians(radians.min);
        degrees.max = degrees_from_radians(radians.max);
        field(name, degrees);
    }
    static bool since(std::uint32_t) { return true; }

    static Json to_json(bool v) { return v; }
    static Json to_json(float v) { return v; }
    static Json to_json(std::uint32_t v) { return v; }
    static Json to_json(std::uint64_t v) { return v; }
    static Json to_json(const std::optional<std::uint32_t>& v) { return v ? Json(*v) : Json(nullptr); }
    static Json to_json(const std::string& v) { return v; }
    static Json to_json(vec3 v) { return Json::array({v.x, v.y, v.z}); }
    static Json to_json(vec4 v) { return Json::array({v.x, v.y, v.z, v.w}); }
    static Json to_json(quat q) { return to_json(euler_degrees_from_quat(q)); }
    static Json to_json(const FloatValue& v) {
        Json j = Json::object();
        if (v.is_random()) {
            j["min"] = v.min;
            j["max"] = v.max;
        } else {
            j["value"] = v.value;
        }
        return j;
    }
    static Json to_json(const std::vector<float>& values) {
        Json j = Json::array();
        for (float v : values) j.push_back(v);
        return j;
    }
    template <NamedEnum E>
    static Json to_json(E value) {
        return std::string(enum_name(value));
    }
    template <typename T>
    requires Described<T>
    static Json to_json(const T& value) {
        Json j = Json::object();
        JsonWriter writer(j);
        describe(writer, value);
        return j;
    }

    template <typename T>
    requires Described<T>
    static Json to_json(const std::vector<T>& values) {
        Json j = Json::array();
        for (const T& v : values) j.push_back(to_json(v));
        return j;
    }

private:
    Json& object_;
};

/// Pretty JSON text: two-space indents, short arrays of numbers on one line.
std::string to_text(const Json& root);

}  // namespace mote::io::detail
