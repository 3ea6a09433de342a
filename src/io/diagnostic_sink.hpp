#pragma once
// Collects the diagnostics of one file, capped at kMaxDiagnostics so that a
// file with a million bad values cannot flood memory or the terminal.

#include <cstdint>
#include <string>
#include <vector>

#include "mote/io/diagnostic.hpp"

namespace mote::io::detail {

// 32 bits each: files are at most kMaxJsonBytes, and a position is kept for
// every value of a file.
struct Position {
    std::uint32_t line = 0;    // 1-based; 0 when unknown
    std::uint32_t column = 0;  // 1-based, in code points
};

class DiagnosticSink {
public:
    explicit DiagnosticSink(std::string file) : file_(std::move(file)) {}

    const std::string& file() const { return file_; }
    void add(Severity severity, Position at, std::string path, std::string rule, std::string value = {});
    void error(Position at, std::string path, std::string rule, std::string value = {}) {
        add(Severity::error, at, std::move(path), std::move(rule), std::move(value));
    }
    void warning(Position at, std::string path, std::string rule, std::string value = {}) {
        add(Severity::warning, at, std::move(path), std::move(rule), std::move(value));
    }
    /// Diagnostics made elsewhere (a file this one refers to).
    void append(const std::vector<Diagnostic>& diagnostics);
    bool has_errors() const { return errors_ > 0; }
    /// Everything collected, plus one line saying how many were left out.
    std::vector<Diagnostic> take();

private:
    void push(Diagnostic d);

    std::string file_;
    std::vector<Diagnostic> diagnostics_;
    std::size_t errors_ = 0;
    std::size_t dropped_ = 0;
};

}  // namespace mote::io::detail
