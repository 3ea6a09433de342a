#include "frame_target.hpp"

#include <epoxy/gl.h>

#include "shader_sources.hpp"

namespace mote::render {
namespace {

GLenum internal_format(int format) {
    switch (format) {
        case 0: return GL_SRGB8_ALPHA8;
        case 1: return GL_RGBA8;
        default: return GL_RGBA16F;
    }
}

gl::Texture make_texture(GLenum internal, GLenum format, GLenum type, int width, int height) {
    gl::Texture t = gl::make_texture();
    glBindTexture(GL_TEXTURE_2D, t.get());
    glTexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(internal), width, height, 0, format, type, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, 0);
    return t;
}

gl::Renderbuffer make_samples(GLenum internal, int samples, int width, int height) {
    gl::Renderbuffer r = gl::make_renderbuffer();
    glBindRenderbuffer(GL_RENDERBUFFER, r.get());
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, internal, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    return r;
}

bool complete() { return glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE; }

}  // namespace

bool FrameTarget::create(std::string& error) {
    program_ = gl::link_program("output", shaders::output_vertex, shaders::output_fragment, error);
    if (!program_) return false;
    empty_ = gl::make_vertex_array();
    return true;
}

FrameTarget::Format FrameTarget::format_of(const OutputDesc& output) {
    if (output.hdr) return Format::half_float;
    return output.srgb ? Format::srgb8 : Format::linear8;
}

bool FrameTarget::make(int width, int height, int samples, Format format) {
    for (gl::Framebuffer* f : {&frame_, &resolve_, &depth_copy_target_}) f->reset();
    for (gl::Texture* t : {&color_, &depth_, &resolved_color_, &depth_copy_}) t->reset();
    color_samples_.reset();
    depth_samples_.reset();
    width_ = width, height_ = height, samples_ = samples, format_ = format;
    const GLenum color = internal_format(static_cast<int>(format));
    frame_ = gl::make_framebuffer();
    glBindFramebuffer(GL_FRAMEBUFFER, frame_.get());
    if (samples > 1) {
        color_samples_ = make_samples(color, samples, width, height);
        depth_samples_ = make_samples(GL_DEPTH_COMPONENT24, samples, width, height);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_samples_.get());
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_samples_.get());
    } else {
        color_ = make_texture(color, GL_RGBA, GL_UNSIGNED_BYTE, width, height);
        depth_ = make_texture(GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, width, height);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color_.get(), 0);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth_.get(), 0);
    }
    if (!complete()) return false;
    if (samples > 1) {
        resolve_ = gl::make_framebuffer();
        resolved_color_ = make_texture(color, GL_RGBA, GL_UNSIGNED_BYTE, width, height);
        glBindFramebuffer(GL_FRAMEBUFFER, resolve_.get());
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, resolved_color_.get(), 0);
        if (!complete()) return false;
    }
    depth_copy_target_ = gl::make_framebuffer();
    depth_copy_ = make_texture(GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, depth_copy_target_.get());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth_copy_.get(), 0);
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_NONE);
    return complete();
}

bool FrameTarget::begin(int width, int height, int samples, const OutputDesc& output, RenderStats& stats) {
    const Format format = format_of(output);
    if (width != width_ || height != height_ || samples != samples_ || format != format_ || !frame_) {
        ++stats.buffer_growths;
        if (!make(width, height, samples, format)) {
            frame_ = {};  // tried again next frame
            return false;
        }
    }
    glBindFramebuffer(GL_FRAMEBUFFER, frame_.get());
    // 8-bit sRGB storage: blending decodes, adds in linear light, encodes.
    if (format == Format::srgb8) {
        glEnable(GL_FRAMEBUFFER_SRGB);
    } else {
        glDisable(GL_FRAMEBUFFER_SRGB);
    }
    return true;
}

void FrameTarget::copy_depth(RenderStats& stats) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, frame_.get());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, depth_copy_target_.get());
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, frame_.get());
    ++stats.depth_copies;
}

void FrameTarget::finish(GLuint framebuffer, const OutputDesc& output, RenderStats& stats) {
    GLuint source_framebuffer = frame_.get();
    GLuint source = color_.get();
    if (samples_ > 1) {
        glBindFramebuffer(GL_READ_FRAMEBUFFER, frame_.get());
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_.get());
        glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
        source_framebuffer = resolve_.get();
        source = resolved_color_.get();
    }
    // With GL_FRAMEBUFFER_SRGB off a blit copies the stored values as they
    // are: an sRGB frame's are already encoded, a linear frame's are linear.
    // HDR needs the shader (the tone map), which encodes itself, and so does
    // a multisampled host framebuffer, which a blit cannot write into.
    glDisable(GL_FRAMEBUFFER_SRGB);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
    GLint host_samples = 0;
    glGetIntegerv(GL_SAMPLE_BUFFERS, &host_samples);
    if (!output.hdr && host_samples == 0) {
        glBindFramebuffer(GL_READ_FRAMEBUFFER, source_framebuffer);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
        glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
        glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
        return;
    }
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glViewport(0, 0, width_, height_);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    const GLuint prog = program_.get();
    glUseProgram(prog);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, source);
    glUniform1i(glGetUniformLocation(prog, "u_frame"), 0);
    glUniform1i(glGetUniformLocation(prog, "u_srgb"), output.srgb ? 1 : 0);
    glUniform1i(glGetUniformLocation(prog, "u_tone_map"), output.hdr ? static_cast<GLint>(output.tone_map) : 0);
    glUniform1f(glGetUniformLocation(prog, "u_exposure"), output.hdr ? output.exposure : 1.0f);
    glBindVertexArray(empty_.get());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    ++stats.draw_calls;
    glBindVertexArray(0);
    glBindTexture(GL_TEXTURE_2D, 0);
}

}  // namespace mote::render
