#include "loading.hpp"

namespace mote::io::detail {

void report_payload(const ByteReader& in, DiagnosticSink& sink) {
    if (const auto& e = in.error()) {
        sink.error({}, e->path, e->rule + " (at byte " + std::to_string(e->offset) + ")", e->value);
    } else if (in.remaining() > 0) {
        sink.error({}, "",
                   "trailing bytes: the payload ends " + std::to_string(in.remaining()) + " bytes early (at byte " +
                       std::to_string(in.offset()) + ")",
                   "");
    }
}

void report_problems(const std::vector<Problem>& problems, DiagnosticSink& sink) {
    for (const Problem& p : problems) sink.error({}, p.path, p.rule, p.value);
}

}  // namespace mote::io::detail
