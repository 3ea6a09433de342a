#include "mote/io/diagnostic.hpp"

#include <algorithm>

#include "diagnostic_sink.hpp"
#include "mote/io/limits.hpp"

namespace mote::io {

std::string Diagnostic::message() const {
    std::string text = file;
    if (line > 0) text += ":" + std::to_string(line) + ":" + std::to_string(column);
    text += ": ";
    if (severity == Severity::warning) text += "warning: ";
    if (!path.empty()) text += path + ": ";
    text += rule;
    if (!value.empty()) text += ", got " + value;
    return text;
}

namespace detail {

void DiagnosticSink::add(Severity severity, Position at, std::string path, std::string rule, std::string value) {
    push({severity, file_, at.line, at.column, std::move(path), std::move(rule), std::move(value)});
}

void DiagnosticSink::append(const std::vector<Diagnostic>& diagnostics) {
    for (const Diagnostic& d : diagnostics) push(d);
}

void DiagnosticSink::push(Diagnostic d) {
    if (d.severity == Severity::error) ++errors_;
    if (diagnostics_.size() < kMaxDiagnostics) {
        diagnostics_.push_back(std::move(d));
    } else {
        ++dropped_;
    }
}

std::vector<Diagnostic> DiagnosticSink::take() {
    // In file order: this file's by position, then those of files it refers to.
    std::stable_sort(diagnostics_.begin(), diagnostics_.end(), [&](const Diagnostic& a, const Diagnostic& b) {
        const bool own_a = a.file == file_, own_b = b.file == file_;
        if (own_a != own_b) return own_a;
        if (!own_a) return false;
        return a.line != b.line ? a.line < b.line : a.column < b.column;
    });
    if (dropped_ > 0) {
        diagnostics_.push_back({has_errors() ? Severity::error : Severity::warning, file_, 0, 0, "",
                                std::to_string(dropped_) + " more problems not shown", ""});
        dropped_ = 0;
    }
    return std::move(diagnostics_);
}

}  // namespace detail
}  // namespace mote::io
