// intermittent.scene.json: two flows gated by intervals, one on/off and one
// a custom pattern: particles appear only while a window is on.

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "scene_run.hpp"

namespace mote::scenes_test {
namespace {

/// The on/off durations of an interval, on first.
std::vector<double> pattern(const SpawnInterval& interval) {
    if (interval.mode == IntervalMode::intermittent) return {interval.on, interval.off};
    return {interval.durations.begin(), interval.durations.end()};
}

/// Whether spawning is allowed at emitter time t: the pattern restarts with
/// every cycle, starting `offset` into itself (docs/physics.md, Spawning).
bool is_on(const EmitterDesc& d, double t) {
    const std::vector<double> windows = pattern(d.spawning.interval);
    double period = 0.0;
    for (double w : windows) period += w;
    double phase = std::fmod(std::fmod(t, d.playback.duration) + d.spawning.interval.offset, period);
    for (std::size_t k = 0; k < windows.size(); ++k) {
        if (phase < windows[k]) return k % 2 == 0;
        phase -= windows[k];
    }
    return false;
}

/// Seconds of [from, to) that are on, sampled finely (the windows are
/// multiples of a millisecond, the steps 1/60 s).
double on_time(const EmitterDesc& d, double from, double to) {
    constexpr int kSamples = 2000;
    int on = 0;
    for (int k = 0; k < kSamples; ++k) on += is_on(d, from + (to - from) * (k + 0.5) / kSamples) ? 1 : 0;
    return (to - from) * on / kSamples;
}

void check_gated(const char* name) {
    SCOPED_TRACE(name);
    const std::unique_ptr<SceneRun> run = SceneRun::load("intermittent.scene.json");
    ASSERT_TRUE(run);
    const EmitterDesc& d = *run->emitter(name).emitter;
    ASSERT_EQ(d.spawning.mode, SpawnMode::flow);
    ASSERT_NE(d.spawning.interval.mode, IntervalMode::none);
    const double rate = d.spawning.rate;

    double owed = 0.0;  // particles the on time so far is worth
    int off_frames = 0, on_frames = 0;
    while (run->frame() < 420) {  // past the first cycle, so the pattern's restart is seen
        const double from = run->stats(name).total_time;
        run->step();
        const EmitterStats& s = run->stats(name);
        ASSERT_EQ(count_non_finite(run->particles(name)), 0u);
        const double on = on_time(d, from, s.total_time);
        owed += rate * on;
        if (on == 0.0) {
            ASSERT_EQ(s.spawned, 0u) << "spawned in an off window at frame " << run->frame();
            ++off_frames;
        } else {
            ++on_frames;
        }
        // Each on window spawns its rate, give or take the particle the
        // sampled window edges may shift.
        ASSERT_NEAR(static_cast<double>(s.total_spawned), owed, 1.0 + rate * 1e-3) << "frame " << run->frame();
    }
    EXPECT_GT(off_frames, 100);
    EXPECT_GT(on_frames, 100);
}

TEST(Intermittent, OnOffFlowSpawnsOnlyInItsOnWindows) { check_gated("geyser"); }
TEST(Intermittent, CustomPatternSpawnsOnlyInItsOnWindows) { check_gated("morse"); }

}  // namespace
}  // namespace mote::scenes_test
