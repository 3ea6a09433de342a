#pragma once
// Shared by the editor's tests: a scratch folder, and small scenes.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "editor.hpp"

namespace mote::editor::test {

inline std::filesystem::path source_path(const std::string& relative) {
    return std::filesystem::path(MOTE_SOURCE_DIR) / relative;
}

/// A folder of its own for each test, removed after it.
class ScratchFolder {
public:
    ScratchFolder() {
        const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
        path_ = std::filesystem::temp_directory_path() /
                ("mote_editor_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" +
                 std::to_string(std::random_device{}()));
        std::filesystem::create_directories(path_);
    }
    ~ScratchFolder() {
        std::error_code ignored;
        std::filesystem::remove_all(path_, ignored);
    }
    const std::filesystem::path& path() const { return path_; }
    std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

private:
    std::filesystem::path path_;
};

inline std::string read_text(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

inline void write_text(const std::filesystem::path& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << text;
}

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
