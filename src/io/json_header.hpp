#pragma once
// The two fields every JSON file starts with: "format" names what the file
// is, "version" which edition of that format it follows.

#include <cstdint>
#include <optional>
#include <string_view>

#include "json_reader.hpp"

namespace mote::io::detail {

/// The file's version when "format" is `format` and the version is one this
/// build reads (1 to `current`); otherwise reports why and returns nothing.
std::optional<std::uint32_t> read_header(JsonReader& reader, const Json& root, std::string_view format,
                                         std::uint32_t current);

}  // namespace mote::io::detail
