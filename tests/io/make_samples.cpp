// Writes the sample files of the current version into a folder:
//   mote_io_make_samples tests/data/v1
// Run once when a version is introduced; never to rewrite an old version's.

#include <cstdio>
#include <filesystem>

#include "mote/io/emitter_file.hpp"
#include "mote/io/look_file.hpp"
#include "mote/io/scene_file.hpp"
#include "mote/io/snapshot_file.hpp"

#include "samples.hpp"

int main(int argc, char** argv) {
    using namespace mote;
    using namespace mote::io;
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s <folder>\n", argv[0]);
        return 2;
    }
    const std::filesystem::path folder = argv[1];
    std::filesystem::create_directories(folder);
    const SceneDesc scene = testing::sample_scene();
    BuiltWorld built = build_world(scene);
    if (!built.problems.empty()) {
        std::fprintf(stderr, "%s\n", built.problems[0].message().c_str());
        return 1;
    }
    built.world.play();
    double time = 0.0;
    for (int f = 0; f < testing::kSampleSnapshotFrames; ++f) {
        apply_motion(built.world, scene, built.ids, time);
        apply_collider_motion(built.world, scene, built.colliders, time + 1.0 / 60.0);
        built.world.step(1.0f / 60.0f);
        time += 1.0 / 60.0;
    }
    built.world.set_collider_transform(built.colliders[1], testing::kSampleMovedPost);  // version 4 keeps it
    // Version 6: a look file, and an emitter file naming it by path.
    const EmitterFile look_sparks{std::make_shared<EmitterDesc>(testing::sample_sparks()),
                                  std::make_shared<render::RenderDesc>(testing::sample_look()),
                                  testing::kSampleLookPath};
    const SaveResult results[] = {
        save_look(folder / "showcase.look.json", testing::sample_look()),
        save_look(folder / "showcase.look.bin", testing::sample_look(), Format::binary),
        save_emitter(folder / "look_sparks.emitter.json", look_sparks),
        save_emitter(folder / "look_sparks.emitter.bin", look_sparks, Format::binary),
        save_emitter(folder / "fountain.emitter.json", testing::sample_fountain()),
        save_emitter(folder / "sparks.emitter.json", testing::sample_sparks()),
        save_emitter(folder / "fountain.emitter.bin", testing::sample_fountain(), Format::binary),
        save_scene(folder / "showcase.scene.json", scene),
        save_scene(folder / "showcase.scene.bin", scene, Format::binary),
        save_snapshot(folder / "showcase.snapshot.bin", take_snapshot(scene, built.world, time)),
    };
    for (const SaveResult& r : results) {
        if (!r.ok()) {
            std::fprintf(stderr, "%s\n", r.error.c_str());
            return 1;
        }
    }
    return 0;
}
