#pragma once
/// What reading a file found wrong: one Diagnostic per problem, every
/// problem of a file reported at once, each naming the file, the field's
/// path, its line and column (JSON), the value found and the rule broken.

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace mote::io {

enum class Severity : unsigned char {
    warning,  ///< the file was read; something in it was ignored (an unknown field)
    error,    ///< the file was not read
};

struct Diagnostic {
    Severity severity = Severity::error;
    std::string file;        ///< the file name as given to the reader
    std::size_t line = 0;    ///< 1-based; 0 when unknown (binary files)
    std::size_t column = 0;  ///< 1-based, in characters (UTF-8 code points); 0 when unknown
    std::string
        path;  ///< field path as validate() writes it, e.g. "spawning.interval.durations[3]"; empty for the whole file
    std::string rule;   ///< what is required, e.g. "must be > 0"
    std::string value;  ///< what was found, e.g. "-1"; empty when there is nothing to show

    /// "scene.json:12:7: emitters[0].emitter.physics.collider.radius.value: must be > 0, got -1";
    /// warnings read "file:line:column: warning: path: rule, got value".
    std::string message() const;
    bool operator==(const Diagnostic&) const = default;
};

/// The result of reading a file: the value when there were no errors (there
/// may be warnings), and every diagnostic in file order.
template <typename T>
struct Loaded {
    std::optional<T> value;
    std::vector<Diagnostic> diagnostics;
    /// What wrote the file, as it says ("mote 0.1.0"); empty before format
    /// version 5 and for what is not a file. Writers always write this build's.
    std::string generator;

    bool ok() const { return value.has_value(); }
    bool has_errors() const {
        for (const Diagnostic& d : diagnostics) {
            if (d.severity == Severity::error) return true;
        }
        return false;
    }
    /// Every message, one a line.
    std::string report() const {
        std::string text;
        for (const Diagnostic& d : diagnostics) text += d.message() + "\n";
        return text;
    }
};

struct ReadOptions {
    /// Unknown fields are errors instead of warnings (for CI checks of assets).
    bool strict = false;
    /// Run validate() and report its problems as errors. Off, values are
    /// read as they are, ranges unchecked: an editor opening a file to fix it.
    bool validate = true;
};

}  // namespace mote::io
