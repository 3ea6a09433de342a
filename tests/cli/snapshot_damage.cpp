// mote_snapshot_damage IN OUT DAMAGE: writes IN's snapshot to OUT with one
// impossible thing in it, so that the CLI tests can check what `mote run
// --resume`, `validate` and `info` make of a file no run could have written.
// The damage is applied to the decoded snapshot and encoded again, so the
// file itself is well formed (header, sizes, CRC): only validation can refuse it.

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>

#include "mote/io/snapshot_file.hpp"

namespace {

using namespace mote;

bool damage(io::Snapshot& s, const std::string& kind) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    if (s.state.emitters.empty() || s.state.emitters[0].particles.x.size() < 18) return false;
    EmitterState& e = s.state.emitters[0];
    if (kind == "more_states") {
        s.state.emitters.push_back(e);
    } else if (kind == "fewer_states") {
        s.scene.emitters.push_back(s.scene.emitters[0]);
    } else if (kind == "nan_x") {
        e.particles.x[17] = nan;
    } else if (kind == "over_max") {
        e.active.spawning.max_particles = static_cast<std::uint32_t>(e.particles.x.size() - 1);
    } else if (kind == "nan_time") {
        s.time = std::numeric_limits<double>::quiet_NaN();
    } else {
        return false;
    }
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 4) {
        std::fprintf(stderr, "usage: %s IN OUT more_states|fewer_states|nan_x|over_max|nan_time\n", argv[0]);
        return 2;
    }
    io::ReadOptions unchecked;
    unchecked.validate = false;
    io::Loaded<io::Snapshot> loaded = io::load_snapshot(argv[1], unchecked);
    if (!loaded.ok()) {
        std::fprintf(stderr, "%s\n", loaded.report().c_str());
        return 1;
    }
    if (!damage(*loaded.value, argv[3])) {
        std::fprintf(stderr, "%s: cannot apply %s to this snapshot\n", argv[0], argv[3]);
        return 2;
    }
    const io::SaveResult saved = io::save_snapshot(argv[2], *loaded.value);
    if (!saved.ok()) {
        std::fprintf(stderr, "%s\n", saved.error.c_str());
        return 1;
    }
    return 0;
}
