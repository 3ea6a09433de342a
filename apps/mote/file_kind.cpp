#include "file_kind.hpp"

#include <filesystem>
#include <fstream>
#include <limits>
#include <system_error>

#include <nlohmann/json.hpp>

#include "mote/io/limits.hpp"

namespace mote::cli {
namespace {

// What a JSON file's top-level "format" and "version" say, when they say it.
struct JsonHeader {
    std::optional<std::string> format;
    std::optional<std::uint64_t> version;
};

// Listens to nlohmann's SAX parser for the top level's "format" and
// "version", building nothing: the parse stops as soon as both are known,
// when the top level is not an object, at the first syntax error, or at the
// loader's own limits (depth, values), so sniffing a huge or hostile file
// reads only what it needs and costs no memory. The loader reports what is
// wrong with the file afterwards.
class HeaderListener {
public:
    using Json = nlohmann::json;
    JsonHeader header;

    bool null() { return value(); }
    bool boolean(bool) { return value(); }
    bool number_integer(Json::number_integer_t) { return value(); }
    bool number_unsigned(Json::number_unsigned_t v) {
        if (top_member("version") && !header.version) header.version = v;
        return value();
    }
    bool number_float(Json::number_float_t, const std::string&) { return value(); }
    bool string(std::string& v) {
        if (top_member("format") && !header.format) header.format = std::move(v);
        return value();
    }
    bool binary(Json::binary_t&) { return false; }
    bool start_object(std::size_t) { return open(); }
    bool start_array(std::size_t) { return depth_ > 0 && open(); }  // a top-level array has no "format"
    bool key(std::string& k) {
        if (depth_ == 1) key_ = std::move(k);
        return true;
    }
    bool end_object() { return close(); }
    bool end_array() { return close(); }
    bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) { return false; }

private:
    bool top_member(std::string_view name) const { return depth_ == 1 && key_ == name; }
    bool done() const { return header.format.has_value() && header.version.has_value(); }
    bool value() { return ++values_ <= io::kMaxJsonValues && !done(); }
    bool open() {
        if (!value()) return false;
        return ++depth_ <= io::kMaxJsonDepth;
    }
    bool close() {
        --depth_;
        key_.clear();
        return depth_ > 0 && !done();
    }

    std::uint32_t depth_ = 0;
    std::uint64_t values_ = 0;
    std::string key_;  // the last key of the top-level object
};

JsonHeader sniff_json_header(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    HeaderListener listener;
    if (in) {
        nlohmann::json::sax_parse(in, &listener, nlohmann::json::input_format_t::json, /*strict=*/false,
                                  /*ignore_comments=*/false);
    }
    return listener.header;
}

}  // namespace

std::string_view to_string(FileKind kind) {
    switch (kind) {
        case FileKind::emitter: return "emitter";
        case FileKind::scene: return "scene";
        case FileKind::snapshot: return "snapshot";
        case FileKind::look: return "look";
    }
    return "emitter";
}

std::optional<FileHeader> sniff_file(const std::string& path, std::string& error) {
    std::error_code ec;
    FileHeader h;
    h.bytes = std::filesystem::file_size(path, ec);
    if (ec) {
        error = "cannot read the file: " + ec.message();
        return std::nullopt;
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        error = "cannot read the file: cannot open it";
        return std::nullopt;
    }
    char start[12] = {};
    in.read(start, sizeof start);
    const std::string_view bytes(start, static_cast<std::size_t>(in.gcount()));
    if (bytes.size() >= 4 && bytes.substr(0, 4) == "MOTE") {
        h.binary = true;
        if (bytes.size() < 12) {
            error = "truncated: a binary file starts with a 32-byte header";
            return std::nullopt;
        }
        const std::string_view tag = bytes.substr(4, 4);
        if (tag == "EMTR")
            h.kind = FileKind::emitter;
        else if (tag == "SCNE")
            h.kind = FileKind::scene;
        else if (tag == "SNAP")
            h.kind = FileKind::snapshot;
        else if (tag == "LOOK")
            h.kind = FileKind::look;
        else {
            error = "not a Mote file: unknown binary kind '" + std::string(tag) + "'";
            return std::nullopt;
        }
        std::uint32_t version = 0;
        for (int k = 3; k >= 0; --k) version = version << 8 | static_cast<unsigned char>(start[8 + k]);
        h.version = version;
        return h;
    }
    in.close();
    const JsonHeader json = h.bytes <= io::kMaxJsonBytes ? sniff_json_header(path) : JsonHeader{};
    const std::string format = json.format.value_or("");
    if (json.version && *json.version <= std::numeric_limits<std::uint32_t>::max()) {
        h.version = static_cast<std::uint32_t>(*json.version);
    }
    const std::string file_name = std::filesystem::path(path).filename().string();
    if (format == "mote.scene")
        h.kind = FileKind::scene;
    else if (format == "mote.emitter")
        h.kind = FileKind::emitter;
    else if (format == "mote.look")
        h.kind = FileKind::look;
    else if (file_name.find(".scene.") != std::string::npos)
        h.kind = FileKind::scene;
    else if (file_name.find(".emitter.") != std::string::npos)
        h.kind = FileKind::emitter;
    else if (file_name.find(".look.") != std::string::npos)
        h.kind = FileKind::look;
    else if (!format.empty()) {
        error = "not a Mote file: format \"" + format + "\" (mote.emitter, mote.scene or mote.look)";
        return std::nullopt;
    } else {
        error =
            "not a Mote file: neither a binary header nor JSON with \"format\" \"mote.emitter\", \"mote.scene\" or "
            "\"mote.look\"";
        return std::nullopt;
    }
    return h;
}

}  // namespace mote::cli
