#pragma once
/// A headless OpenGL 3.3 core context through EGL, with no display or window:
/// what `mote render` and the tests draw with. Mesa's llvmpipe serves it on
/// machines without a GPU. The editor brings its own (windowed) context instead.

#include <memory>
#include <string>
#include <vector>

namespace mote::render {

/// One way of getting a context that was tried, and why it failed.
struct ContextAttempt {
    std::string method;   ///< e.g. "EGL surfaceless platform (EGL_MESA_platform_surfaceless)"
    std::string failure;  ///< e.g. "eglInitialize failed: EGL_NOT_INITIALIZED"; empty if it worked
};

class HeadlessContext {
public:
    /// The context, current on the calling thread, or null with `attempts`
    /// saying what was tried. Tried in order: Mesa's surfaceless platform,
    /// each EGL device (EGL_EXT_platform_device, for GPU drivers without a
    /// display), then the default display. MOTE_EGL_METHOD=surfaceless,
    /// device or default tries only that one.
    static std::unique_ptr<HeadlessContext> create(std::vector<ContextAttempt>* attempts = nullptr);
    /// A message for people: "no OpenGL 3.3 context: tried A (why), B (why)...".
    static std::string describe_failure(const std::vector<ContextAttempt>& attempts);

    ~HeadlessContext();
    HeadlessContext(const HeadlessContext&) = delete;
    HeadlessContext& operator=(const HeadlessContext&) = delete;

    void make_current();
    /// "OpenGL 4.5 (Core Profile) Mesa 22.3.6, llvmpipe (LLVM 15.0.6, 256 bits)" and the method used.
    const std::string& description() const { return description_; }

    struct Handles;

private:
    explicit HeadlessContext(std::unique_ptr<Handles> handles, std::string description);
    std::unique_ptr<Handles> handles_;
    std::string description_;
};

}  // namespace mote::render
