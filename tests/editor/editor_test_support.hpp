#pragma once
// Shared by the editor's tests: a scratch folder, and small scenes.

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "../io/temp_folder.hpp"
#include "editor.hpp"

namespace mote::editor::test {

inline std::filesystem::path source_path(const std::string& relative) {
    return std::filesystem::path(MOTE_SOURCE_DIR) / relative;
}

/// A folder of its own for each test, removed after it; its files read and
/// written whole (shared with the io tests).
using ScratchFolder = io::testing::TempFolder;
using io::testing::read_text;
using io::testing::write_text;

/// A small emitter that spawns at once: a steady flow with sphere colliders
/// that collide with each other, in a box.
inline EmitterDesc small_emitter(float rate = 200.0f) {
    EmitterDesc desc;
    desc.spawning.rate = rate;
    desc.spawning.max_particles = 400;
    desc.physics.collider.type = ColliderType::sphere;
    desc.physics.collider.radius = FloatValue::fixed(0.05f);
    desc.physics.boundary.type = BoundaryType::box;
    return desc;
}

/// An editor with two instances ("a" and "b") of small emitters.
inline Editor two_instance_editor() {
    Editor editor;
    editor.create("a", small_emitter(), render::RenderDesc{});
    editor.create("b", small_emitter(300.0f), render::RenderDesc{});
    return editor;
}

}  // namespace mote::editor::test
