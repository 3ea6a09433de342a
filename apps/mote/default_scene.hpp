#pragma once
// The scene `mote run` plays when it is given none: a fountain whose particles
// fall back into a box and bounce off its walls and each other.

#include <memory>
#include <string>
#include <vector>

#include "mote/mote.hpp"

namespace mote::cli {

struct NamedEmitter {
    std::string name;
    std::shared_ptr<EmitterDesc> desc;
    Transform transform;
};

struct BuiltinScene {
    WorldDesc world;
    std::vector<NamedEmitter> emitters;
};

BuiltinScene default_scene();

}  // namespace mote::cli
