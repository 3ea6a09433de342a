#pragma once
// Reads described structs (fields.hpp) out of a JsonDocument. A field that is
// missing keeps the value it had (the default); a field of the wrong type or
// out of its representable range is reported and keeps it too; reading goes
// on so that every problem of the file is reported at once. Unknown fields
// are reported as warnings, or errors when strict.

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mote/io/angles.hpp"
#include "mote/io/diagnostic.hpp"
#include "mote/io/limits.hpp"
#include "mote/validate.hpp"

#include "diagnostic_sink.hpp"
#include "enum_names.hpp"
#include "fields.hpp"
#include "json_document.hpp"

namespace mote::io::detail {

std::string member_path(const std::string& parent, std::string_view key);
std::string element_path(const std::string& parent, std::size_t index);

class JsonReader {
public:
    JsonReader(const JsonDocument& doc, DiagnosticSink& sink, const ReadOptions& options)
        : doc_(doc), sink_(sink), options_(options) {}

    /// Reads the fields of `out` from `node`, which must be an object.
    template <typename T>
    void read_struct(const Json& node, const std::string& path, T& out) {
        read_object(node, path, {}, [&] { describe(*this, out); });
    }

    /// Calls `fields()`, which reads members through field() and angle(),
    /// with `node` as the current object; then reports its members that
    /// neither `fields` nor `also_known` named as unknown.
    template <typename F>
    void read_object(const Json& node, const std::string& path, std::initializer_list<std::string_view> also_known,
                     F&& fields) {
        if (!node.is_object()) {
            type_error(node, path, "must be an object");
            return;
        }
        Frame frame{&node, path, {}};
        for (std::string_view name : also_known) frame.known.push_back(name);
        Frame* outer = frame_;
        frame_ = &frame;
        fields();
        frame_ = outer;
        report_unknown(frame);
    }

    // The visitor interface of describe() ---------------------------------

    template <typename T>
    void field(std::string_view name, T& out) {
        if (const Json* child = member(name)) read(*child, member_path(frame_->path, name), out);
    }
    static bool since(std::uint32_t) { return true; }  // migrations bring older files up to date
    /// A fixed-or-random value of angles, read as a FloatValue of degrees.
    void angle(std::string_view name, FloatValue& radians) {
        FloatValue degrees = radians;
        if (const Json* child = member(name);
            child != nullptr && read(*child, member_path(frame_->path, name), degrees)) {
            radians = degrees;
            radians.value = radians_from_degrees(degrees.value);
            radians.min = radians_from_degrees(degrees.min);
            radians.max = radians_from_degrees(degrees.max);
        }
    }
    void angle(std::string_view name, float& radians) {
        float degrees = 0.0f;
        if (const Json* child = member(name);
            child != nullptr && read(*child, member_path(frame_->path, name), degrees)) {
            radians = radians_from_degrees(degrees);
        }
    }

    // Values: each returns whether `out` was set ---------------------------

    bool read(const Json& node, const std::string& path, bool& out);
    bool read(const Json& node, const std::string& path, float& out);
    bool read(const Json& node, const std::string& path, std::uint32_t& out);
    bool read(const Json& node, const std::string& path, std::uint64_t& out);
    bool read(const Json& node, const std::string& path, std::optional<std::uint32_t>& out);
    bool read(const Json& node, const std::string& path, std::string& out);
    bool read(const Json& node, const std::string& path, vec3& out);
    bool read(const Json& node, const std::string& path, vec4& out);
    bool read(const Json& node, const std::string& path, quat& out);  // Euler degrees
    bool read(const Json& node, const std::string& path, FloatValue& out);
    bool read(const Json& node, const std::string& path, std::vector<float>& out);

    template <NamedEnum E>
    bool read(const Json& node, const std::string& path, E& out) {
        if (node.is_string()) {
            const auto& text = node.get_ref<const std::string&>();
            const auto& names = EnumNames<E>::names;
            for (std::size_t k = 0; k < names.size(); ++k) {
                if (names[k] == text) {
                    out = static_cast<E>(k);
                    return true;
                }
            }
        }
        type_error(node, path, "must be one of " + enum_choices<E>());
        return false;
    }

    template <typename T>
    requires Described<T>
    bool read(const Json& node, const std::string& path, T& out) {
        read_struct(node, path, out);
        return true;
    }

    /// A list of described structs (curve keys): an array of objects.
    template <typename T>
    requires Described<T>
    bool read(const Json& node, const std::string& path, std::vector<T>& out) {
        if (!node.is_array()) {
            type_error(node, path, "must be an array of objects");
            return false;
        }
        if (node.size() > kMaxCurveKeysRead) {
            error_at(path, "must hold at most " + std::to_string(kMaxCurveKeysRead) + " values",
                     std::to_string(node.size()) + " values");
            return false;
        }
        out.assign(node.size(), T{});
        for (std::size_t k = 0; k < node.size(); ++k) read_struct(node[k], element_path(path, k), out[k]);
        return true;
    }

    // Reporting ------------------------------------------------------------

    /// A value that is not what `rule` asks for, shown as found.
    void type_error(const Json& node, const std::string& path, std::string rule);
    void error_at(const std::string& path, std::string rule, std::string value = {});
    /// Problems from validate(), placed at the value their path names. Those
    /// under a path that already failed to read are left out: they would
    /// only repeat it about a default value the file never set.
    void report(const std::vector<Problem>& problems);
    /// Members of `node` other than `known` are unknown fields.
    void report_unknown_members(const Json& node, const std::string& path,
                                std::initializer_list<std::string_view> known);

    /// The member `name` of the current object, now known; null if absent.
    const Json* take_member(std::string_view name) { return member(name); }
    /// A path whose value could not be used, reported elsewhere: validation
    /// problems about it are left out.
    void mark_failed(std::string path) { failed_.push_back(std::move(path)); }

    const ReadOptions& options() const { return options_; }
    DiagnosticSink& sink() { return sink_; }
    const JsonDocument& document() const { return doc_; }

private:
    struct Frame {
        const Json* node;
        std::string path;
        std::vector<std::string_view> known;
    };

    const Json* member(std::string_view name);
    void report_unknown(const Frame& frame);

    const JsonDocument& doc_;
    DiagnosticSink& sink_;
    const ReadOptions& options_;
    Frame* frame_ = nullptr;
    std::vector<std::string> failed_;  // paths that failed to read
};

}  // namespace mote::io::detail
