// Instanced particle drawing. Each column of the simulation (x, y, z, vx, ...)
// is one per-instance float attribute; a column the emitter keeps constant,
// or one the look does not need, is a disabled array with a constant generic
// attribute value instead, so nothing is expanded on the CPU.
//
// The upload is a single glMapBufferRange with GL_MAP_INVALIDATE_BUFFER_BIT
// (the driver hands out fresh storage if the GPU still reads last frame's)
// followed by one memcpy per column; with alpha blending the copy gathers in
// back-to-front order instead, so sorting costs no extra pass over memory.

#include "particle_pass.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <span>

#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include "mote/render/debug_lines.hpp"
#include "mote/render/particle_look.hpp"

#include "look_keys.hpp"
#include "shader_sources.hpp"

namespace mote::render {
namespace {

namespace loc = shaders::location;

enum Column : unsigned {
    col_x,
    col_y,
    col_z,
    col_vx,
    col_vy,
    col_vz,
    col_birth,
    col_lifetime,
    col_radius,
    col_id,
    col_rotation,  // version 7's columns, each uploaded only while the emitter stores it
    col_scale,
    col_tint,
};

// Integer columns, read by the shader as uint attributes.
bool integer_column(unsigned c) { return c == col_id || c == col_tint; }

constexpr std::size_t kMinCapacity = 256;

bool driven_by(const RenderDesc& look, Driver d) { return look.color.driver == d || look.opacity.driver == d; }

bool flipbook_uses(const RenderDesc& look, FlipbookMode mode) {
    const FlipbookDesc& f = look.texture.flipbook;
    return look.shape == ParticleShape::quad && f.columns * f.rows > 1 && f.mode == mode;
}

bool needs_velocity(const RenderDesc& look) {
    return look.orientation.mode == Orientation::velocity || driven_by(look, Driver::speed) ||
           flipbook_uses(look, FlipbookMode::speed) || !look.size.by_speed.keys.empty();
}

bool sized_per_axis(const SizeDesc& s) {
    return !s.over_lifetime_x.keys.empty() || !s.over_lifetime_y.keys.empty() || !s.over_lifetime_z.keys.empty();
}

bool needs_age(const RenderDesc& look) {
    return driven_by(look, Driver::lifetime) || !look.size.over_lifetime.keys.empty() || sized_per_axis(look.size) ||
           flipbook_uses(look, FlipbookMode::lifetime) || flipbook_uses(look, FlipbookMode::fps);
}

// Velocity-stretched particles do not spin: their length is along the motion.
bool spins(const RenderDesc& look, const ParticleView& p) {
    return look.orientation.mode != Orientation::velocity && !(p.rotation.is_constant() && p.rotation.constant == 0.0f);
}

// Meshes with a random spin axis read it from their spawn id.
bool needs_id(const RenderDesc& look, const ParticleView& p) {
    return flipbook_uses(look, FlipbookMode::random) ||
           (look.shape != ParticleShape::quad && look.orientation.random_spin_axis && spins(look, p));
}

glm::mat4 space_to_world_matrix(const ParticleView& p) {
    if (p.space != SimulationSpace::local) return glm::mat4{1.0f};
    glm::mat4 m = glm::mat4_cast(p.transform.orientation);
    m[3] = glm::vec4(p.transform.position, 1.0f);
    return m;
}

// The particle's axes for the emitter and custom orientations.
glm::mat3 fixed_basis(const RenderDesc& look, const ParticleView& p) {
    if (look.orientation.mode == Orientation::emitter) return glm::mat3_cast(p.transform.orientation);
    const float length = glm::length(look.orientation.direction);
    const vec3 forward = length > 0.0f ? look.orientation.direction / length : vec3{0.0f, 0.0f, 1.0f};
    const vec3 helper = std::abs(forward.y) < 0.99f ? vec3{0.0f, 1.0f, 0.0f} : vec3{0.0f, 0.0f, -1.0f};
    const vec3 right = glm::normalize(glm::cross(helper, forward));
    return glm::mat3{right, glm::cross(forward, right), forward};
}

void copy_column(float* dst, std::span<const float> src, const std::vector<std::uint32_t>* order) {
    if (order == nullptr) {
        std::memcpy(dst, src.data(), src.size_bytes());
        return;
    }
    for (std::size_t i = 0, n = order->size(); i < n; ++i) dst[i] = src[(*order)[i]];
}

// Version 7's per-axis and by-speed size curves, as (t, value) pairs.
void set_size_uniforms(GLuint prog, const detail::LookKeys& k) {
    std::array<glm::vec2, 4 * kMaxCurveKeys> keys{};
    const std::array<const detail::FloatKeys*, 4> curves = {&k.size_axis[0], &k.size_axis[1], &k.size_axis[2],
                                                            &k.size_speed};
    glm::ivec4 counts{0};
    for (std::size_t c = 0; c < curves.size(); ++c) {
        counts[static_cast<glm::length_t>(c)] = curves[c]->count;
        for (int i = 0; i < curves[c]->count; ++i) {
            const auto at = static_cast<std::size_t>(i);
            keys[c * kMaxCurveKeys + at] = {curves[c]->t[at], curves[c]->value[at]};
        }
    }
    glUniform2fv(glGetUniformLocation(prog, "u_size_keys"), static_cast<GLsizei>(keys.size()), glm::value_ptr(keys[0]));
    glUniform4iv(glGetUniformLocation(prog, "u_size_counts"), 1, glm::value_ptr(counts));
    glUniform2f(glGetUniformLocation(prog, "u_size_speed_range"), k.size_speed_range.from, k.size_speed_range.to);
}

}  // namespace

bool ParticlePass::create(std::string& error) {
    program_ =
        gl::link_program("particle", shaders::particle_vertex, shaders::particle_fragment, shaders::lighting, error);
    if (!program_) return false;
    collider_program_ = gl::link_program("collider", shaders::collider_vertex, shaders::line_fragment, error);
    if (!collider_program_) return false;
    quad_ = GpuMesh::upload(quad_mesh(), GL_TRIANGLES);
    cube_ = GpuMesh::upload(cube_mesh(), GL_TRIANGLES);
    sphere_ = GpuMesh::upload(sphere_mesh(16, 10), GL_TRIANGLES);
    circle_ = GpuMesh::upload(circle_lines(32), GL_LINES);
    return true;
}

void ParticlePass::upload(const EmitterDraw& draw, const RenderDesc& look, EmitterBuffers& buffers, bool sort,
                          bool with_radius, const FrameView& frame, RenderStats& stats) {
    const ParticleView& p = draw.particles;
    const std::size_t n = p.size();

    if (!buffers.columns) {
        buffers.columns = gl::make_buffer();
        buffers.vertex_array = gl::make_vertex_array();
    }
    glBindBuffer(GL_ARRAY_BUFFER, buffers.columns.get());
    if (n > buffers.capacity) {
        std::size_t capacity = std::max(buffers.capacity, kMinCapacity);
        while (capacity < n) capacity *= 2;
        buffers.capacity = capacity;
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(capacity * loc::column_count * sizeof(float)), nullptr,
                     GL_STREAM_DRAW);
        ++stats.buffer_growths;
    }

    const std::vector<std::uint32_t>* order = nullptr;
    if (sort) {
        // Back to front along the view direction; ties keep spawn order so the
        // picture does not flicker between equal depths.
        order_.resize(n);
        depth_.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            order_[i] = static_cast<std::uint32_t>(i);
            depth_[i] = glm::dot(p.world_position(i) - frame.eye, frame.forward);
        }
        std::sort(order_.begin(), order_.end(), [&](std::uint32_t a, std::uint32_t b) {
            return depth_[a] > depth_[b] || (depth_[a] == depth_[b] && a < b);
        });
        order = &order_;
    }

    std::uint32_t used = (1u << col_x) | (1u << col_y) | (1u << col_z);
    const bool velocity = needs_velocity(look);
    const bool age = needs_age(look);
    if (velocity) used |= (1u << col_vx) | (1u << col_vy) | (1u << col_vz);
    if (age) used |= 1u << col_birth;
    if (age && !p.lifetime.is_constant()) used |= 1u << col_lifetime;
    if ((with_radius || look.size.by_collider) && !p.radius.is_constant()) used |= 1u << col_radius;
    if (needs_id(look, p) && p.id.size() == n) used |= 1u << col_id;
    if (spins(look, p) && !p.rotation.is_constant()) used |= 1u << col_rotation;
    if (!p.scale.is_constant()) used |= 1u << col_scale;
    if (p.color.size() == n && n > 0) used |= 1u << col_tint;

    // The ids and tints are 32-bit integers, copied as they are into a float-sized slot.
    const std::span<const float> ids{reinterpret_cast<const float*>(p.id.data()), p.id.size()};
    const std::span<const float> tints{reinterpret_cast<const float*>(p.color.data()), p.color.size()};
    const std::span<const float> sources[loc::column_count] = {p.x,
                                                               p.y,
                                                               p.z,
                                                               p.vx,
                                                               p.vy,
                                                               p.vz,
                                                               p.birth_time,
                                                               p.lifetime.values,
                                                               p.radius.values,
                                                               ids,
                                                               p.rotation.values,
                                                               p.scale.values,
                                                               tints};
    auto* mapped = static_cast<float*>(glMapBufferRange(
        GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(buffers.capacity * loc::column_count * sizeof(float)),
        GL_MAP_WRITE_BIT | GL_MAP_INVALIDATE_BUFFER_BIT));
    if (mapped != nullptr) {
        for (unsigned c = 0; c < loc::column_count; ++c) {
            if (used & (1u << c)) copy_column(mapped + c * buffers.capacity, sources[c], order);
        }
        glUnmapBuffer(GL_ARRAY_BUFFER);
    }
    ++stats.uploads;
    uploaded_ = used;

    glBindVertexArray(buffers.vertex_array.get());
    for (unsigned c = 0; c < loc::column_count; ++c) {
        const GLuint location = loc::first_column + c;
        if (used & (1u << c)) {
            const auto* offset = reinterpret_cast<const void*>(c * buffers.capacity * sizeof(float));
            glEnableVertexAttribArray(location);
            if (integer_column(c)) {
                glVertexAttribIPointer(location, 1, GL_UNSIGNED_INT, 0, offset);
            } else {
                glVertexAttribPointer(location, 1, GL_FLOAT, GL_FALSE, 0, offset);
            }
            glVertexAttribDivisor(location, 1);
        } else {
            glDisableVertexAttribArray(location);
        }
    }
    // Constant values of the columns not uploaded (generic attributes).
    if (!velocity) {
        for (unsigned c : {col_vx, col_vy, col_vz}) glVertexAttrib1f(loc::first_column + c, 0.0f);
    }
    if (!age) glVertexAttrib1f(loc::first_column + col_birth, 0.0f);
    if (!(used & (1u << col_lifetime))) {
        // 0 tells the shader "infinite": t stays 0 (also when age is not needed).
        const float lifetime = age ? p.lifetime.constant : 0.0f;
        glVertexAttrib1f(loc::first_column + col_lifetime, std::isfinite(lifetime) ? lifetime : 0.0f);
    }
    if (!(used & (1u << col_radius))) glVertexAttrib1f(loc::first_column + col_radius, p.radius.constant);
    if (!(used & (1u << col_id))) glVertexAttribI1ui(loc::id, 0u);
    if (!(used & (1u << col_rotation))) glVertexAttrib1f(loc::first_column + col_rotation, p.rotation.constant);
    if (!(used & (1u << col_scale))) glVertexAttrib1f(loc::first_column + col_scale, p.scale.constant);
    if (!(used & (1u << col_tint))) glVertexAttribI1ui(loc::tint, 0xffffffffu);  // white, opaque
}

void ParticlePass::set_look_uniforms(const RenderDesc& look) {
    const GLuint prog = program_.get();
    auto u = [&](const char* name) { return glGetUniformLocation(prog, name); };
    const detail::LookKeys k = detail::look_keys(look);
    glUniform1i(u("u_color_driver"), static_cast<GLint>(k.color_driver));
    glUniform2f(u("u_color_range"), k.color_range.from, k.color_range.to);
    glUniform1i(u("u_color_count"), k.color.count);
    glUniform1fv(u("u_color_t"), k.color.count, k.color.t.data());
    glUniform3fv(u("u_color_value"), k.color.count, glm::value_ptr(k.color.value[0]));
    glUniform1i(u("u_opacity_driver"), static_cast<GLint>(k.opacity_driver));
    glUniform2f(u("u_opacity_range"), k.opacity_range.from, k.opacity_range.to);
    glUniform1i(u("u_opacity_count"), k.opacity.count);
    glUniform1fv(u("u_opacity_t"), k.opacity.count, k.opacity.t.data());
    glUniform1fv(u("u_opacity_value"), k.opacity.count, k.opacity.value.data());
    glUniform1i(u("u_size_count"), k.size.count);
    if (k.size.count > 0) {
        glUniform1fv(u("u_size_t"), k.size.count, k.size.t.data());
        glUniform1fv(u("u_size_value"), k.size.count, k.size.value.data());
    }
    set_size_uniforms(prog, k);
    const OrientationDesc& o = look.orientation;
    const float axis_length = glm::length(o.spin_axis);
    glUniform3fv(u("u_spin_axis"), 1,
                 glm::value_ptr(axis_length > 0.0f ? o.spin_axis / axis_length : vec3{0.0f, 0.0f, 1.0f}));
    glUniform1i(u("u_random_spin_axis"), o.random_spin_axis ? 1 : 0);
    const FlipbookDesc& f = look.texture.flipbook;
    const bool flipbook = look.shape == ParticleShape::quad && f.columns * f.rows > 1;
    glUniform2i(u("u_flip_tiles"), flipbook ? static_cast<GLint>(f.columns) : 1,
                flipbook ? static_cast<GLint>(f.rows) : 1);
    glUniform1i(u("u_flip_frames"), static_cast<GLint>(flipbook_frames(f)));
    glUniform1i(u("u_flip_mode"), static_cast<GLint>(f.mode));
    glUniform1f(u("u_flip_cycles"), f.cycles);
    glUniform1f(u("u_flip_fps"), f.fps);
    glUniform2f(u("u_flip_range"), f.range.from, f.range.to);
    glUniform1i(u("u_flip_start"), static_cast<GLint>(f.start_frame));
    glUniform1i(u("u_flip_blend"), f.blend ? 1 : 0);
}

const GpuMesh& ParticlePass::shape_mesh(const RenderDesc& look, Resources& resources, float& fit) {
    fit = 1.0f;
    switch (look.shape) {
        case ParticleShape::quad: return quad_;
        case ParticleShape::cube: return cube_;
        case ParticleShape::sphere: return sphere_;
        case ParticleShape::mesh: break;
    }
    const std::shared_ptr<const RenderMesh>& geometry = look.mesh.geometry;
    if (geometry == nullptr) {
        const std::string warning = "mesh \"" + look.mesh.path + "\" was not loaded; drawing cubes instead";
        if (std::find(resources.warnings.begin(), resources.warnings.end(), warning) == resources.warnings.end()) {
            resources.warnings.push_back(warning);
        }
        return cube_;
    }
    if (look.mesh.fit_to_unit) fit = unit_fit_scale(*geometry);
    return resources.meshes.get(geometry, look.mesh.normals);
}

void ParticlePass::draw(const FrameView& frame, const EmitterDraw& draw, const RenderDesc& look,
                        EmitterBuffers& buffers, bool with_radius, Resources& resources) {
    const ParticleView& p = draw.particles;
    if (p.size() == 0) return;
    RenderStats& stats = resources.stats;
    const bool alpha = look.blending == Blending::alpha;
    upload(draw, look, buffers, alpha, with_radius, frame, stats);

    const bool quad = look.shape == ParticleShape::quad;
    float fit = 1.0f;
    const GpuMesh& mesh = shape_mesh(look, resources, fit);
    glBindVertexArray(buffers.vertex_array.get());
    mesh.attach();  // into the emitter's vertex array

    const GLuint prog = program_.get();
    glUseProgram(prog);
    auto u = [&](const char* name) { return glGetUniformLocation(prog, name); };
    glUniformMatrix4fv(u("u_view_proj"), 1, GL_FALSE, glm::value_ptr(frame.view_proj));
    glUniformMatrix4fv(u("u_space_to_world"), 1, GL_FALSE, glm::value_ptr(space_to_world_matrix(p)));
    glUniform3fv(u("u_eye"), 1, glm::value_ptr(frame.eye));
    glUniform3fv(u("u_camera_right"), 1, glm::value_ptr(frame.right));
    glUniform3fv(u("u_camera_up"), 1, glm::value_ptr(frame.up));
    const Orientation mode = look.orientation.mode;
    const GLint orientation = mode == Orientation::velocity                                 ? 2
                              : mode == Orientation::emitter || mode == Orientation::custom ? 1
                                                                                            : 0;
    glUniform1i(u("u_orientation"), orientation);
    glUniformMatrix3fv(u("u_fixed_basis"), 1, GL_FALSE, glm::value_ptr(fixed_basis(look, p)));
    glUniform1i(u("u_quad"), quad ? 1 : 0);
    glUniform1i(u("u_spin"), spins(look, p) ? 1 : 0);
    const vec3 scale = look.size.scale * fit;
    glUniform3fv(u("u_scale"), 1, glm::value_ptr(scale));
    glUniform1i(u("u_by_collider"), look.size.by_collider ? 1 : 0);
    glUniform1f(u("u_stretch"), look.orientation.stretch);
    glUniform1f(u("u_time"), static_cast<float>(p.time));
    glUniform3fv(u("u_origin"), 1, glm::value_ptr(p.transform.position));
    const vec3 key_light = glm::normalize(vec3{0.4f, 1.0f, 0.3f});
    glUniform3fv(u("u_key_light"), 1, glm::value_ptr(key_light));
    set_look_uniforms(look);
    resources.lights.bind(prog);  // also for quads: u_lights must not share unit 0 with u_texture

    glActiveTexture(GL_TEXTURE0);
    const bool png = look.texture.kind == TextureDesc::Kind::png && !look.texture.path.empty();
    TextureCache& textures = resources.textures;
    glBindTexture(GL_TEXTURE_2D,
                  png ? textures.png(look.texture.path, frame.srgb_output, resources.warnings) : textures.soft_round());
    glUniform1i(u("u_texture"), 0);
    const bool soft = quad && look.soft.enabled && scene_depth_ != 0;
    glUniform1i(u("u_soft"), soft ? 1 : 0);
    if (soft) {
        glActiveTexture(GL_TEXTURE1);
        glBindTexture(GL_TEXTURE_2D, scene_depth_);
        glUniform1i(u("u_scene_depth"), 1);
        glUniform1f(u("u_soft_distance"), look.soft.distance);
        glUniform2f(u("u_depth_planes"), frame.near_plane, frame.far_plane);
        glActiveTexture(GL_TEXTURE0);
    }

    // Framebuffer alpha stays 1: renders are opaque images.
    glEnable(GL_BLEND);
    if (alpha) {
        glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    } else {
        glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE, GL_ZERO, GL_ONE);
    }
    // Sorted alpha meshes may write depth (nearer ones come later); sprites and
    // additive particles never do, so they do not cut holes in each other.
    glDepthMask(alpha && !quad ? GL_TRUE : GL_FALSE);
    if (quad) {
        glDisable(GL_CULL_FACE);
    } else {
        glEnable(GL_CULL_FACE);
    }

    glDrawElementsInstanced(mesh.mode, mesh.index_count, mesh.index_type, nullptr, static_cast<GLsizei>(p.size()));
    ++stats.draw_calls;
    ++stats.particle_draws;
    stats.instances += static_cast<std::uint32_t>(p.size());

    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
    glBindVertexArray(0);
}

void ParticlePass::draw_colliders(const FrameView& frame, const EmitterDraw& draw, EmitterBuffers& buffers,
                                  RenderStats& stats) {
    const ParticleView& p = draw.particles;
    if (p.size() == 0 || !buffers.vertex_array) return;
    glBindVertexArray(buffers.vertex_array.get());
    circle_.attach();
    if (!(uploaded_ & (1u << col_radius))) glVertexAttrib1f(loc::first_column + col_radius, p.radius.constant);
    const GLuint prog = collider_program_.get();
    glUseProgram(prog);
    auto u = [&](const char* name) { return glGetUniformLocation(prog, name); };
    glUniformMatrix4fv(u("u_view_proj"), 1, GL_FALSE, glm::value_ptr(frame.view_proj));
    glUniformMatrix4fv(u("u_space_to_world"), 1, GL_FALSE, glm::value_ptr(space_to_world_matrix(p)));
    glUniform3fv(u("u_camera_right"), 1, glm::value_ptr(frame.right));
    glUniform3fv(u("u_camera_up"), 1, glm::value_ptr(frame.up));
    glUniform3fv(u("u_color"), 1, glm::value_ptr(debug_colors::collider));
    glUniform1i(u("u_decode"), frame.srgb_output ? 1 : 0);
    glDrawElementsInstanced(GL_LINES, circle_.index_count, GL_UNSIGNED_SHORT, nullptr, static_cast<GLsizei>(p.size()));
    ++stats.draw_calls;
    glBindVertexArray(0);
}

}  // namespace mote::render
