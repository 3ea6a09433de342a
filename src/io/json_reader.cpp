#include "json_reader.hpp"

#include <algorithm>
#include <limits>

namespace mote::io::detail {
namespace {

bool under(std::string_view path, std::string_view prefix) {
    if (!path.starts_with(prefix)) return false;
    return path.size() == prefix.size() || path[prefix.size()] == '.' || path[prefix.size()] == '[';
}

constexpr std::size_t kShownKey = 60;  // bytes of an unknown key shown in a message

}  // namespace

std::string member_path(const std::string& parent, std::string_view key) {
    return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

std::string element_path(const std::string& parent, std::size_t index) {
    return parent + "[" + std::to_string(index) + "]";
}

std::string describe_value(const Json& value) {
    // nlohmann reads "-0" as the signed integer 0 (and "0" as unsigned):
    // show what the file says rather than a 0 that looks right.
    if (value.is_number_integer() && !value.is_number_unsigned() && value.get<std::int64_t>() == 0) return "-0";
    std::string text = value.dump(-1, ' ', false, Json::error_handler_t::replace);
    if (text.size() > 60) text = text.substr(0, 57) + "...";
    return text;
}

const Json* JsonReader::member(std::string_view name) {
    frame_->known.push_back(name);
    const auto& members = frame_->node->get_ref<const Json::object_t&>();
    for (const auto& [key, value] : members) {
        if (key == name) return &value;  // the first; a duplicate is reported by the document
    }
    return nullptr;
}

void JsonReader::report_unknown(const Frame& frame) {
    for (const auto& [key, value] : frame.node->get_ref<const Json::object_t&>()) {
        if (std::find(frame.known.begin(), frame.known.end(), key) != frame.known.end()) continue;
        // Quoted when the key could be read as a path, so that neither its
        // position nor its name is mistaken for a field's nested there.
        const std::string path = member_key_path(frame.path, key, kShownKey);
        const Severity severity = options_.strict ? Severity::error : Severity::warning;
        sink_.add(severity, doc_.key_position(member_key_path(frame.path, key)), path,
                  options_.strict ? "unknown field" : "unknown field, ignored", describe_value(value));
    }
}

void JsonReader::report_unknown_members(const Json& node, const std::string& path,
                                        std::initializer_list<std::string_view> known) {
    if (!node.is_object()) return;
    Frame frame{&node, path, {}};
    for (std::string_view name : known) frame.known.push_back(name);
    report_unknown(frame);
}

void JsonReader::type_error(const Json& node, const std::string& path, std::string rule) {
    failed_.push_back(path);
    sink_.error(doc_.value_position(path), path, std::move(rule), describe_value(node));
}

void JsonReader::error_at(const std::string& path, std::string rule, std::string value) {
    failed_.push_back(path);
    sink_.error(doc_.value_position(path), path, std::move(rule), std::move(value));
}

void JsonReader::report(const std::vector<Problem>& problems) {
    for (const Problem& p : problems) {
        const bool repeats = std::any_of(failed_.begin(), failed_.end(), [&](const std::string& failed) {
            return under(p.path, failed) || under(failed, p.path);
        });
        if (!repeats) sink_.error(doc_.value_position(p.path), p.path, p.rule, p.value);
    }
}

bool JsonReader::read(const Json& node, const std::string& path, bool& out) {
    if (!node.is_boolean()) {
        type_error(node, path, "must be true or false");
        return false;
    }
    out = node.get<bool>();
    return true;
}

bool JsonReader::read(const Json& node, const std::string& path, float& out) {
    // Numbers are parsed as floats: nlohmann refuses those a float cannot hold.
    if (node.is_number_float())
        out = node.get<float>();
    else if (node.is_number_unsigned())
        out = static_cast<float>(node.get<std::uint64_t>());
    else if (node.is_number_integer())
        out = static_cast<float>(node.get<std::int64_t>());
    else {
        type_error(node, path, "must be a number");
        return false;
    }
    return true;
}

bool JsonReader::read(const Json& node, const std::string& path, std::uint32_t& out) {
    constexpr auto max = std::numeric_limits<std::uint32_t>::max();
    if (!node.is_number_unsigned() || node.get<std::uint64_t>() > max) {
        type_error(node, path, "must be a whole number in [0, " + std::to_string(max) + "]");
        return false;
    }
    out = static_cast<std::uint32_t>(node.get<std::uint64_t>());
    return true;
}

bool JsonReader::read(const Json& node, const std::string& path, std::uint64_t& out) {
    if (!node.is_number_unsigned()) {
        type_error(node, path,
                   "must be a whole number in [0, " + std::to_string(std::numeric_limits<std::uint64_t>::max()) + "]");
        return false;
    }
    out = node.get<std::uint64_t>();
    return true;
}

bool JsonReader::read(const Json& node, const std::string& path, std::optional<std::uint32_t>& out) {
    if (node.is_null()) {
        out.reset();
        return true;
    }
    std::uint32_t value = 0;
    if (!node.is_number_unsigned() || node.get<std::uint64_t>() > std::numeric_limits<std::uint32_t>::max()) {
        type_error(node, path, "must be null or a whole number in [0, 4294967295]");
        return false;
    }
    value = static_cast<std::uint32_t>(node.get<std::uint64_t>());
    out = value;
    return true;
}

bool JsonReader::read(const Json& node, const std::string& path, std::string& out) {
    if (!node.is_string()) {
        type_error(node, path, "must be a string");
        return false;
    }
    const auto& text = node.get_ref<const std::string&>();
    if (text.size() > kMaxStringBytes) {
        error_at(path, "must be at most " + std::to_string(kMaxStringBytes) + " bytes long",
                 std::to_string(text.size()) + " bytes");
        return false;
    }
    out = text;
    return true;
}

bool JsonReader::read(const Json& node, const std::string& path, vec3& out) {
    if (!node.is_array() || node.size() != 3) {
        type_error(node, path, "must be an array of 3 numbers");
        return false;
    }
    vec3 v = out;
    bool ok = true;
    for (std::size_t k = 0; k < 3; ++k) ok = read(node[k], element_path(path, k), v[static_cast<int>(k)]) && ok;
    if (ok) out = v;
    return ok;
}

bool JsonReader::read(const Json& node, const std::string& path, vec4& out) {
    if (!node.is_array() || node.size() != 4) {
        type_error(node, path, "must be an array of 4 numbers");
        return false;
    }
    vec4 v = out;
    bool ok = true;
    for (std::size_t k = 0; k < 4; ++k) ok = read(node[k], element_path(path, k), v[static_cast<int>(k)]) && ok;
    if (ok) out = v;
    return ok;
}

bool JsonReader::read(const Json& node, const std::string& path, quat& out) {
    if (!node.is_array() || node.size() != 3) {
        type_error(node, path, "must be an array of 3 angles in degrees (x, y, z)");
        return false;
    }
    vec3 degrees{0.0f};
    if (!read(node, path, degrees)) return false;
    out = quat_from_euler_degrees(degrees);
    return true;
}

bool JsonReader::read(const Json& node, const std::string& path, FloatValue& out) {
    static const std::string kShapes = R"(must be a number, {"value": x} or {"min": a, "max": b})";
    float number = 0.0f;
    if (node.is_number()) {
        if (!read(node, path, number)) return false;
        out = FloatValue::fixed(number);
        return true;
    }
    if (!node.is_object()) {
        type_error(node, path, kShapes);
        return false;
    }
    report_unknown_members(node, path, {"value", "min", "max"});
    const Json* value = nullptr;
    const Json* min = nullptr;
    const Json* max = nullptr;
    for (const auto& [key, child] : node.get_ref<const Json::object_t&>()) {
        if (key == "value" && value == nullptr) value = &child;
        if (key == "min" && min == nullptr) min = &child;
        if (key == "max" && max == nullptr) max = &child;
    }
    if (value != nullptr && (min != nullptr || max != nullptr)) {
        type_error(node, path, R"(must give either "value" or "min" and "max", not both)");
        return false;
    }
    if (value != nullptr) {
        if (!read(*value, member_path(path, "value"), number)) return false;
        out = FloatValue::fixed(number);
        return true;
    }
    if (min == nullptr || max == nullptr) {
        type_error(node, path, min != nullptr || max != nullptr ? R"(must give both "min" and "max")" : kShapes);
        return false;
    }
    float lo = 0.0f, hi = 0.0f;
    const bool ok_lo = read(*min, member_path(path, "min"), lo);
    const bool ok_hi = read(*max, member_path(path, "max"), hi);
    if (!ok_lo || !ok_hi) return false;
    out = FloatValue::random(lo, hi);
    return true;
}

bool JsonReader::read(const Json& node, const std::string& path, std::vector<float>& out) {
    if (!node.is_array()) {
        type_error(node, path, "must be an array of numbers");
        return false;
    }
    if (node.size() > kMaxDurations) {
        error_at(path, "must hold at most " + std::to_string(kMaxDurations) + " values",
                 std::to_string(node.size()) + " values");
        return false;
    }
    std::vector<float> values(node.size(), 0.0f);
    bool ok = true;
    for (std::size_t k = 0; k < node.size(); ++k) ok = read(node[k], element_path(path, k), values[k]) && ok;
    if (ok) out = std::move(values);
    return ok;
}

}  // namespace mote::io::detail
