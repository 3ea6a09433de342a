#include "json_header.hpp"

#include "generator.hpp"

namespace mote::io::detail {
namespace {

// Longer than any program's name and version; short enough for a report line.
constexpr std::size_t kMaxGeneratorLength = 256;

const Json* find_member(const Json& object, std::string_view key) {
    for (const auto& [name, value] : object.get_ref<const Json::object_t&>()) {
        if (name == key) return &value;
    }
    return nullptr;
}

}  // namespace

std::optional<std::uint32_t> read_header(JsonReader& reader, const Json& root, std::string_view format,
                                         std::uint32_t current, std::string& generator) {
    if (!root.is_object()) {
        reader.type_error(root, "", "the file must hold a JSON object");
        return std::nullopt;
    }
    const std::string expected = "\"" + std::string(format) + "\"";
    bool ok = true;
    const Json* name = find_member(root, "format");
    if (name == nullptr) {
        reader.error_at("format", "is missing; it must be " + expected);
        ok = false;
    } else if (!name->is_string() || name->get_ref<const std::string&>() != format) {
        reader.type_error(*name, "format", "must be " + expected);
        ok = false;
    }
    const std::string range = "a whole number from 1 to " + std::to_string(current);
    const Json* version = find_member(root, "version");
    std::uint64_t number = 0;
    if (version == nullptr) {
        reader.error_at("version", "is missing; it must be " + range);
        ok = false;
    } else if (!version->is_number_unsigned()) {
        reader.type_error(*version, "version", "must be " + range);
        ok = false;
    } else if (number = version->get<std::uint64_t>(); number == 0) {
        reader.type_error(*version, "version", "must be at least 1");
        ok = false;
    } else if (number > current) {
        reader.type_error(
            *version, "version",
            "must be at most " + std::to_string(current) + ", the newest version this build of Mote reads");
        ok = false;
    }
    if (const Json* by = find_member(root, "generator")) {
        if (!by->is_string() || by->get_ref<const std::string&>().size() > kMaxGeneratorLength) {
            reader.type_error(*by, "generator",
                              "must be a string of at most " + std::to_string(kMaxGeneratorLength) +
                                  " characters: the program that wrote the file");
            ok = false;
        } else {
            generator = by->get_ref<const std::string&>();
        }
    }
    if (!ok) return std::nullopt;
    return static_cast<std::uint32_t>(number);
}

void write_header(Json& root, std::string_view format, std::uint32_t version) {
    root["format"] = format;
    root["version"] = version;
    root["generator"] = this_generator();
}

}  // namespace mote::io::detail
