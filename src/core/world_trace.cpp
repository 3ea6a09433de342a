// The world's profiler trace (mote/trace.hpp): the slices of a traced update,
// made on the step's thread after the update from what its jobs left in
// their own instances' and groups' marks (trace_marks.hpp), so no two
// threads ever write one buffer.
//
// An emitter's phases interleave substep by substep, and a slice per lap
// would be thousands per update: a phase's slice is its summed time in the
// update, and the phases follow each other in pipeline order from the
// emitter's start, as the editor's profiler adds them up. An emitter alone
// lapped its timer from its start to its end, so its phases fill its update
// exactly. The members of a collision group overlap (they prepare one after
// the other, move together, finish one after the other): their slices
// follow each other from the group's start, shrunk to fit in it if the
// shared passes' split made them longer.

#include <algorithm>

#include "world_impl.hpp"

namespace mote {

std::string_view to_string(TraceKind kind) {
    switch (kind) {
        case TraceKind::step: return "step";
        case TraceKind::update: return "update";
        case TraceKind::schedule: return "schedule";
        case TraceKind::jobs: return "jobs";
        case TraceKind::group: return "group";
        case TraceKind::emitter: return "emitter";
        case TraceKind::phase: return "phase";
        case TraceKind::colliders: return "colliders";
    }
    return "?";
}

std::string_view to_string(TracePhase phase) {
    switch (phase) {
        case TracePhase::spawn: return "spawn";
        case TracePhase::integrate: return "integrate";
        case TracePhase::collide: return "collide";
        case TracePhase::boundary: return "boundary";
        case TracePhase::compact: return "compact";
        case TracePhase::stats: return "stats";
    }
    return "?";
}

namespace {

std::uint32_t group_of(const detail::EmitterInstance& instance) {
    return instance.has_active ? instance.active.physics.collider.collision_group : 0;
}

// The phases follow each other from the emitter's start; the emitter ends
// exactly where its last phase does (the same sums in the same order), and
// that end is returned, for the next member of a group to start at.
double add_emitter(TraceRecorder& trace, TraceSlice slice, const PhaseTimes& p, double scale) {
    const double phases[kTracePhaseCount] = {p.spawn_ms,    p.integrate_ms, p.collide_ms,
                                             p.boundary_ms, p.compact_ms,   p.stats_ms};
    double end = slice.start_us;
    for (double ms : phases) end += ms * 1000.0 * scale;
    slice.kind = TraceKind::emitter;
    slice.duration_us = end - slice.start_us;
    trace.add(slice);
    slice.kind = TraceKind::phase;
    for (std::size_t k = 0; k < kTracePhaseCount; ++k) {
        slice.phase = static_cast<TracePhase>(k);
        slice.duration_us = phases[k] * 1000.0 * scale;
        trace.add(slice);
        slice.start_us += slice.duration_us;
    }
    return end;
}

}  // namespace

void World::Impl::record_slice(TraceKind kind, Clock::time_point start, Clock::time_point end) {
    TraceSlice slice;
    slice.kind = kind;
    slice.step = trace->steps();
    slice.update = trace->updates();
    slice.start_us = trace->since_start_us(start);
    slice.duration_us = std::max(0.0, trace->since_start_us(end) - slice.start_us);
    trace->add(slice);
}

void World::Impl::record_update(const UpdateTimes& times) {
    record_slice(TraceKind::update, times.start, times.end);
    record_slice(TraceKind::schedule, times.start, times.scheduled);
    if (times.jobs) record_slice(TraceKind::jobs, times.jobs_start, times.jobs_end);

    TraceSlice slice;
    slice.step = trace->steps();
    slice.update = trace->updates();
    for (const std::unique_ptr<detail::CollisionGroup>& g : groups) {
        detail::TraceSpan& span = g->trace;
        if (!span.recorded) continue;
        slice.kind = TraceKind::group;
        slice.group = g->id;
        slice.thread = span.worker;
        slice.start_us = trace->since_start_us(span.start);
        slice.duration_us = std::max(0.0, trace->since_start_us(span.end) - slice.start_us);
        trace->add(slice);
        double members_us = 0.0;
        for (const detail::EmitterInstance* m : g->members) {
            if (m->trace.recorded) members_us += m->trace.phases.total_ms() * 1000.0;
        }
        span.cursor_us = slice.start_us;
        span.scale = members_us > slice.duration_us ? slice.duration_us / members_us : 1.0;
    }
    slice.group = 0;
    for (std::uint32_t index : order) {
        detail::EmitterInstance& e = *slots[index].instance;
        detail::TraceMark& mark = e.trace;
        if (!mark.recorded) continue;
        mark.recorded = false;
        slice.emitter = {index, slots[index].generation};
        slice.thread = mark.worker;
        slice.start_us = trace->since_start_us(mark.start);
        const std::uint32_t id = group_of(e);
        const auto g = std::find_if(groups.begin(), groups.end(), [id](const auto& each) { return each->id == id; });
        if (id != 0 && g != groups.end() && (*g)->trace.recorded) {
            detail::TraceSpan& span = (*g)->trace;
            slice.start_us = span.cursor_us;
            span.cursor_us = add_emitter(*trace, slice, mark.phases, span.scale);
        } else {
            add_emitter(*trace, slice, mark.phases, 1.0);
        }
    }
    for (const std::unique_ptr<detail::CollisionGroup>& g : groups) g->trace.recorded = false;
    trace->count_update();
}

void World::start_trace(TraceRecorder& recorder) {
    Impl& w = *impl_;
    for (std::uint32_t index : w.order) w.slots[index].instance->trace.recorded = false;
    for (const std::unique_ptr<detail::CollisionGroup>& g : w.groups) g->trace.recorded = false;
    recorder.begin(Impl::Clock::now());
    w.trace = &recorder;
}

void World::stop_trace() { impl_->trace = nullptr; }

bool World::tracing() const { return impl_->trace != nullptr; }

}  // namespace mote
