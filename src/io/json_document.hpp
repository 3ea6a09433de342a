#pragma once
// A parsed JSON file that still knows where each value was written.
//
// nlohmann::json (3.11) gives no positions once a file is parsed. So parsing
// takes two passes over the text: a small scanner records where each value
// and each key starts, in document order, and nlohmann's parser (through a
// SAX handler that builds the tree) does the real work: syntax, escapes,
// numbers. Both see the values in the same order, so the n-th value of a
// pre-order walk of the tree starts at the n-th recorded position. The walk
// files each position under a 64-bit hash of the value's path, computed
// segment by segment (no path string is ever built per value), so lookups
// by path cost a binary search and memory stays proportional to the file.
//
// The scanner runs first and also enforces the depth and value limits, so a
// hostile file is refused before any tree is built.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "diagnostic_sink.hpp"
#include "json_value.hpp"

namespace mote::io::detail {

class JsonDocument {
public:
    /// Parses `text`; on failure reports the problem to `sink` and returns
    /// nothing. Duplicate keys are reported to `sink` as errors too.
    static std::optional<JsonDocument> parse(std::string_view text, DiagnosticSink& sink);

    const Json& root() const { return *root_; }
    /// For migrations, which edit the tree in place. Positions are looked up
    /// by path, so they stay right for every path a migration leaves alone.
    Json& mutable_root() { return *root_; }

    /// Where the value at `path` ("physics.collider.radius", "emitters[2]")
    /// starts; when the file has no such value, where its nearest enclosing
    /// value starts.
    Position value_position(std::string_view path) const;
    /// Where the key of the member at `path` starts (value_position otherwise).
    Position key_position(std::string_view path) const;

    struct Entry {
        std::uint64_t path_hash;
        Position value;
        Position key;  // {0, 0} unless the value is an object member
    };

private:
    const Entry* find(std::string_view path) const;

    std::unique_ptr<Json> root_;
    std::vector<Entry> index_;  // sorted by path_hash, first occurrence first
};

/// The path of the member `key` of the value at `parent`: "parent.key" ("key"
/// at the top level), or parent["key"], the key quoted as in JSON, when it
/// holds a '.', '[' or ']' or is empty: a key such as
/// "instantiation.shape.radius" must not read as the path of the field
/// nested under that name. Keys longer than `shown` bytes are cut ("...")
/// for messages; whether to quote depends on the whole key.
std::string member_key_path(std::string_view parent, std::string_view key, std::size_t shown = std::string_view::npos);

/// The line and column of byte `offset` of `text`.
Position position_at(std::string_view text, std::size_t offset);

}  // namespace mote::io::detail
