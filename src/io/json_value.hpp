#pragma once
// The JSON value type of Mote's files. Its numbers are floats, like every
// number Mote stores: nlohmann reads "0.1" with strtof (rounded once, to the
// nearest float) and writes the shortest text that reads back to the same
// float, so floats survive a file exactly. Objects keep their keys in file
// order, which the writer makes the C++ declaration order.

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace mote::io::detail {

using Json =
    nlohmann::basic_json<nlohmann::ordered_map, std::vector, std::string, bool, std::int64_t, std::uint64_t, float>;

/// The value as it would appear in a message: compact JSON, cut after 60 characters.
std::string describe_value(const Json& value);

}  // namespace mote::io::detail
