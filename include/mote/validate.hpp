#pragma once
/// Checks an EmitterDesc against the documented ranges (docs/file-format.md).

#include <string>
#include <vector>

#include "mote/emitter_desc.hpp"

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

/// Every problem found in `desc`, in field order; empty when it is valid.
/// `prefix` is put before every path (e.g. "emitter").
std::vector<Problem> validate(const EmitterDesc& desc, const std::string& prefix = "");

}  // namespace mote
