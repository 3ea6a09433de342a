#include "json_writer.hpp"

namespace mote::io::detail {
namespace {

bool is_flat(const Json& array) {
    for (const Json& v : array) {
        if (v.is_structured()) return false;
    }
    return true;
}

bool is_flat_object(const Json& object) {
    for (const auto& [key, v] : object.items()) {
        if (v.is_structured()) return false;
    }
    return true;
}

std::string scalar(const Json& v) { return v.dump(-1, ' ', false, Json::error_handler_t::replace); }

void print(const Json& v, int indent, std::string& out) {
    const std::string pad(static_cast<std::size_t>(indent + 2), ' ');
    if (v.is_object()) {
        if (v.empty()) {
            out += "{}";
            return;
        }
        if (v.size() <= 2 && is_flat_object(v)) {  // fixed-or-random values: {"min": 1.0, "max": 2.0}
            out += "{";
            bool first = true;
            for (const auto& [key, child] : v.items()) {
                out += (first ? "" : ", ") + scalar(Json(key)) + ": " + scalar(child);
                first = false;
            }
            out += "}";
            return;
        }
        out += "{\n";
        bool first = true;
        for (const auto& [key, child] : v.items()) {
            if (!first) out += ",\n";
            first = false;
            out += pad + scalar(Json(key)) + ": ";
            print(child, indent + 2, out);
        }
        out += "\n" + std::string(static_cast<std::size_t>(indent), ' ') + "}";
    } else if (v.is_array()) {
        if (is_flat(v)) {  // vectors and durations on one line: [0.0, 2.0, 0.0]
            out += "[";
            for (std::size_t k = 0; k < v.size(); ++k) out += (k > 0 ? ", " : "") + scalar(v[k]);
            out += "]";
            return;
        }
        out += "[\n";
        for (std::size_t k = 0; k < v.size(); ++k) {
            if (k > 0) out += ",\n";
            out += pad;
            print(v[k], indent + 2, out);
        }
        out += "\n" + std::string(static_cast<std::size_t>(indent), ' ') + "]";
    } else {
        out += scalar(v);
    }
}

}  // namespace

std::string to_text(const Json& root) {
    std::string out;
    print(root, 0, out);
    out += "\n";
    return out;
}

}  // namespace mote::io::detail
