#pragma once
/// Problem: one rule a value breaks, as every validate() reports it.

#include <string>

namespace mote {

/// One rule a value breaks, e.g. path "physics.collider.radius.value",
/// rule "must be > 0", value "-1".
struct Problem {
    std::string path;
    std::string rule;
    std::string value;
    /// "physics.collider.radius.value: must be > 0, got -1"
    std::string message() const;
    bool operator==(const Problem&) const = default;
};

}  // namespace mote
