// HeadlessRenderer: an EGL context, an offscreen framebuffer and a Renderer.
// The renderer draws (multisampled when samples > 1) into its own frame
// target and writes the finished picture into this framebuffer, read back.

#include <algorithm>
#include <cstring>
#include <string>

#include <epoxy/gl.h>

#include "mote/render/renderer.hpp"

#include "gl_objects.hpp"

namespace mote::render {
namespace {

struct Target {
    gl::Framebuffer framebuffer;
    gl::Renderbuffer color;

    static Target make(int width, int height) {
        Target t;
        t.framebuffer = gl::make_framebuffer();
        t.color = gl::make_renderbuffer();
        glBindFramebuffer(GL_FRAMEBUFFER, t.framebuffer.get());
        glBindRenderbuffer(GL_RENDERBUFFER, t.color.get());
        glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, t.color.get());
        glBindRenderbuffer(GL_RENDERBUFFER, 0);
        return t;
    }
};

}  // namespace

struct HeadlessRenderer::Impl {
    std::unique_ptr<HeadlessContext> context;  // destroyed last (declared first)
    std::unique_ptr<Renderer> renderer;
    Target target;  // the finished frame, read back
    int width = 0, height = 0;
    std::vector<std::uint8_t> row;  // scratch for flipping rows

    ~Impl() {
        // GL objects need their context current to be deleted.
        if (context) context->make_current();
        renderer.reset();
        target = {};
    }
};

std::unique_ptr<HeadlessRenderer> HeadlessRenderer::create(int width, int height, int samples, std::string* error) {
    auto fail = [&](std::string why) -> std::unique_ptr<HeadlessRenderer> {
        if (error) *error = std::move(why);
        return nullptr;
    };
    if (width <= 0 || height <= 0) return fail("image size must be positive");
    std::vector<ContextAttempt> attempts;
    auto impl = std::make_unique<Impl>();
    impl->context = HeadlessContext::create(&attempts);
    if (!impl->context) return fail(HeadlessContext::describe_failure(attempts));

    GLint max_size = 0, max_samples = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
    glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
    if (width > max_size || height > max_size) {
        return fail("image size " + std::to_string(width) + "x" + std::to_string(height) +
                    " is over this OpenGL's limit of " + std::to_string(max_size));
    }
    samples = std::clamp(samples, 1, std::max(1, static_cast<int>(max_samples)));

    std::string why;
    impl->renderer = Renderer::create(&why);
    if (!impl->renderer) return fail(why);
    impl->width = width;
    impl->height = height;
    impl->renderer->set_samples(samples);
    impl->target = Target::make(width, height);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        return fail("offscreen framebuffer incomplete");
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return std::unique_ptr<HeadlessRenderer>(new HeadlessRenderer(std::move(impl)));
}

HeadlessRenderer::HeadlessRenderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
HeadlessRenderer::~HeadlessRenderer() = default;

int HeadlessRenderer::width() const { return impl_->width; }
int HeadlessRenderer::height() const { return impl_->height; }
Renderer& HeadlessRenderer::renderer() { return *impl_->renderer; }
const HeadlessContext& HeadlessRenderer::context() const { return *impl_->context; }

void HeadlessRenderer::render(const ViewDesc& view, std::span<const EmitterDraw> emitters, Image& out) {
    Impl& m = *impl_;
    m.context->make_current();
    glBindFramebuffer(GL_FRAMEBUFFER, m.target.framebuffer.get());
    m.renderer->draw(view, emitters, m.width, m.height);

    const GLuint read_from = m.target.framebuffer.get();
    if (out.width != m.width || out.height != m.height) out = Image(m.width, m.height);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, read_from);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, m.width, m.height, GL_RGBA, GL_UNSIGNED_BYTE, out.pixels.data());
    glBindFramebuffer(GL_FRAMEBUFFER, 0);

    // OpenGL's rows start at the bottom; images start at the top.
    const std::size_t stride = static_cast<std::size_t>(m.width) * 4u;
    m.row.resize(stride);
    for (int y = 0; y < m.height / 2; ++y) {
        std::uint8_t* a = out.pixels.data() + static_cast<std::size_t>(y) * stride;
        std::uint8_t* b = out.pixels.data() + static_cast<std::size_t>(m.height - 1 - y) * stride;
        std::memcpy(m.row.data(), a, stride);
        std::memcpy(a, b, stride);
        std::memcpy(b, m.row.data(), stride);
    }
}

Image HeadlessRenderer::render(const ViewDesc& view, std::span<const EmitterDraw> emitters) {
    Image image;
    render(view, emitters, image);
    return image;
}

}  // namespace mote::render
