#pragma once
// How failures cross into Python. A file or a desc that breaks a rule
// becomes mote.ValidationError (a ValueError) carrying every problem with its
// path, rule and value; misuse of the API (a dead emitter, a negative dt)
// becomes mote.UsageError, found by the bindings before the core would abort.

#include <stdexcept>
#include <string>
#include <vector>

#include "mote/io/diagnostic.hpp"
#include "mote/validate.hpp"

namespace mote::python {

/// What went wrong, one entry per problem, as io::Diagnostic has it (file and
/// line stay empty for problems that no file was read for).
struct Failure : std::runtime_error {
    std::vector<io::Diagnostic> problems;
    Failure(const std::string& message, std::vector<io::Diagnostic> list)
        : std::runtime_error(message), problems(std::move(list)) {}
};

/// Thrown for misuse: a stale id, an unknown name, a bad argument.
struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// The diagnostics' errors as a Failure whose message is one diagnostic a
/// line, as `mote validate` prints them; warnings go to Python's warnings.
[[noreturn]] void throw_failure(const std::vector<io::Diagnostic>& diagnostics);
/// Warnings only (a file that was read): each through warnings.warn.
void warn(const std::vector<io::Diagnostic>& diagnostics);
/// Problems that no file line belongs to (a scene's build, restore_state),
/// labelled with `context` ("World", a file name) before each message.
[[noreturn]] void throw_problems(const std::string& context, const std::vector<Problem>& problems);

}  // namespace mote::python
