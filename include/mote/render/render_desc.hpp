#pragma once
/// RenderDesc: how one emitter's particles look, as plain data. It sits beside
/// the EmitterDesc (the file format stores them side by side) but is separate
/// from it: the simulation never reads it, and a host with its own renderer
/// ignores it. Every field has a default that draws something visible;
/// docs/render.md lists units, defaults and ranges.
/// Units: metres, seconds; angles in radians; colours linear RGB.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "mote/math.hpp"
#include "mote/render/curve.hpp"
#include "mote/render/render_mesh.hpp"
#include "mote/validate.hpp"

namespace mote::render {

/// What each particle is drawn as.
enum class ParticleShape : std::uint8_t {
    quad,    ///< a textured square (a sprite)
    cube,    ///< an instanced unit cube mesh
    sphere,  ///< an instanced sphere mesh
    mesh,    ///< an instanced user mesh (MeshDesc: an OBJ, PLY or glTF file)
};

/// Which way a particle faces (thesis 5.2.1: billboard, the gameobject's
/// transform, or a custom direction; plus stretched along the velocity).
enum class Orientation : std::uint8_t {
    billboard,  ///< quads face the camera; meshes keep the world's axes
    emitter,    ///< the emitter transform's axes: quads lie in its x-y plane, facing its +z
    custom,     ///< +z turned to `OrientationDesc::direction` (world space)
    velocity,   ///< +y along the velocity, stretched by speed (quads turn about it to face the camera)
};

enum class Blending : std::uint8_t {
    additive,  ///< colours add up (fire, sparks, glow); no sorting needed
    alpha,     ///< "over" compositing, particles sorted back to front every frame
};

/// The parameter a colour or opacity follows.
enum class Driver : std::uint8_t {
    constant,  ///< the base value only
    lifetime,  ///< t = age / lifetime (0 at birth, 1 at death; 0 for infinite lifetimes)
    distance,  ///< t = distance from the emitter's position, mapped through `range`
    speed,     ///< t = speed, mapped through `range`
};

/// Maps a distance (m) or speed (m/s) to t: `from` gives 0, `to` gives 1,
/// clamped outside. `from` may be above `to` to reverse the mapping.
struct DriverRange {
    float from = 0.0f;  ///< (unit: m or m/s, finite)
    float to = 5.0f;    ///< (unit: m or m/s, finite, != from)
    bool operator==(const DriverRange&) const = default;
};

enum class ColorSource : std::uint8_t {
    gradient,  ///< the gradient's colour at t
    curve,     ///< the base colour times the curve's value at t
};

struct ColorDesc {
    Driver driver = Driver::constant;
    ColorSource source = ColorSource::gradient;  ///< used unless driver is constant
    vec3 base{1.0f, 0.85f, 0.55f};               ///< constant and curve (linear RGB, each >= 0)
    Gradient gradient;                           ///< gradient: colour over t
    Curve curve;                                 ///< curve: multiplier over t (values >= 0)
    DriverRange range;                           ///< distance and speed drivers
    bool operator==(const ColorDesc&) const = default;
};

/// opacity = base * curve(t), or 1 - that when inverted, clamped to [0, 1].
struct OpacityDesc {
    Driver driver = Driver::constant;
    float base = 1.0f;    ///< (0 .. 1)
    Curve curve;          ///< multiplier over t, ignored when driver is constant (values 0 .. 1)
    DriverRange range;    ///< distance and speed drivers
    bool invert = false;  ///< fade in where the curve would fade out
    bool operator==(const OpacityDesc&) const = default;
};

struct SizeDesc {
    /// Full size of a particle along its own x, y, z: quads use x and y, meshes
    /// all three. (unit: m, each > 0)
    vec3 scale{0.08f};
    /// Multiply the scale by the particle's collider diameter (2 r), so that
    /// spheres drawn match the simulated ones. Ignored for colliderless and
    /// point particles (radius 0).
    bool by_collider = false;
    Curve over_lifetime;  ///< multiplier over age / lifetime (values >= 0); empty: 1
    // Version 7:
    /// Per-axis multipliers over age / lifetime, times over_lifetime (values >= 0); empty: 1.
    Curve over_lifetime_x{}, over_lifetime_y{}, over_lifetime_z{};
    Curve by_speed{};           ///< multiplier over speed mapped through speed_range (values >= 0); empty: 1
    DriverRange speed_range{};  ///< by_speed: the speeds of t = 0 and t = 1
    bool operator==(const SizeDesc&) const = default;
};

struct OrientationDesc {
    Orientation mode = Orientation::billboard;
    vec3 direction{0.0f, 0.0f, 1.0f};  ///< custom: where +z points (world space, non-zero)
    /// velocity: extra length along the velocity per unit of speed (unit: s, >= 0).
    float stretch = 0.05f;
    /// Version 7: the axis a mesh particle spins about by its rotation angle
    /// (ParticleView::rotation), in its own frame (non-zero); quads spin in their plane.
    vec3 spin_axis{0.0f, 0.0f, 1.0f};
    /// Each particle spins about an axis of its own, from a hash of its spawn id (tumbling leaves).
    bool random_spin_axis = false;
    bool operator==(const OrientationDesc&) const = default;
};

/// Which frame of a flipbook a particle shows (Unity's texture sheet
/// animation, Niagara's SubUV).
enum class FlipbookMode : std::uint8_t {
    lifetime,  ///< age / lifetime runs through the frames `cycles` times
    speed,     ///< speed mapped through `range`: `from` gives the first frame, `to` the last
    random,    ///< one frame per particle, from a hash of its spawn id: the same all its life
    fps,       ///< `fps` frames per second of age, looping
};

/// A texture split into `columns` x `rows` equal frames, read left to right
/// and top to bottom. 1 x 1 (the default) is a plain texture.
struct FlipbookDesc {
    std::uint32_t columns = 1;      ///< frames across (1 .. kMaxFlipbookTiles)
    std::uint32_t rows = 1;         ///< frames down (1 .. kMaxFlipbookTiles)
    std::uint32_t frame_count = 0;  ///< frames used from the first; 0: all columns x rows (at most that)
    FlipbookMode mode = FlipbookMode::lifetime;
    float cycles = 1.0f;            ///< lifetime: times the frames play over one life (> 0)
    float fps = 24.0f;              ///< fps: frames per second (unit: 1/s, > 0)
    DriverRange range;              ///< speed: the speeds of the first and the last frame (unit: m/s)
    std::uint32_t start_frame = 0;  ///< added to the picked frame, wrapping (< the frames used)
    /// Cross-fade each frame into the next by how far the particle is between
    /// them (not for random, which has no "between").
    bool blend = false;
    bool operator==(const FlipbookDesc&) const = default;
};

inline constexpr std::uint32_t kMaxFlipbookTiles = 64;

struct TextureDesc {
    enum class Kind : std::uint8_t {
        soft_round,  ///< a procedural disc fading to its edge
        png,         ///< an image file; RGBA multiplies the particle's colour and opacity
    };
    Kind kind = Kind::soft_round;
    /// png: path to the file, relative to the working directory (a scene
    /// loader resolves it against the scene file first). Non-empty.
    std::string path;
    FlipbookDesc flipbook;  ///< frames of the texture (version 6)
    bool operator==(const TextureDesc&) const = default;
};

/// A user mesh drawn as each particle (shape mesh), lit as cubes and spheres
/// are. The file's axes are the particle's (+y up); its origin sits on the
/// particle.
struct MeshDesc {
    /// The mesh file (OBJ, PLY, glTF 2), relative to the folder of the file
    /// that names it (the working directory for a look built in code).
    /// Non-empty unless `geometry` was given directly.
    std::string path;
    MeshNormals normals = MeshNormals::file;
    /// Scale the mesh so the longest edge of its bounds is 1 before
    /// SizeDesc::scale: a 2 m file and a 2 cm file draw alike. Off, the
    /// file's units are metres at scale 1.
    bool fit_to_unit = true;
    /// The geometry `path` holds: io fills it when it reads the look (and
    /// binary files store it), a host gives it with make_render_mesh. Not
    /// a file field.
    std::shared_ptr<const RenderMesh> geometry;

    /// Equal fields, and geometry that is the same object or has the same content.
    bool operator==(const MeshDesc& other) const;
};

/// Particle lights light the ground plane (ViewDesc::ground) and lit meshes
/// (cube, sphere and user-mesh particles), diffuse and Blinn-Phong specular.
/// docs/render.md sets each mode against the thesis.
enum class LightMode : std::uint8_t {
    none,
    emitter,       ///< one light at the emitter's position plus `offset`
    per_particle,  ///< every particle a light of its own colour and intensity (fixed, its colour, or random)
    unique,        ///< every particle a light, all sharing one colour, intensity and specular
};

/// Where a per_particle light's colour comes from.
enum class LightColor : std::uint8_t {
    fixed,     ///< `color` for every light
    particle,  ///< the particle's own colour (ColorDesc at its age)
    random,    ///< per particle, between `color` and `color_max` (stable over its life)
};

/// Lights a frame can hold, all emitters together (the frame's light budget):
/// lights past it are dropped in emitter order and counted in
/// RenderStats::lights_dropped. The shaders read them from a buffer texture;
/// docs/render.md gives what it costs.
inline constexpr std::uint32_t kMaxLights = 4096;

/// A light contributes nothing beyond the distance where its brightest
/// channel, attenuated, falls below this (linear units): the shaders skip it.
inline constexpr float kLightCutoff = 1.0f / 256.0f;

/// Attenuation as in fixed-function OpenGL: intensity / (c + l d + q d^2).
struct Attenuation {
    float constant = 1.0f;   ///< (>= 0)
    float linear = 0.0f;     ///< (unit: 1/m, >= 0)
    float quadratic = 1.0f;  ///< (unit: 1/m^2, >= 0); not all three 0
    bool operator==(const Attenuation&) const = default;
};

struct LightDesc {
    LightMode mode = LightMode::none;
    vec3 color{1.0f, 0.8f, 0.5f};  ///< linear RGB (each >= 0); per_particle random: the interval's low end
    float intensity = 1.0f;        ///< (>= 0) scales the colour; per_particle random: the interval's low end
    Attenuation attenuation;
    vec3 offset{0.0f};  ///< emitter: from the emitter's position, its frame (unit: m)
    /// Blinn-Phong highlight strength, times the light's colour and
    /// intensity (>= 0; 0: diffuse only, as version 5 drew).
    float specular = 0.0f;
    float shininess = 32.0f;  ///< the highlight's exponent (1 .. 4096; larger is tighter)
    /// per_particle: where each light's colour comes from.
    LightColor color_source = LightColor::fixed;
    vec3 color_max{
        1.0f};  ///< per_particle random colour: the interval's high end (each >= 0, checked for per_particle)
    /// per_particle: intensity random per particle in [intensity, intensity_max].
    bool random_intensity = false;
    float intensity_max = 2.0f;  ///< (>= intensity)
    /// unique and per_particle: 0 makes every alive particle a light (the
    /// thesis); n > 0 draws at most n of them, evenly picked, each scaled by
    /// alive / drawn so the total light stays (1 .. kMaxLights).
    std::uint32_t subsample = 0;
    bool operator==(const LightDesc&) const = default;
};

/// Soft particles: a quad fades out where it comes within `distance` of what
/// was drawn behind it (the ground, mesh particles), instead of cutting a hard
/// line through it.
struct SoftParticlesDesc {
    bool enabled = false;
    float distance = 0.25f;  ///< depth over which the quad fades to nothing (unit: m, > 0)
    bool operator==(const SoftParticlesDesc&) const = default;
};

/// What a particle leaves behind it (docs/render.md, "Trails and ribbons").
enum class TrailMode : std::uint8_t {
    none,
    trail,   ///< each particle draws a strip through its own past positions
    ribbon,  ///< one strip joins the alive particles in spawn order
};

/// The most points a trail keeps (validate() enforces it).
inline constexpr std::uint32_t kMaxTrailPoints = 256;

/// Camera-facing strips: a trail behind every particle, or ribbons through the
/// particles in spawn order. The trail parameter u runs from 0 at the head (the
/// particle now; a ribbon's newest particle) to 1 at the tail (a point
/// max_time old; a ribbon's oldest particle).
struct TrailDesc {
    TrailMode mode = TrailMode::none;
    /// trail: the most points a trail keeps, the particle's own position
    /// included (2 .. kMaxTrailPoints).
    std::uint32_t max_points = 32;
    float max_time = 0.5f;       ///< trail: how long a point is kept: the trail's length in time (unit: s, > 0)
    float min_distance = 0.02f;  ///< trail: a new point once the particle moved this far from the last (unit: m, >= 0)
    /// trail: points are kept in the world, so a local-space emitter that moves
    /// leaves its trails behind; false keeps them in the emitter's frame.
    bool world_space = true;
    float width = 0.05f;        ///< full width at the head (unit: m, > 0)
    Curve width_over_trail;     ///< width multiplier over u (values >= 0); empty: 1
    Curve width_over_lifetime;  ///< width multiplier over the particle's age / lifetime (values >= 0); empty: 1
    Gradient color_over_trail;  ///< colour over u (linear RGB, each >= 0); empty: white
    Curve opacity_over_trail;   ///< opacity multiplier over u (values 0 .. 1); empty: 1
    /// Multiply by the particle's colour and opacity (the look's color and opacity now).
    bool inherit_color = true;
    bool draw_particles = true;  ///< also draw the particles themselves
    /// ribbon: particles per ribbon, by spawn id: ids 0 .. n-1 make the first, n .. 2n-1 the next
    /// (0: one ribbon; 1 draws none, a ribbon needing two particles).
    std::uint32_t ribbon_split = 0;
    /// ribbon: break it where two neighbours are farther apart than this (unit: m, >= 0; 0: never).
    float ribbon_max_gap = 0.0f;
    bool operator==(const TrailDesc&) const = default;
};

struct RenderDesc {
    bool visible = true;
    ParticleShape shape = ParticleShape::quad;
    OrientationDesc orientation;
    SizeDesc size;
    ColorDesc color;
    OpacityDesc opacity;
    TextureDesc texture;  ///< quads only
    MeshDesc mesh;        ///< shape mesh only
    Blending blending = Blending::additive;
    LightDesc light;
    SoftParticlesDesc soft;  ///< quads only (version 6)
    TrailDesc trail;
    bool operator==(const RenderDesc&) const = default;
};

/// Every problem in `desc`, with paths like "color.gradient.keys[2].t" after
/// `prefix` (e.g. "emitters[0].render"); empty when valid.
std::vector<Problem> validate(const RenderDesc& desc, const std::string& prefix = "");

/// The core's checks of one curve or gradient (mote/validate.hpp), found here too.
using mote::validate;

}  // namespace mote::render
