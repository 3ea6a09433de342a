#pragma once
// Collects the diagnostics of one file, capped at kMaxDiagnostics so that a
// file with a million bad values cannot flood memory or the terminal. The
// ones kept are the first in file order, whatever order they were found in
// (a reader reports a field's type, then validate() its range, then unknown
// fields): at most twice the cap is held, and cut back to the first ones.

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
    struct Kept {
        Diagnostic diagnostic;
        std::size_t order;  // when it was added: ties and other files' keep it
    };
    void push(Diagnostic d);
    bool before(const Kept& a, const Kept& b) const;
    void keep_first(std::size_t n);

    std::string file_;
    std::vector<Kept> diagnostics_;
    std::size_t added_ = 0;
    std::size_t errors_ = 0;
    std::size_t dropped_ = 0;
};

}  // namespace mote::io::detail
