#pragma once
/// The last seconds of frames, for the profiler's graphs: per-phase
/// milliseconds summed over the instances, particles alive, and the whole
/// step. A fixed ring, so a long session uses no more memory.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "mote/stats.hpp"

namespace mote {
class World;
}

namespace mote::editor {

struct FrameSample {
    PhaseTimes phases;             ///< summed over the instances (unit: ms)
    double step_ms = 0.0;          ///< wall time of the frame's simulation (unit: ms)
    std::uint32_t alive = 0;       ///< particles alive, all instances
    std::uint32_t collisions = 0;  ///< inter-collision pairs, all instances
};

/// One instance's gameplay events (mote/events.hpp) in the last step.
struct EventCounts {
    std::uint32_t hits = 0, deaths = 0, triggers = 0;
    std::uint32_t dropped = 0;  ///< over the emitter's events.capacity, all kinds
};

class Profiler {
public:
    explicit Profiler(std::size_t capacity = 600);
    /// A sample of `world` as it is after a frame that took `step_ms`.
    void record(const World& world, double step_ms);
    void record(const FrameSample& sample);
    void clear();

    std::size_t size() const { return count_; }
    std::size_t capacity() const { return ring_.size(); }
    /// The i-th oldest sample kept (0 .. size()-1).
    const FrameSample& at(std::size_t i) const;
    const FrameSample& latest() const { return at(count_ - 1); }
    /// Per instance, in the world's creation order: its events of the last
    /// step recorded from a World (only the last, unlike the ring).
    const std::vector<EventCounts>& last_events() const { return last_events_; }

    /// One value of every kept sample, oldest first, for ImGui::PlotLines.
    template <typename Field>
    std::vector<float> series(Field field) const {
        std::vector<float> values(count_);
        for (std::size_t i = 0; i < count_; ++i) values[i] = static_cast<float>(field(at(i)));
        return values;
    }

private:
    std::vector<FrameSample> ring_;
    std::vector<EventCounts> last_events_;
    std::size_t next_ = 0;
    std::size_t count_ = 0;
};

}  // namespace mote::editor
