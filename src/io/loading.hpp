#pragma once
// Steps every loader shares.

#include <optional>
#include <string>
#include <string_view>

#include "mote/io/diagnostic.hpp"
#include "mote/validate.hpp"

#include "byte_io.hpp"
#include "diagnostic_sink.hpp"

namespace mote::io::detail {

/// The value unless errors were reported, and the diagnostics.
template <typename T>
Loaded<T> finish(DiagnosticSink& sink, std::optional<T> value, std::string_view generator = {}) {
    Loaded<T> loaded;
    if (!sink.has_errors()) loaded.value = std::move(value);
    loaded.diagnostics = sink.take();
    loaded.generator = generator;
    return loaded;
}

/// The first problem of a binary payload, if any; then trailing bytes.
void report_payload(const ByteReader& in, DiagnosticSink& sink);

/// validate() problems of a binary file (which has no lines to point at).
void report_problems(const std::vector<Problem>& problems, DiagnosticSink& sink);

}  // namespace mote::io::detail
