#pragma once
// Where a frame is drawn before it reaches the host's framebuffer: a linear
// colour target (sRGB-encoded 8 bits, half floats for HDR, or plain 8 bits
// when the output is linear), multisampled when asked, and a depth buffer.
// Finishing writes it to the framebuffer the host had bound: a blit for
// 8-bit frames (their storage holds the encoded or linear values already),
// a shader that tone-maps and encodes for HDR, so the picture is right
// whether or not the host's framebuffer is sRGB-capable. Soft particles read a copy
// of the depth drawn before them.

#include <string>

#include "mote/render/renderer.hpp"
#include "mote/render/view_desc.hpp"

#include "gl_objects.hpp"

namespace mote::render {

class FrameTarget {
public:
    /// False with `error` set when the output shader fails.
    bool create(std::string& error);

    /// Makes the targets `width` x `height` with `samples` (kept while those
    /// and the output's format do not change) and binds the frame's
    /// framebuffer. False when OpenGL calls the framebuffer incomplete.
    bool begin(int width, int height, int samples, const OutputDesc& output, RenderStats& stats);
    /// Copies the depth drawn so far into depth_texture(), for soft particles.
    void copy_depth(RenderStats& stats);
    GLuint depth_texture() const { return depth_copy_.get(); }
    /// Writes the frame into `framebuffer`, as `output` says; the host's
    /// framebuffer is bound afterwards.
    void finish(GLuint framebuffer, const OutputDesc& output, RenderStats& stats);

private:
    enum class Format { srgb8, linear8, half_float };
    static Format format_of(const OutputDesc& output);
    bool make(int width, int height, int samples, Format format);

    gl::Program program_;
    gl::VertexArray empty_;  // the full-screen triangle comes from gl_VertexID
    // The frame: renderbuffers when multisampled, else textures read directly.
    gl::Framebuffer frame_;
    gl::Renderbuffer color_samples_, depth_samples_;
    gl::Texture color_, depth_;
    // Multisampled frames resolve their colour here before the output pass.
    gl::Framebuffer resolve_;
    gl::Texture resolved_color_;
    // The depth soft particles read.
    gl::Framebuffer depth_copy_target_;
    gl::Texture depth_copy_;
    int width_ = 0, height_ = 0, samples_ = 0;
    Format format_ = Format::srgb8;
};

}  // namespace mote::render
