// The trace file (mote/io/trace_file.hpp) is Chrome trace event JSON that
// Perfetto opens: a traced world's slices, every one a complete event with
// the required keys, threads named, "ts" never going back on a thread.

#include "mote/io/trace_file.hpp"

#include <cmath>
#include <map>
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "mote/trace.hpp"
#include "mote/world.hpp"

#include "temp_folder.hpp"

namespace mote::io {
namespace {

EmitterDesc spheres(std::uint64_t seed) {
    EmitterDesc d;
    d.seed = seed;
    d.spawning.rate = 300.0f;
    d.spawning.max_particles = 300;
    d.instantiation.velocity.mode = InitialVelocity::Mode::per_axis;
    d.physics.collider.type = ColliderType::sphere;
    d.physics.collider.inter_collisions = true;
    d.physics.collider.radius = FloatValue::random(0.02f, 0.04f);
    d.physics.boundary.type = BoundaryType::box;
    return d;
}

struct Traced {
    TraceRecorder recorder;
    TraceNames names;
    std::vector<EmitterId> ids;
};

// Three small emitters on two threads: slices on the step's thread and the workers.
Traced traced_run() {
    WorldDesc w;
    w.threads = 2;
    World world(w);
    Traced t;
    const char* names[] = {"fountain \"left\"", "fountain right", "unnamed"};
    for (int k = 0; k < 3; ++k) {
        t.ids.push_back(world.create_emitter(std::make_shared<EmitterDesc>(spheres(std::uint64_t(k) + 1))));
        world.play(t.ids.back());
        if (k < 2) t.names.push_back({t.ids.back(), names[k]});
    }
    world.start_trace(t.recorder);
    for (int k = 0; k < 5; ++k) world.step(2.0f / 60.0f);
    return t;
}

TEST(TraceFile, IsChromeTraceEventJson) {
    const Traced t = traced_run();
    const nlohmann::json file = nlohmann::json::parse(trace_json(t.recorder.slices(), t.names));
    ASSERT_TRUE(file.contains("traceEvents"));
    EXPECT_EQ(file.at("displayTimeUnit"), "ms");
    const nlohmann::json& events = file.at("traceEvents");
    std::map<int, double> last_ts;
    std::map<int, std::string> thread_names;
    std::set<std::string> emitters;
    std::size_t complete = 0;
    for (const nlohmann::json& e : events) {
        for (const char* key : {"name", "ph", "pid", "tid", "args"}) ASSERT_TRUE(e.contains(key)) << key << e.dump();
        const int tid = e.at("tid").get<int>();
        if (e.at("ph") == "M") {
            if (e.at("name") == "thread_name") thread_names[tid] = e.at("args").at("name").get<std::string>();
            continue;
        }
        ++complete;
        EXPECT_EQ(e.at("ph"), "X");
        for (const char* key : {"cat", "ts", "dur"}) ASSERT_TRUE(e.contains(key)) << key << e.dump();
        const double ts = e.at("ts").get<double>();
        EXPECT_GE(e.at("dur").get<double>(), 0.0);
        if (last_ts.count(tid) != 0) {
            EXPECT_GE(ts, last_ts[tid]) << "ts goes back on tid " << tid;
        }
        last_ts[tid] = ts;
        EXPECT_EQ(thread_names.count(tid), 1u) << "tid " << tid << " is named before its events";
        if (e.at("cat") == "emitter") emitters.insert(e.at("name").get<std::string>());
        if (e.at("cat") == "phase") {
            EXPECT_TRUE(e.at("args").contains("emitter"));
        }
    }
    EXPECT_EQ(complete, t.recorder.slices().size());
    EXPECT_EQ(thread_names.at(0), "World::step");
    EXPECT_GE(thread_names.size(), 2u) << "the workers are named";
    EXPECT_EQ(emitters, (std::set<std::string>{
                            "fountain \"left\"", "fountain right",
                            "emitter " + std::to_string(t.ids[2].index) + ":" + std::to_string(t.ids[2].generation)}));
}

// Rounded to nanoseconds, a phase still ends within its emitter.
TEST(TraceFile, ChildrenStayInsideTheirParents) {
    const Traced t = traced_run();
    const nlohmann::json file = nlohmann::json::parse(trace_json(t.recorder.slices(), t.names));
    std::map<std::pair<std::string, int>, std::pair<double, double>> emitter_span;  // (name, update)
    for (const nlohmann::json& e : file.at("traceEvents")) {
        if (e.at("ph") != "X" || e.at("cat") != "emitter") continue;
        const double ts = e.at("ts"), dur = e.at("dur");
        emitter_span[{e.at("name"), e.at("args").at("update")}] = {ts, ts + dur};
    }
    std::size_t phases = 0;
    for (const nlohmann::json& e : file.at("traceEvents")) {
        if (e.at("ph") != "X" || e.at("cat") != "phase") continue;
        const auto [begin, end] = emitter_span.at({e.at("args").at("emitter"), e.at("args").at("update")});
        const double ts = e.at("ts"), dur = e.at("dur");
        EXPECT_GE(ts, begin - 1e-9);
        EXPECT_LE(ts + dur, end + 1e-6);
        ++phases;
    }
    EXPECT_EQ(phases, 3u * 10u * kTracePhaseCount);
}

// On every thread, two slices are nested or apart, once rounded to the
// file's nanoseconds: the members of a collision group laid end to end in it
// too (as Perfetto needs them).
TEST(TraceFile, SlicesNestOnEveryThread) {
    World world;
    for (int k = 0; k < 3; ++k) {
        EmitterDesc d = spheres(std::uint64_t(k) + 7);
        d.physics.collider.collision_group = k < 2 ? 1 : 0;
        world.play(world.create_emitter(std::make_shared<EmitterDesc>(d)));
    }
    TraceRecorder recorder;
    world.start_trace(recorder);
    for (int k = 0; k < 120; ++k) world.step(1.0f / 60.0f);
    const nlohmann::json file = nlohmann::json::parse(trace_json(recorder.slices()));
    std::map<int, std::vector<std::pair<long long, long long>>> open;  // per tid: the ends of the enclosing slices
    std::size_t checked = 0;
    for (const nlohmann::json& e : file.at("traceEvents")) {
        if (e.at("ph") != "X") continue;
        const long long start = std::llround(e.at("ts").get<double>() * 1000.0);
        const long long end = start + std::llround(e.at("dur").get<double>() * 1000.0);
        std::vector<std::pair<long long, long long>>& stack = open[e.at("tid").get<int>()];
        while (!stack.empty() && stack.back().second <= start) stack.pop_back();
        if (!stack.empty()) {
            EXPECT_LE(end, stack.back().second) << e.dump() << " overlaps the slice around it";
        }
        stack.push_back({start, end});
        ++checked;
    }
    EXPECT_EQ(checked, recorder.slices().size());
}

TEST(TraceFile, SavesThroughTheSafePath) {
    const testing::TempFolder folder;
    const Traced t = traced_run();
    const auto file = folder.path() / "run.trace.json";
    ASSERT_TRUE(save_trace(file, t.recorder.slices(), t.names).ok());
    EXPECT_TRUE(nlohmann::json::accept(testing::read_text(file)));
    // A folder in the way is refused, not replaced.
    std::filesystem::create_directories(folder.path() / "dir");
    EXPECT_FALSE(save_trace(folder.path() / "dir", t.recorder.slices()).ok());
}

TEST(TraceFile, AnEmptyTraceIsStillAFile) {
    const nlohmann::json file = nlohmann::json::parse(trace_json({}));
    EXPECT_TRUE(file.at("traceEvents").is_array());
}

}  // namespace
}  // namespace mote::io
