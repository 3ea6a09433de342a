#pragma once
// The two fields every JSON file starts with: "format" names what the file
// is, "version" which edition of that format it follows.

#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>

#include "json_reader.hpp"

namespace mote::io::detail {

/// The file's version when "format" is `format` and the version is one this
/// build reads (1 to `current`); otherwise reports why and returns nothing.
/// `generator` gets the file's "generator" (version 5), if it has one.
std::optional<std::uint32_t> read_header(JsonReader& reader, const Json& root, std::string_view format,
                                         std::uint32_t current, std::string& generator);

/// The keys read_header reads, for the object's reader to skip.
inline const std::initializer_list<std::string_view> kHeaderKeys = {"$schema", "format", "version", "generator"};

/// "format", "version" and "generator" (this build) at the top of `root`.
void write_header(Json& root, std::string_view format, std::uint32_t version);

}  // namespace mote::io::detail
