#include "errors.hpp"

#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include "mote/check.hpp"

#include "bindings.hpp"

namespace nb = nanobind;

namespace mote::python {
namespace {

// The core reports misuse to a handler that must not return; the default
// aborts, which would take the interpreter with it. The bindings check ids
// and arguments first, so this is the backstop for a rule they missed.
[[noreturn]] void throw_usage(const char* message) { throw UsageError(message); }

// The exception classes live in Python (mote/_errors.py) so that they can be
// subclassed and documented like any other; looked up when raised.
nb::object error_class(const char* name) { return nb::module_::import_("mote._errors").attr(name); }

void translate(const std::exception_ptr& thrown, void*) {
    try {
        std::rethrow_exception(thrown);
    } catch (const Failure& e) {
        nb::object error = error_class("ValidationError")(e.what(), nb::cast(e.problems));
        PyErr_SetObject(error.type().ptr(), error.ptr());
    } catch (const UsageError& e) {
        PyErr_SetString(error_class("UsageError").ptr(), e.what());
    }
}

io::Diagnostic from_problem(const std::string& context, const Problem& p) {
    io::Diagnostic d;
    d.file = context;
    d.path = p.path;
    d.rule = p.rule;
    d.value = p.value;
    return d;
}

}  // namespace

void throw_failure(const std::vector<io::Diagnostic>& diagnostics) {
    std::string message;
    std::vector<io::Diagnostic> errors;
    for (const io::Diagnostic& d : diagnostics) {
        if (d.severity != io::Severity::error) continue;
        message += (message.empty() ? "" : "\n") + d.message();
        errors.push_back(d);
    }
    warn(diagnostics);
    throw Failure(message.empty() ? "invalid input" : message, std::move(errors));
}

void warn(const std::vector<io::Diagnostic>& diagnostics) {
    for (const io::Diagnostic& d : diagnostics) {
        if (d.severity != io::Severity::warning) continue;
        if (PyErr_WarnEx(PyExc_UserWarning, d.message().c_str(), 1) != 0) throw nb::python_error();
    }
}

void throw_problems(const std::string& context, const std::vector<Problem>& problems) {
    std::string message;
    std::vector<io::Diagnostic> list;
    for (const Problem& p : problems) {
        message += (message.empty() ? "" : "\n") + context + ": " + p.message();
        list.push_back(from_problem(context, p));
    }
    throw Failure(message, std::move(list));
}

void bind_errors(nb::module_& m) {
    set_check_handler(throw_usage);
    nb::register_exception_translator(translate);

    // One broken rule, as the CLI prints it: file:line:column: path: rule, got value.
    nb::class_<io::Diagnostic>(m, "Problem")
        .def_ro("path", &io::Diagnostic::path, "the field, e.g. 'emitters[0].emitter.spawning.rate'")
        .def_ro("rule", &io::Diagnostic::rule, "what is required, e.g. 'must be > 0'")
        .def_ro("value", &io::Diagnostic::value, "what was found, e.g. '-1' (empty when nothing to show)")
        .def_ro("file", &io::Diagnostic::file, "the file read (or what was checked); may be empty")
        .def_ro("line", &io::Diagnostic::line, "1-based; 0 when unknown (binary files, built scenes)")
        .def_ro("column", &io::Diagnostic::column, "1-based; 0 when unknown")
        .def_prop_ro("severity",
                     [](const io::Diagnostic& d) { return d.severity == io::Severity::error ? "error" : "warning"; })
        .def_prop_ro("message", &io::Diagnostic::message)
        .def("__str__", &io::Diagnostic::message)
        .def("__repr__", [](const io::Diagnostic& d) { return "<mote.Problem " + d.message() + ">"; });
}

}  // namespace mote::python
