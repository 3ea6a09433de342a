#include "mote/io/diagnostic.hpp"

#include <algorithm>

#include "mote/io/limits.hpp"

#include "diagnostic_sink.hpp"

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
    diagnostics_.push_back({std::move(d), added_++});
    if (diagnostics_.size() >= 2 * kMaxDiagnostics) keep_first(kMaxDiagnostics);
}

// File order: this file's by position, then those of the files it refers to
// as they came.
bool DiagnosticSink::before(const Kept& a, const Kept& b) const {
    const bool own_a = a.diagnostic.file == file_, own_b = b.diagnostic.file == file_;
    if (own_a != own_b) return own_a;
    if (own_a && a.diagnostic.line != b.diagnostic.line) return a.diagnostic.line < b.diagnostic.line;
    if (own_a && a.diagnostic.column != b.diagnostic.column) return a.diagnostic.column < b.diagnostic.column;
    return a.order < b.order;
}

void DiagnosticSink::keep_first(std::size_t n) {
    const auto less = [this](const Kept& a, const Kept& b) { return before(a, b); };
    if (diagnostics_.size() > n) {
        std::nth_element(diagnostics_.begin(), diagnostics_.begin() + static_cast<std::ptrdiff_t>(n),
                         diagnostics_.end(), less);
        dropped_ += diagnostics_.size() - n;
        diagnostics_.resize(n);
    }
    std::sort(diagnostics_.begin(), diagnostics_.end(), less);
}

std::vector<Diagnostic> DiagnosticSink::take() {
    keep_first(kMaxDiagnostics);
    std::vector<Diagnostic> out;
    out.reserve(diagnostics_.size() + 1);
    for (Kept& k : diagnostics_) out.push_back(std::move(k.diagnostic));
    diagnostics_.clear();
    if (dropped_ > 0) {
        out.push_back({has_errors() ? Severity::error : Severity::warning, file_, 0, 0, "",
                       std::to_string(dropped_) + " more problems not shown", ""});
        dropped_ = 0;
    }
    return out;
}

}  // namespace detail
}  // namespace mote::io
