#include "profiler.hpp"

#include "mote/world.hpp"

namespace mote::editor {

Profiler::Profiler(std::size_t capacity) : ring_(capacity == 0 ? 1 : capacity) {}

void Profiler::record(const World& world, double step_ms) {
    FrameSample sample;
    sample.step_ms = step_ms;
    last_events_.clear();
    for (const EmitterId id : world.emitters()) {
        const EmitterEvents e = world.events(id);
        last_events_.push_back({static_cast<std::uint32_t>(e.hits.size()), static_cast<std::uint32_t>(e.deaths.size()),
                                static_cast<std::uint32_t>(e.triggers.size()),
                                e.hits_dropped + e.deaths_dropped + e.triggers_dropped});
        const EmitterStats& s = world.stats(id);
        sample.phases.spawn_ms += s.phases.spawn_ms;
        sample.phases.integrate_ms += s.phases.integrate_ms;
        sample.phases.collide_ms += s.phases.collide_ms;
        sample.phases.boundary_ms += s.phases.boundary_ms;
        sample.phases.compact_ms += s.phases.compact_ms;
        sample.phases.stats_ms += s.phases.stats_ms;
        sample.alive += s.alive;
        sample.collisions += s.inter_collisions;
    }
    record(sample);
}

void Profiler::record(const FrameSample& sample) {
    ring_[next_] = sample;
    next_ = (next_ + 1) % ring_.size();
    if (count_ < ring_.size()) ++count_;
}

void Profiler::clear() {
    last_events_.clear();
    next_ = 0;
    count_ = 0;
}

const FrameSample& Profiler::at(std::size_t i) const {
    const std::size_t oldest = count_ < ring_.size() ? 0 : next_;
    return ring_[(oldest + i) % ring_.size()];
}

}  // namespace mote::editor
