#include "json_document.hpp"

#include <algorithm>
#include <string>
#include <unordered_set>

#include "mote/io/limits.hpp"

namespace mote::io::detail {
namespace {

// Advances through the text keeping the line and column of the current byte.
// Columns count code points: every byte but UTF-8 continuation bytes.
class Cursor {
public:
    // A UTF-8 byte-order mark is no character of the document: nlohmann skips
    // it, and so does the cursor, so that positions stay the editor's.
    explicit Cursor(std::string_view text) : text_(text), i_(text.starts_with("\xEF\xBB\xBF") ? 3 : 0) {}

    bool done() const { return i_ >= text_.size(); }
    char peek() const { return text_[i_]; }
    std::size_t offset() const { return i_; }
    Position position() const { return {line_, column_}; }
    void advance() {
        const auto c = static_cast<unsigned char>(text_[i_++]);
        if (c == '\n') {
            ++line_;
            column_ = 1;
        } else if ((c & 0xC0u) != 0x80u) {
            ++column_;
        }
    }

private:
    std::string_view text_;
    std::size_t i_;
    std::uint32_t line_ = 1;
    std::uint32_t column_ = 1;
};

// Every string Mote stores is at most kMaxStringBytes, and escapes take at
// most 6 bytes a character: anything longer cannot be a Mote value or key.
constexpr std::size_t kMaxRawString = 6 * std::size_t{kMaxStringBytes} + 2;

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
bool ends_token(char c) {
    return is_space(c) || c == ',' || c == ':' || c == '[' || c == ']' || c == '{' || c == '}' || c == '"';
}

struct Scan {
    bool record = false;           // false: only count the values and check the limits
    std::uint64_t count = 0;       // values seen
    std::vector<Position> values;  // where each value starts, in document order
    std::vector<Position> keys;    // keys[n]: the key of values[n], {0, 0} if none
};

// Counts the values, or records where values and keys start. Meaningful only
// on valid JSON, but safe on anything: every step consumes at least one
// byte, and it stops at the limits. Run once to count (which checks the
// limits with no memory at all), then to record into vectors of the exact size.
bool scan(std::string_view text, Scan& out, DiagnosticSink& sink) {
    Cursor c(text);
    std::vector<char> open;  // '{' or '['
    bool expect_key = false;
    Position pending_key;
    auto value_starts = [&](Position at) {
        if (out.count >= kMaxJsonValues) {
            sink.error(at, "", "too many values: the limit is " + std::to_string(kMaxJsonValues));
            return false;
        }
        ++out.count;
        if (out.record) {
            out.values.push_back(at);
            out.keys.push_back(pending_key);
        }
        pending_key = {};
        return true;
    };
    while (!c.done()) {
        const char ch = c.peek();
        if (is_space(ch) || ch == ':') {
            c.advance();
        } else if (ch == ',') {
            c.advance();
            expect_key = !open.empty() && open.back() == '{';
        } else if (ch == '{' || ch == '[') {
            if (!value_starts(c.position())) return false;
            if (open.size() >= kMaxJsonDepth) {
                sink.error(c.position(), "", "nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
                return false;
            }
            open.push_back(ch);
            expect_key = ch == '{';
            c.advance();
        } else if (ch == '}' || ch == ']') {
            if (!open.empty()) open.pop_back();
            expect_key = false;
            c.advance();
        } else if (ch == '"') {
            const Position at = c.position();
            const std::size_t start = c.offset();
            c.advance();
            while (!c.done() && c.peek() != '"') {
                if (c.peek() == '\\') c.advance();
                if (!c.done()) c.advance();
                if (c.offset() - start > kMaxRawString) {
                    sink.error(at, "", "string longer than " + std::to_string(kMaxStringBytes) + " characters");
                    return false;
                }
            }
            if (!c.done()) c.advance();
            if (expect_key) {
                pending_key = at;
                expect_key = false;
            } else if (!value_starts(at)) {
                return false;
            }
        } else {  // a number or a literal
            if (!value_starts(c.position())) return false;
            c.advance();
            while (!c.done() && !ends_token(c.peek())) c.advance();
        }
    }
    return true;
}

// Builds the tree. Objects are filled with push_back rather than nlohmann's
// insert, which looks for an existing key first and would make an object
// with n keys cost n^2; duplicate keys are kept, and reported by the Indexer.
class TreeBuilder {
public:
    explicit TreeBuilder(Json& root) : root_(root) {}

    bool null() { return put(Json(nullptr)); }
    bool boolean(bool v) { return put(Json(v)); }
    bool number_integer(Json::number_integer_t v) { return put(Json(v)); }
    bool number_unsigned(Json::number_unsigned_t v) { return put(Json(v)); }
    bool number_float(Json::number_float_t v, const std::string&) { return put(Json(v)); }
    bool string(std::string& v) { return put(Json(std::move(v))); }
    bool binary(Json::binary_t&) { return false; }
    bool start_object(std::size_t) { return open(Json::object()); }
    bool key(std::string& k) {
        key_ = std::move(k);
        return true;
    }
    bool end_object() { return close(); }
    bool start_array(std::size_t) { return open(Json::array()); }
    bool end_array() { return close(); }
    bool parse_error(std::size_t position, const std::string& last_token, const nlohmann::detail::exception& e) {
        // `position` counts the bytes read up to the offending character. A
        // number too large for a float is a whole token: point at its start.
        const std::size_t back = e.id == 406 ? last_token.size() : 1;
        error_offset = position >= back ? position - back : 0;
        error_message = e.what();
        return false;
    }

    std::size_t error_offset = 0;
    std::string error_message;

private:
    Json* put(Json value) {
        if (stack_.empty()) {
            root_ = std::move(value);
            return &root_;
        }
        Json& parent = *stack_.back();
        if (parent.is_array()) {
            parent.get_ref<Json::array_t&>().push_back(std::move(value));
            return &parent.get_ref<Json::array_t&>().back();
        }
        auto& members = parent.get_ref<Json::object_t&>();
        members.emplace_back(std::move(key_), std::move(value));
        return &members.back().second;
    }
    bool open(Json container) {
        if (stack_.size() >= kMaxJsonDepth) return false;  // the scanner refuses this first
        stack_.push_back(put(std::move(container)));
        return true;
    }
    bool close() {
        stack_.pop_back();
        return true;
    }

    Json& root_;
    std::vector<Json*> stack_;
    std::string key_;
};

// "[json.exception.parse_error.101] parse error at line 1, column 4: syntax
// error while parsing..." -> "syntax error while parsing...": the position is
// reported our way.
std::string strip_nlohmann_prefix(const std::string& message) {
    std::string text = message;
    if (const auto bracket = text.find("] "); text.rfind("[json.exception", 0) == 0 && bracket != std::string::npos) {
        text.erase(0, bracket + 2);
    }
    if (text.rfind("parse error", 0) == 0) {
        if (const auto colon = text.find(": "); colon != std::string::npos) text.erase(0, colon + 2);
    }
    return text;
}

// FNV-1a, continued segment by segment: the hash of "a.b[2]" is the hash of
// "a" continued with ".b", then with "[2]".
constexpr std::uint64_t kFnvOffset = 0xcbf29ce484222325ull;
std::uint64_t continue_hash(std::uint64_t h, std::string_view bytes) {
    for (const char c : bytes) {
        h ^= static_cast<unsigned char>(c);
        h *= 0x100000001b3ull;
    }
    return h;
}

constexpr std::size_t kShownKey = 60;  // bytes of a key shown in a message

bool needs_quotes(std::string_view key) { return key.empty() || key.find_first_of(".[]") != std::string_view::npos; }

// The hash of member_key_path(parent, key) from the hash of `parent`.
std::uint64_t member_hash(std::uint64_t parent, std::string_view key, bool parent_is_root) {
    if (needs_quotes(key)) return continue_hash(parent, member_key_path("", key));
    return continue_hash(continue_hash(parent, parent_is_root ? "" : "."), key);
}

// Walks the tree in document order, filing each value's position under its
// path hash, and reports duplicate keys (exactly: by comparing the keys).
class Indexer {
public:
    Indexer(const std::vector<Position>& values, const std::vector<Position>& keys, DiagnosticSink& sink)
        : values_(values), keys_(keys), sink_(sink) {}

    void walk(const Json& node, std::uint64_t hash, bool is_root) {
        if (next_ < values_.size()) {
            index.push_back({hash, values_[next_], keys_[next_]});
        }
        ++next_;
        if (node.is_array()) {
            std::size_t i = 0;
            for (const Json& child : node.get_ref<const Json::array_t&>()) {
                const std::string segment = "[" + std::to_string(i++) + "]";
                path_.push_back(segment);
                walk(child, continue_hash(hash, segment), false);
                path_.pop_back();
            }
        } else if (node.is_object()) {
            const auto& members = node.get_ref<const Json::object_t&>();
            std::unordered_set<std::string_view> seen;  // used for large objects only
            for (std::size_t k = 0; k < members.size(); ++k) {
                const auto& [key, child] = *(members.begin() + static_cast<std::ptrdiff_t>(k));
                path_.push_back(member_key_path("", key, kShownKey));
                if (!is_root && path_.back().front() != '[') path_.back().insert(0, ".");
                if (is_duplicate(members, k, seen)) report_duplicate();
                walk(child, member_hash(hash, key, is_root), false);
                path_.pop_back();
            }
        }
    }

    bool aligned() const { return next_ == values_.size(); }
    std::vector<JsonDocument::Entry> index;

private:
    // Exact, and linear in the object's size: small objects compare their
    // keys pairwise, large ones (only hostile files have them) use a set.
    static bool is_duplicate(const Json::object_t& members, std::size_t k, std::unordered_set<std::string_view>& seen) {
        const std::string_view key = (members.begin() + static_cast<std::ptrdiff_t>(k))->first;
        if (members.size() > 8) return !seen.insert(key).second;
        for (std::size_t j = 0; j < k; ++j) {
            if ((members.begin() + static_cast<std::ptrdiff_t>(j))->first == key) return true;
        }
        return false;
    }
    // Called before walking the member: its entry is the next one.
    void report_duplicate() {
        std::string path;
        for (const std::string& segment : path_) path += segment;
        sink_.error(next_ < keys_.size() ? keys_[next_] : Position{}, path, "duplicate key");
    }

    const std::vector<Position>& values_;
    const std::vector<Position>& keys_;
    DiagnosticSink& sink_;
    std::vector<std::string> path_;
    std::size_t next_ = 0;
};

}  // namespace

std::string member_key_path(std::string_view parent, std::string_view key, std::size_t shown) {
    const bool quoted = needs_quotes(key);
    const std::string text = key.size() <= shown ? std::string(key) : std::string(key.substr(0, shown - 3)) + "...";
    if (quoted)
        return std::string(parent) + "[" + Json(text).dump(-1, ' ', false, Json::error_handler_t::replace) + "]";
    return parent.empty() ? text : std::string(parent) + "." + text;
}

Position position_at(std::string_view text, std::size_t offset) {
    Cursor c(text);
    while (!c.done() && c.offset() < offset) c.advance();
    return c.position();
}

std::optional<JsonDocument> JsonDocument::parse(std::string_view text, DiagnosticSink& sink) {
    if (text.size() > kMaxJsonBytes) {
        sink.error(
            {}, "",
            "file too large: " + std::to_string(text.size()) + " bytes, the limit is " + std::to_string(kMaxJsonBytes));
        return std::nullopt;
    }
    Scan found;
    if (!scan(text, found, sink)) return std::nullopt;
    found.values.reserve(found.count);
    found.keys.reserve(found.count);
    found.record = true;
    found.count = 0;
    DiagnosticSink unused(sink.file());  // the first pass reported any limit already
    scan(text, found, unused);

    JsonDocument doc;
    doc.root_ = std::make_unique<Json>();
    TreeBuilder builder(*doc.root_);
    const bool parsed = Json::sax_parse(text.begin(), text.end(), &builder, nlohmann::detail::input_format_t::json,
                                        /*strict=*/true, /*ignore_comments=*/false);
    if (!parsed) {
        sink.error(position_at(text, builder.error_offset), "",
                   builder.error_message.empty() ? "not valid JSON" : strip_nlohmann_prefix(builder.error_message));
        return std::nullopt;
    }
    Indexer indexer(found.values, found.keys, sink);
    indexer.index.reserve(found.values.size());
    indexer.walk(*doc.root_, kFnvOffset, true);
    if (!indexer.aligned()) indexer.index.clear();  // cannot happen on text nlohmann accepted
    doc.index_ = std::move(indexer.index);
    // In place (stable_sort would take a buffer half the index's size): within
    // one hash, positions grow in document order, so the first stays first.
    std::sort(doc.index_.begin(), doc.index_.end(), [](const Entry& a, const Entry& b) {
        if (a.path_hash != b.path_hash) return a.path_hash < b.path_hash;
        return a.value.line != b.value.line ? a.value.line < b.value.line : a.value.column < b.value.column;
    });
    return doc;
}

const JsonDocument::Entry* JsonDocument::find(std::string_view path) const {
    while (true) {
        const std::uint64_t hash = continue_hash(kFnvOffset, path);
        const auto it = std::lower_bound(index_.begin(), index_.end(), hash,
                                         [](const Entry& e, std::uint64_t h) { return e.path_hash < h; });
        if (it != index_.end() && it->path_hash == hash) return &*it;
        if (path.empty()) return nullptr;
        const std::size_t cut = path.find_last_of(".[");
        path = cut == std::string_view::npos ? std::string_view{} : path.substr(0, cut);
    }
}

Position JsonDocument::value_position(std::string_view path) const {
    const Entry* e = find(path);
    return e == nullptr ? Position{} : e->value;
}

Position JsonDocument::key_position(std::string_view path) const {
    const Entry* e = find(path);
    if (e == nullptr) return {};
    return e->key.line > 0 ? e->key : e->value;
}

}  // namespace mote::io::detail
