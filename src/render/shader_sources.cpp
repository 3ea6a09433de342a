// The renderer's shaders. The particle vertex shader does per particle what
// particle_look.cpp does on the CPU: the driver parameter, the key walk of
// include/mote/render/curve.hpp (find_segment), and the size. Change them
// together; tests/render/look_test.cpp compares the two through pixels.

#include "shader_sources.hpp"

namespace mote::render::shaders {

#define MOTE_GLSL_KEYS "16"  // kMaxCurveKeys

const char* const particle_vertex = R"(#version 330 core
#define MAX_KEYS )" MOTE_GLSL_KEYS R"(
layout(location = 0) in vec3 a_vertex;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;
layout(location = 3) in float a_x;
layout(location = 4) in float a_y;
layout(location = 5) in float a_z;
layout(location = 6) in float a_vx;
layout(location = 7) in float a_vy;
layout(location = 8) in float a_vz;
layout(location = 9) in float a_birth;
layout(location = 10) in float a_lifetime;  // <= 0: infinite
layout(location = 11) in float a_radius;
layout(location = 12) in uint a_id;
layout(location = 13) in float a_rotation;  // spin angle (rad)
layout(location = 14) in float a_size;      // the particle's size multiplier
layout(location = 15) in uint a_tint;       // RGBA8, red in the low byte

uniform mat4 u_view_proj;
uniform mat4 u_space_to_world;  // the emitter's transform for local space, else identity
uniform vec3 u_eye;
uniform vec3 u_camera_right;
uniform vec3 u_camera_up;
uniform int u_orientation;      // 0 camera-facing, 1 u_fixed_basis, 2 along velocity
uniform bool u_quad;            // quads face the camera when camera-facing; meshes keep world axes
uniform mat3 u_fixed_basis;     // columns: the particle's x, y, z in the world
uniform vec3 u_scale;
uniform bool u_by_collider;
uniform float u_stretch;
uniform float u_time;           // the emitter's clock
uniform vec3 u_origin;          // the emitter's position, for the distance driver

uniform int u_color_driver;     // 0 constant, 1 lifetime, 2 distance, 3 speed
uniform vec2 u_color_range;
uniform int u_color_count;
uniform float u_color_t[MAX_KEYS];
uniform vec3 u_color_value[MAX_KEYS];
uniform int u_opacity_driver;
uniform vec2 u_opacity_range;
uniform int u_opacity_count;
uniform float u_opacity_t[MAX_KEYS];
uniform float u_opacity_value[MAX_KEYS];
uniform int u_size_count;
uniform float u_size_t[MAX_KEYS];
uniform float u_size_value[MAX_KEYS];
// Version 7: size over lifetime per axis (curves 0, 1, 2) and by speed (3),
// each key (t, value) at u_size_keys[curve * MAX_KEYS + k].
uniform vec2 u_size_keys[4 * MAX_KEYS];
uniform ivec4 u_size_counts;
uniform vec2 u_size_speed_range;
uniform bool u_spin;            // quads turn in their plane, meshes about the spin axis
uniform vec3 u_spin_axis;       // unit, in the particle's frame
uniform bool u_random_spin_axis;

uniform ivec2 u_flip_tiles;     // columns, rows; 1 x 1: no flipbook
uniform int u_flip_frames;      // frames used
uniform int u_flip_mode;        // 0 lifetime, 1 speed, 2 random, 3 fps
uniform float u_flip_cycles;
uniform float u_flip_fps;
uniform vec2 u_flip_range;
uniform int u_flip_start;
uniform bool u_flip_blend;

out vec4 v_color;
out vec2 v_uv;
out vec2 v_uv_next;             // the flipbook frame faded in
out float v_frame_blend;
out vec3 v_normal;
out vec3 v_world;

// detail::find_segment of include/mote/render/curve.hpp, for keys t[0..n).
void find_segment(float t, float keys[MAX_KEYS], int n, out int index, out float blend) {
    index = 0;
    blend = 0.0;
    if (n == 1 || !(t > keys[0])) return;
    if (t >= keys[n - 1]) { index = n - 1; return; }
    int i = 0;
    while (i + 2 < n && t >= keys[i + 1]) ++i;
    float span = keys[i + 1] - keys[i];
    index = i;
    blend = span > 0.0 ? (t - keys[i]) / span : 1.0;
}

float curve(float t, float keys[MAX_KEYS], float values[MAX_KEYS], int n) {
    if (n == 0) return 1.0;
    int i; float b;
    find_segment(t, keys, n, i, b);
    return b == 0.0 ? values[i] : values[i] + (values[i + 1] - values[i]) * b;
}

// curve() over one of u_size_keys' curves.
float size_curve(int c, float t) {
    int n = u_size_counts[c];
    if (n == 0) return 1.0;
    int o = c * MAX_KEYS;
    if (n == 1 || !(t > u_size_keys[o].x)) return u_size_keys[o].y;
    if (t >= u_size_keys[o + n - 1].x) return u_size_keys[o + n - 1].y;
    int i = 0;
    while (i + 2 < n && t >= u_size_keys[o + i + 1].x) ++i;
    vec2 a = u_size_keys[o + i], b = u_size_keys[o + i + 1];
    float span = b.x - a.x;
    float blend = span > 0.0 ? (t - a.x) / span : 1.0;
    return blend == 0.0 ? a.y : a.y + (b.y - a.y) * blend;
}

vec3 gradient(float t) {
    if (u_color_count == 0) return vec3(1.0);
    int i; float b;
    find_segment(t, u_color_t, u_color_count, i, b);
    return b == 0.0 ? u_color_value[i] : u_color_value[i] + (u_color_value[i + 1] - u_color_value[i]) * b;
}

float driver(int mode, vec2 range, float life, float dist, float speed) {
    if (mode == 1) return life;
    if (mode == 2) return clamp((dist - range.x) / (range.y - range.x), 0.0, 1.0);
    if (mode == 3) return clamp((speed - range.x) / (range.y - range.x), 0.0, 1.0);
    return 0.0;
}

// hash_id and flipbook_frame of particle_look.hpp / flipbook.cpp.
uint hash_id(uint x) {
    x ^= x >> 16u; x *= 0x7feb352du; x ^= x >> 15u; x *= 0x846ca68bu; x ^= x >> 16u;
    return x;
}

// random_spin_axis of particle_look.hpp: a uniform direction from two hashes.
vec3 random_axis(uint id) {
    uint h1 = hash_id(id);
    uint h2 = hash_id(h1 ^ 0x9e3779b9u);
    float z = 2.0 * (float(h1 >> 8u) * (1.0 / 16777216.0)) - 1.0;
    float phi = 6.28318530718 * (float(h2 >> 8u) * (1.0 / 16777216.0));
    float r = sqrt(max(0.0, 1.0 - z * z));
    return vec3(r * cos(phi), r * sin(phi), z);
}

// Rodrigues' rotation of v about the unit axis k by angle a.
vec3 spun(vec3 v, vec3 k, float a) {
    float c = cos(a), s = sin(a);
    return v * c + cross(k, v) * s + k * dot(k, v) * (1.0 - c);
}

vec4 unpack_tint(uint c) {
    return vec4(float(c & 255u), float((c >> 8u) & 255u), float((c >> 16u) & 255u), float(c >> 24u)) / 255.0;
}

vec2 tile_uv(int frame, vec2 uv) {
    ivec2 tile = ivec2(frame % u_flip_tiles.x, frame / u_flip_tiles.x);
    return (vec2(tile) + uv) / vec2(u_flip_tiles);
}

void flipbook(float life, float age, float speed) {
    v_uv = a_uv; v_uv_next = a_uv; v_frame_blend = 0.0;
    if (u_flip_tiles == ivec2(1)) return;
    float count = float(u_flip_frames);
    float position = 0.0;
    if (u_flip_mode == 0) position = life * u_flip_cycles * count;
    else if (u_flip_mode == 3) position = max(age, 0.0) * u_flip_fps;
    else if (u_flip_mode == 1) position = clamp((speed - u_flip_range.x) / (u_flip_range.y - u_flip_range.x), 0.0, 1.0) * (count - 1.0);
    else position = float(hash_id(a_id) % uint(u_flip_frames));
    float whole = floor(position);
    int index = int(mod(whole, count));
    int first = (index + u_flip_start) % u_flip_frames;
    bool blends = u_flip_blend && u_flip_mode != 2;
    int second = blends ? (first + 1) % u_flip_frames : first;
    if (u_flip_mode == 1 && blends && index + 1 >= u_flip_frames) second = first;
    v_uv = tile_uv(first, a_uv);
    v_uv_next = tile_uv(second, a_uv);
    v_frame_blend = blends ? position - whole : 0.0;
}

void main() {
    vec3 center = (u_space_to_world * vec4(a_x, a_y, a_z, 1.0)).xyz;
    vec3 velocity = mat3(u_space_to_world) * vec3(a_vx, a_vy, a_vz);
    float speed = length(vec3(a_vx, a_vy, a_vz));
    float life = a_lifetime > 0.0 ? clamp((u_time - a_birth) / a_lifetime, 0.0, 1.0) : 0.0;
    float dist = length(center - u_origin);

    vec3 scale = u_scale * curve(life, u_size_t, u_size_value, u_size_count);
    if (u_by_collider && a_radius > 0.0) scale *= 2.0 * a_radius;
    scale *= vec3(size_curve(0, life), size_curve(1, life), size_curve(2, life));
    scale *= size_curve(3, clamp((speed - u_size_speed_range.x) / (u_size_speed_range.y - u_size_speed_range.x), 0.0, 1.0));
    scale *= a_size;

    vec3 right, up, forward;
    if (u_orientation == 1) {
        right = u_fixed_basis[0]; up = u_fixed_basis[1]; forward = u_fixed_basis[2];
    } else if (u_orientation == 2) {
        up = speed > 1e-6 ? velocity / speed : u_camera_up;
        vec3 to_eye = u_eye - center;
        vec3 side = cross(up, to_eye);
        if (dot(side, side) < 1e-12) side = cross(up, abs(up.x) < 0.9 ? vec3(1, 0, 0) : vec3(0, 0, 1));
        right = normalize(side);
        forward = cross(right, up);
        scale.y += u_stretch * speed;
    } else if (u_quad) {
        right = u_camera_right; up = u_camera_up; forward = cross(right, up);
    } else {
        right = vec3(1, 0, 0); up = vec3(0, 1, 0); forward = vec3(0, 0, 1);
    }

    // The particle's own frame: sized, then spun (a quad in its plane), then
    // placed along right, up, forward. Velocity-stretched particles do not spin.
    vec3 local = a_vertex * scale;
    vec3 local_normal = a_normal / scale;
    if (u_spin && u_orientation != 2) {
        vec3 axis = u_quad ? vec3(0, 0, 1) : (u_random_spin_axis ? random_axis(a_id) : u_spin_axis);
        local = spun(local, axis, a_rotation);
        local_normal = spun(local_normal, axis, a_rotation);
    }
    vec3 world = center + right * local.x + up * local.y + forward * local.z;
    gl_Position = u_view_proj * vec4(world, 1.0);
    v_world = world;
    v_normal = right * local_normal.x + up * local_normal.y + forward * local_normal.z;
    flipbook(life, u_time - a_birth, speed);
    float opacity = curve(driver(u_opacity_driver, u_opacity_range, life, dist, speed), u_opacity_t, u_opacity_value, u_opacity_count);
    v_color = vec4(gradient(driver(u_color_driver, u_color_range, life, dist, speed)), clamp(opacity, 0.0, 1.0));
    v_color *= unpack_tint(a_tint);
}
)";

const char* const particle_fragment = R"(#version 330 core
uniform sampler2D u_texture;
uniform bool u_quad;
uniform vec3 u_key_light;  // towards the light, for meshes
uniform bool u_soft;
uniform float u_soft_distance;
uniform sampler2D u_scene_depth;  // the depth drawn before the quads
uniform vec2 u_depth_planes;      // the camera's near and far planes
in vec4 v_color;
in vec2 v_uv;
in vec2 v_uv_next;
in float v_frame_blend;
in vec3 v_normal;
in vec3 v_world;
out vec4 frag;

// Window depth to distance from the camera along its axis (a perspective projection).
float eye_depth(float window) {
    float n = u_depth_planes.x, f = u_depth_planes.y;
    return 2.0 * n * f / (f + n - (window * 2.0 - 1.0) * (f - n));
}

vec3 lit_surface(vec3 albedo, vec3 world, vec3 n, vec3 ambient);  // shaders::lighting
void main() {
    vec4 c = v_color;
    if (u_quad) {
        vec4 t = texture(u_texture, v_uv);
        if (v_frame_blend > 0.0) t = mix(t, texture(u_texture, v_uv_next), v_frame_blend);
        c *= t;
        if (u_soft) {
            float behind = eye_depth(texelFetch(u_scene_depth, ivec2(gl_FragCoord.xy), 0).r);
            c.a *= clamp((behind - eye_depth(gl_FragCoord.z)) / u_soft_distance, 0.0, 1.0);
        }
    } else {
        vec3 n = normalize(v_normal);
        float lambert = max(dot(n, u_key_light), 0.0);
        c.rgb = lit_surface(c.rgb, v_world, n, vec3(0.35 + 0.65 * lambert));
    }
    if (c.a <= 1.0 / 512.0) discard;
    frag = c;
}
)";

// The particle lights, for every lit surface (the ground, mesh particles):
// appended to a fragment shader that declares lit_surface. Each light is
// three texels of the light buffer (lights.hpp: position and range; colour
// times intensity and specular; attenuation and shininess); a light past its
// range adds nothing and is skipped; with the bins a pixel walks only the
// lights of its screen tile. Diffuse is Lambert, the highlight
// Blinn-Phong, both with OpenGL's constant, linear, quadratic attenuation.
const char* const lighting = R"(
uniform samplerBuffer u_lights;
uniform int u_light_count;
uniform isamplerBuffer u_light_tiles;  // per screen tile: first index, count (light_tiles.hpp)
uniform isamplerBuffer u_light_index;  // lights by tile
uniform bool u_light_binned;           // false: walk every light
uniform int u_light_tile_columns;
uniform int u_light_tile_size;         // pixels
uniform vec3 u_eye;

// albedo times (ambient + the lights' diffuse), plus their highlights.
vec3 lit_surface(vec3 albedo, vec3 world, vec3 n, vec3 ambient) {
    vec3 diffuse = ambient;
    vec3 highlight = vec3(0.0);
    vec3 to_eye = normalize(u_eye - world);
    int first = 0;
    int count = u_light_count;
    if (u_light_binned) {
        ivec2 tile = ivec2(gl_FragCoord.xy) / u_light_tile_size;
        ivec2 range = texelFetch(u_light_tiles, tile.y * u_light_tile_columns + tile.x).xy;
        first = range.x;
        count = range.y;
    }
    for (int k = 0; k < count; ++k) {
        int i = u_light_binned ? texelFetch(u_light_index, first + k).x : k;
        vec4 place = texelFetch(u_lights, 3 * i);
        vec3 to_light = place.xyz - world;
        float d = length(to_light);
        if (d > place.w) continue;
        vec3 l = d > 0.0 ? to_light / d : n;
        float facing = max(dot(n, l), 0.0);
        if (facing <= 0.0) continue;
        vec4 color = texelFetch(u_lights, 3 * i + 1);
        vec4 falloff = texelFetch(u_lights, 3 * i + 2);
        vec3 radiance = color.rgb / (falloff.x + falloff.y * d + falloff.z * d * d);
        diffuse += radiance * facing;
        if (color.w > 0.0) {
            vec3 h = normalize(l + to_eye);
            highlight += radiance * color.w * pow(max(dot(n, h), 0.0), falloff.w);
        }
    }
    return albedo * diffuse + highlight;
}
)";

// A camera-facing circle of the collider radius around each particle: the
// outline of its sphere. Reads the same per-instance columns as particles.
const char* const collider_vertex = R"(#version 330 core
layout(location = 0) in vec3 a_vertex;  // unit circle in x, y
layout(location = 3) in float a_x;
layout(location = 4) in float a_y;
layout(location = 5) in float a_z;
layout(location = 11) in float a_radius;
uniform mat4 u_view_proj;
uniform mat4 u_space_to_world;
uniform vec3 u_camera_right;
uniform vec3 u_camera_up;
uniform vec3 u_color;
out vec3 v_color;
void main() {
    vec3 center = (u_space_to_world * vec4(a_x, a_y, a_z, 1.0)).xyz;
    vec3 world = center + a_radius * (a_vertex.x * u_camera_right + a_vertex.y * u_camera_up);
    gl_Position = u_view_proj * vec4(world, 1.0);
    v_color = u_color;
}
)";

const char* const line_vertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_color;
uniform mat4 u_view_proj;
out vec3 v_color;
void main() {
    gl_Position = u_view_proj * vec4(a_position, 1.0);
    v_color = a_color;
}
)";

// Debug colours are display colours: decoded to linear light when the
// output will encode them again.
const char* const line_fragment = R"(#version 330 core
uniform bool u_decode;
in vec3 v_color;
out vec4 frag;
void main() {
    vec3 c = clamp(v_color, 0.0, 1.0);
    if (u_decode) c = mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), step(vec3(0.04045), c));
    frag = vec4(c, 1.0);
}
)";

// A unit square in x-z (-1 .. 1) scaled and lifted to the ground's size and height.
const char* const ground_vertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
uniform mat4 u_view_proj;
uniform float u_half_size;
uniform float u_height;
out vec3 v_world;
void main() {
    v_world = vec3(a_position.x * u_half_size, u_height, a_position.z * u_half_size);
    gl_Position = u_view_proj * vec4(v_world, 1.0);
}
)";

// The ground: a horizontal plane lit by the particle lights (shaders::lighting).
const char* const ground_fragment = R"(#version 330 core
uniform vec3 u_albedo;
uniform float u_ambient;
in vec3 v_world;
out vec4 frag;
vec3 lit_surface(vec3 albedo, vec3 world, vec3 n, vec3 ambient);  // shaders::lighting
void main() {
    frag = vec4(lit_surface(u_albedo, v_world, vec3(0.0, 1.0, 0.0), vec3(u_ambient)), 1.0);
}
)";

// A triangle over the whole viewport, from gl_VertexID alone.
const char* const output_vertex = R"(#version 330 core
void main() {
    vec2 corner = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);
    gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
)";

// An HDR frame in linear light to the host's framebuffer: exposure and a
// tone map, then the sRGB transfer curve (IEC 61966-2-1). (Other frames
// are copied by a blit: their storage already holds what is written.)
const char* const output_fragment = R"(#version 330 core
uniform sampler2D u_frame;
uniform bool u_srgb;
uniform int u_tone_map;  // 0 clamp, 1 reinhard, 2 aces
uniform float u_exposure;
out vec4 frag;
vec3 aces(vec3 x) {  // Narkowicz 2015, fitted to the ACES reference rendering transform
    return clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
}
vec3 srgb(vec3 c) {
    return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));
}
void main() {
    vec3 c = max(texelFetch(u_frame, ivec2(gl_FragCoord.xy), 0).rgb, vec3(0.0)) * u_exposure;
    if (u_tone_map == 1) c = c / (1.0 + c);
    else if (u_tone_map == 2) c = aces(c);
    c = clamp(c, 0.0, 1.0);
    frag = vec4(u_srgb ? srgb(c) : c, 1.0);
}
)";

// Trails and ribbons: strips whose vertices TrailStrips placed and coloured on
// the CPU (in the world, linear RGB and opacity).
const char* const trail_vertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec4 a_color;
uniform mat4 u_view_proj;
out vec4 v_color;
void main() {
    gl_Position = u_view_proj * vec4(a_position, 1.0);
    v_color = a_color;
}
)";

const char* const trail_fragment = R"(#version 330 core
in vec4 v_color;
out vec4 frag;
void main() {
    if (v_color.a <= 1.0 / 512.0) discard;
    frag = v_color;
}
)";

#undef MOTE_GLSL_KEYS

}  // namespace mote::render::shaders

#include "mote/render/render_desc.hpp"
static_assert(mote::render::kMaxCurveKeys == 16, "update MOTE_GLSL_KEYS in the particle shader");
