// The Chrome trace event format (the "JSON Array/Object Format" of the
// Trace Event Format document), written by hand: a long run's trace has
// millions of events, too many to build as a JSON tree first. Names go
// through nlohmann for their escaping.

#include "mote/io/trace_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include <nlohmann/json.hpp>

namespace mote::io {
namespace {

std::uint32_t tid_of(const TraceSlice& s) { return s.thread == kTraceStepThread ? 0 : s.thread + 1; }

std::string quoted(const std::string& text) { return nlohmann::json(text).dump(); }

std::string id_text(EmitterId id) { return std::to_string(id.index) + ":" + std::to_string(id.generation); }

// Whole nanoseconds: a child that ends at or before its parent still does
// once both ends are rounded, as "dur" is the rounded end less the rounded start.
// (A host's own slices could start before the recorder: they start at 0.)
long long nanoseconds(double us) { return us > 0.0 ? std::llround(us * 1000.0) : 0; }

void put_us(std::string& out, long long ns) {
    char text[32];
    std::snprintf(text, sizeof text, "%lld.%03lld", ns / 1000, ns % 1000);
    out += text;
}

class Writer {
public:
    explicit Writer(const TraceNames& names) : names_(names) {}

    void metadata(const char* what, std::uint32_t tid, const std::string& arg_name, const std::string& value) {
        begin();
        out_ += R"({"name":")";
        out_ += what;
        out_ +=
            R"(","ph":"M","pid":1,"tid":)" + std::to_string(tid) + R"(,"args":{")" + arg_name + "\":" + value + "}}";
    }

    void slice(const TraceSlice& s) {
        const long long start = nanoseconds(s.start_us);
        const long long end = std::max(start, nanoseconds(s.start_us + s.duration_us));
        begin();
        out_ += R"({"name":)" + quoted(name_of(s));
        out_ += R"(,"cat":")";
        out_ += to_string(s.kind);
        out_ += R"(","ph":"X","ts":)";
        put_us(out_, start);
        out_ += ",\"dur\":";
        put_us(out_, end - start);
        out_ += R"(,"pid":1,"tid":)" + std::to_string(tid_of(s));
        out_ += R"(,"args":{"step":)" + std::to_string(s.step);
        if (s.kind != TraceKind::step && s.kind != TraceKind::colliders) {
            out_ += ",\"update\":" + std::to_string(s.update);
        }
        if (s.kind == TraceKind::emitter || s.kind == TraceKind::phase) {
            out_ += ",\"emitter\":" + quoted(emitter_name(s.emitter));
            out_ += ",\"id\":\"" + id_text(s.emitter) + "\"";
        }
        if (s.kind == TraceKind::group) out_ += ",\"group\":" + std::to_string(s.group);
        out_ += "}}";
    }

    std::string finish() {
        out_ += "\n],\"displayTimeUnit\":\"ms\"}\n";
        return std::move(out_);
    }

private:
    void begin() {
        out_ += first_ ? "\n" : ",\n";
        first_ = false;
    }

    std::string emitter_name(EmitterId id) const {
        for (const auto& [named, name] : names_) {
            if (named == id) return name;
        }
        return "emitter " + id_text(id);
    }

    std::string name_of(const TraceSlice& s) const {
        switch (s.kind) {
            case TraceKind::emitter: return emitter_name(s.emitter);
            case TraceKind::phase: return std::string(to_string(s.phase));
            case TraceKind::group: return "group " + std::to_string(s.group);
            case TraceKind::jobs: return "small jobs";
            default: return std::string(to_string(s.kind));
        }
    }

    const TraceNames& names_;
    std::string out_ = R"({"traceEvents":[)";
    bool first_ = true;
};

}  // namespace

std::string trace_json(std::span<const TraceSlice> slices, const TraceNames& names) {
    std::vector<std::size_t> order(slices.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        const TraceSlice &x = slices[a], &y = slices[b];
        if (tid_of(x) != tid_of(y)) return tid_of(x) < tid_of(y);
        if (x.start_us != y.start_us) return x.start_us < y.start_us;
        return x.duration_us > y.duration_us;
    });
    Writer writer(names);
    writer.metadata("process_name", 0, "name", quoted("mote"));
    std::vector<std::uint32_t> tids;
    for (const TraceSlice& s : slices) tids.push_back(tid_of(s));
    std::sort(tids.begin(), tids.end());
    tids.erase(std::unique(tids.begin(), tids.end()), tids.end());
    for (std::uint32_t tid : tids) {
        writer.metadata("thread_name", tid, "name",
                        quoted(tid == 0 ? std::string("World::step") : "worker " + std::to_string(tid - 1)));
        writer.metadata("thread_sort_index", tid, "sort_index", std::to_string(tid));
    }
    for (std::size_t k : order) writer.slice(slices[k]);
    return writer.finish();
}

SaveResult save_trace(const std::filesystem::path& path, std::span<const TraceSlice> slices, const TraceNames& names) {
    return save_file(path, trace_json(slices, names));
}

}  // namespace mote::io
