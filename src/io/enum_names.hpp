#pragma once
// The names files give each enumerator: the C++ enumerator's name. Every
// enum Mote stores counts from 0 in declaration order, so the enumerator's
// value is its index here; a binary file stores that index in one byte.

#include <array>
#include <string_view>

#include "mote/emitter_desc.hpp"
#include "mote/render/render_desc.hpp"
#include "mote/render/view_desc.hpp"
#include "mote/scene.hpp"
#include "mote/stats.hpp"
#include "mote/world.hpp"

namespace mote::io::detail {

template <typename E>
struct EnumNames;  // static constexpr std::array<std::string_view, N> names;

#define MOTE_ENUM_NAMES(Type, ...)                                                                                     \
    template <>                                                                                                        \
    struct EnumNames<Type> {                                                                                           \
        static constexpr std::array<std::string_view, std::size(std::initializer_list<std::string_view>{__VA_ARGS__})> \
            names{__VA_ARGS__};                                                                                        \
    };

MOTE_ENUM_NAMES(SpawnMode, "single", "burst", "flow")
MOTE_ENUM_NAMES(IntervalMode, "none", "intermittent", "custom")
MOTE_ENUM_NAMES(Lifetime::Mode, "infinite", "fixed", "random")
MOTE_ENUM_NAMES(ShapeType, "point", "circle", "ring", "sphere", "hollow_sphere", "box", "cone", "line", "mesh")
MOTE_ENUM_NAMES(EmitFrom, "volume", "surface", "edge")
MOTE_ENUM_NAMES(InitialVelocity::Mode, "none", "fixed", "per_axis", "along_shape")
MOTE_ENUM_NAMES(SimulationSpace, "local", "global")
MOTE_ENUM_NAMES(ForceMode, "none", "gravity", "wind", "gravity_and_wind")
MOTE_ENUM_NAMES(BoundaryType, "none", "plane", "sphere", "box")
MOTE_ENUM_NAMES(BoundaryEffect, "contain", "kill")
MOTE_ENUM_NAMES(ColliderType, "none", "point", "sphere")
MOTE_ENUM_NAMES(ColliderShape, "plane", "sphere", "box", "capsule", "heightfield", "mesh")
MOTE_ENUM_NAMES(VolumeKind, "kill", "trigger")
MOTE_ENUM_NAMES(VolumeShape, "sphere", "box", "capsule")
MOTE_ENUM_NAMES(ForceFieldKind, "directional", "vortex", "attractor", "turbulence", "drag")
MOTE_ENUM_NAMES(FieldVolume, "everywhere", "sphere", "box", "capsule")
MOTE_ENUM_NAMES(FieldFalloff, "none", "linear", "smooth")
MOTE_ENUM_NAMES(SubEmitterTrigger, "birth", "death", "collision")
MOTE_ENUM_NAMES(FloatValue::Mode, "fixed", "random")
MOTE_ENUM_NAMES(UpdateMode, "engine_par", "fixed_update", "fixed_time_step")
MOTE_ENUM_NAMES(BoundsMethod, "exact", "max_distance")
MOTE_ENUM_NAMES(SolverKind, "reference", "grid")
MOTE_ENUM_NAMES(CollisionScheme, "gauss_seidel", "jacobi")
MOTE_ENUM_NAMES(ParentMotion::Type, "none", "circle", "line")
MOTE_ENUM_NAMES(PlaybackState, "stopped", "playing", "paused")
MOTE_ENUM_NAMES(render::ParticleShape, "quad", "cube", "sphere", "mesh")
MOTE_ENUM_NAMES(render::Orientation, "billboard", "emitter", "custom", "velocity")
MOTE_ENUM_NAMES(render::Blending, "additive", "alpha")
MOTE_ENUM_NAMES(render::Driver, "constant", "lifetime", "distance", "speed")
MOTE_ENUM_NAMES(render::ColorSource, "gradient", "curve")
MOTE_ENUM_NAMES(render::TextureDesc::Kind, "soft_round", "png")
MOTE_ENUM_NAMES(render::LightMode, "none", "emitter", "per_particle", "unique")
MOTE_ENUM_NAMES(render::LightColor, "fixed", "particle", "random")
MOTE_ENUM_NAMES(render::MeshNormals, "file", "smooth", "flat")
MOTE_ENUM_NAMES(render::FlipbookMode, "lifetime", "speed", "random", "fps")
MOTE_ENUM_NAMES(render::ToneMap, "clamp", "reinhard", "aces")
MOTE_ENUM_NAMES(render::TrailMode, "none", "trail", "ribbon")

#undef MOTE_ENUM_NAMES

template <typename E>
concept NamedEnum = requires {
    EnumNames<E>::names;
};

template <NamedEnum E>
constexpr std::size_t enum_count() {
    return EnumNames<E>::names.size();
}

template <NamedEnum E>
constexpr std::string_view enum_name(E value) {
    const auto index = static_cast<std::size_t>(value);
    return index < enum_count<E>() ? EnumNames<E>::names[index] : std::string_view{};
}

/// "\"single\", \"burst\", \"flow\"" for messages.
template <NamedEnum E>
std::string enum_choices() {
    std::string text;
    for (std::string_view name : EnumNames<E>::names) {
        if (!text.empty()) text += ", ";
        text += '"';
        text += name;
        text += '"';
    }
    return text;
}

}  // namespace mote::io::detail
