// A headless OpenGL 3.3 core context through EGL. Machines here have no GPU
// and no display, so the order is: Mesa's surfaceless platform (llvmpipe
// without any window system), then the EGL devices (how NVIDIA's driver runs
// headless), then the default display (whatever EGL_PLATFORM or the driver
// picks). Each failure is recorded so the final error says what was tried.

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include "mote/render/context.hpp"

namespace mote::render {

struct HeadlessContext::Handles {
    EGLDisplay display = EGL_NO_DISPLAY;
    EGLContext context = EGL_NO_CONTEXT;
    EGLSurface surface = EGL_NO_SURFACE;  // a 16x16 pbuffer, only without EGL_KHR_surfaceless_context
};

namespace {

const char* egl_error_name(EGLint code) {
    switch (code) {
        case EGL_SUCCESS: return "EGL_SUCCESS";
        case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
        case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
        case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
        case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
        case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
        case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
        case EGL_BAD_CURRENT_SURFACE: return "EGL_BAD_CURRENT_SURFACE";
        case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
        case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
        case EGL_BAD_NATIVE_PIXMAP: return "EGL_BAD_NATIVE_PIXMAP";
        case EGL_BAD_NATIVE_WINDOW: return "EGL_BAD_NATIVE_WINDOW";
        case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
        case EGL_BAD_SURFACE: return "EGL_BAD_SURFACE";
        case EGL_CONTEXT_LOST: return "EGL_CONTEXT_LOST";
        default: return "unknown EGL error";
    }
}

std::string failed(const char* call) { return std::string(call) + " failed: " + egl_error_name(eglGetError()); }

bool has_extension(const char* list, const char* name) {
    if (list == nullptr) return false;
    const std::size_t n = std::strlen(name);
    for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n) {
        const bool starts = p == list || p[-1] == ' ';
        const bool ends = p[n] == '\0' || p[n] == ' ';
        if (starts && ends) return true;
    }
    return false;
}

// eglInitialize is not reference counted: terminating a display ends every
// context on it. Count the contexts per display and terminate with the last.
std::mutex display_mutex;
std::vector<std::pair<EGLDisplay, int>> display_users;

void retain(EGLDisplay display) {
    std::lock_guard lock(display_mutex);
    for (auto& [d, n] : display_users) {
        if (d == display) {
            ++n;
            return;
        }
    }
    display_users.emplace_back(display, 1);
}

void release(EGLDisplay display) {
    std::lock_guard lock(display_mutex);
    for (auto it = display_users.begin(); it != display_users.end(); ++it) {
        if (it->first == display && --it->second == 0) {
            display_users.erase(it);
            eglTerminate(display);
            return;
        }
    }
}

bool display_in_use(EGLDisplay display) {
    std::lock_guard lock(display_mutex);
    return std::any_of(display_users.begin(), display_users.end(), [&](const auto& u) { return u.first == display; });
}

// A 3.3 core context on an initialised display, made current; the failure otherwise.
std::string make_context(EGLDisplay display, HeadlessContext::Handles& out) {
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display, &major, &minor)) return failed("eglInitialize");
    auto give_up = [&](std::string why) {
        if (!display_in_use(display)) eglTerminate(display);
        return why;
    };
    if (!eglBindAPI(EGL_OPENGL_API)) return give_up(failed("eglBindAPI(EGL_OPENGL_API)"));

    const char* extensions = eglQueryString(display, EGL_EXTENSIONS);
    const bool surfaceless = has_extension(extensions, "EGL_KHR_surfaceless_context");
    const EGLint config_attribs[] = {EGL_SURFACE_TYPE,
                                     surfaceless ? 0 : EGL_PBUFFER_BIT,
                                     EGL_RENDERABLE_TYPE,
                                     EGL_OPENGL_BIT,
                                     EGL_RED_SIZE,
                                     8,
                                     EGL_GREEN_SIZE,
                                     8,
                                     EGL_BLUE_SIZE,
                                     8,
                                     EGL_NONE};
    EGLConfig config = nullptr;
    EGLint count = 0;
    if (!eglChooseConfig(display, config_attribs, &config, 1, &count) || count == 0) {
        if (!surfaceless || !has_extension(extensions, "EGL_KHR_no_config_context")) {
            return give_up("no EGL config for desktop OpenGL with 8-bit RGB" +
                           std::string(surfaceless ? "" : " and pbuffers"));
        }
        config = EGL_NO_CONFIG_KHR;
    }

    const EGLint context_attribs[] = {
        EGL_CONTEXT_MAJOR_VERSION,           3,       EGL_CONTEXT_MINOR_VERSION, 3, EGL_CONTEXT_OPENGL_PROFILE_MASK,
        EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, context_attribs);
    if (context == EGL_NO_CONTEXT) return give_up(failed("eglCreateContext(OpenGL 3.3 core)"));

    EGLSurface surface = EGL_NO_SURFACE;
    if (!surfaceless) {
        const EGLint pbuffer_attribs[] = {EGL_WIDTH, 16, EGL_HEIGHT, 16, EGL_NONE};
        surface = eglCreatePbufferSurface(display, config, pbuffer_attribs);
        if (surface == EGL_NO_SURFACE) {
            eglDestroyContext(display, context);
            return give_up(failed("eglCreatePbufferSurface"));
        }
    }
    if (!eglMakeCurrent(display, surface, surface, context)) {
        std::string why = failed("eglMakeCurrent");
        if (surface != EGL_NO_SURFACE) eglDestroySurface(display, surface);
        eglDestroyContext(display, context);
        return give_up(why);
    }
    if (epoxy_gl_version() < 33) {
        const int version = epoxy_gl_version();
        eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        if (surface != EGL_NO_SURFACE) eglDestroySurface(display, surface);
        eglDestroyContext(display, context);
        return give_up("got OpenGL " + std::to_string(version / 10) + "." + std::to_string(version % 10) +
                       ", need 3.3");
    }
    out = {display, context, surface};
    retain(display);
    return {};
}

using Method = std::string (*)(HeadlessContext::Handles&);

std::string try_surfaceless(HeadlessContext::Handles& out) {
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!has_extension(client, "EGL_MESA_platform_surfaceless")) return "EGL_MESA_platform_surfaceless not offered";
    EGLDisplay display = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display == EGL_NO_DISPLAY) return failed("eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA)");
    return make_context(display, out);
}

std::string try_devices(HeadlessContext::Handles& out) {
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!has_extension(client, "EGL_EXT_platform_device") ||
        !(has_extension(client, "EGL_EXT_device_enumeration") || has_extension(client, "EGL_EXT_device_base"))) {
        return "EGL_EXT_platform_device or EGL_EXT_device_enumeration not offered";
    }
    EGLDeviceEXT devices[16];
    EGLint count = 0;
    if (!eglQueryDevicesEXT(16, devices, &count)) return failed("eglQueryDevicesEXT");
    if (count == 0) return "no EGL devices";
    std::string failures;
    for (EGLint i = 0; i < count; ++i) {
        EGLDisplay display = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
        std::string why = display == EGL_NO_DISPLAY ? failed("eglGetPlatformDisplay(EGL_PLATFORM_DEVICE_EXT)")
                                                    : make_context(display, out);
        if (why.empty()) return {};
        failures += (failures.empty() ? "device " : "; device ") + std::to_string(i) + ": " + why;
    }
    return failures;
}

std::string try_default(HeadlessContext::Handles& out) {
    EGLDisplay display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    if (display == EGL_NO_DISPLAY) return failed("eglGetDisplay(EGL_DEFAULT_DISPLAY)");
    return make_context(display, out);
}

struct NamedMethod {
    const char* key;
    const char* description;
    Method method;
};

constexpr NamedMethod kMethods[] = {
    {"surfaceless", "EGL surfaceless platform (EGL_MESA_platform_surfaceless)", try_surfaceless},
    {"device", "EGL devices (EGL_EXT_platform_device)", try_devices},
    {"default", "EGL default display (eglGetDisplay(EGL_DEFAULT_DISPLAY))", try_default},
};

}  // namespace

std::unique_ptr<HeadlessContext> HeadlessContext::create(std::vector<ContextAttempt>* attempts) {
    const char* only = std::getenv("MOTE_EGL_METHOD");
    std::vector<ContextAttempt> tried;
    // libepoxy aborts the process when it cannot load libEGL; look first, so
    // a machine without it gets an error message instead.
    if (dlopen("libEGL.so.1", RTLD_LAZY | RTLD_GLOBAL) == nullptr) {
        const char* why = dlerror();
        tried.push_back({"loading libEGL.so.1", why ? why : "not found"});
        if (attempts) *attempts = std::move(tried);
        return nullptr;
    }
    for (const NamedMethod& m : kMethods) {
        if (only != nullptr && *only != '\0' && std::strcmp(only, m.key) != 0) continue;
        auto handles = std::make_unique<Handles>();
        const std::string why = m.method(*handles);
        tried.push_back({m.description, why});
        if (why.empty()) {
            if (attempts) *attempts = std::move(tried);
            const char* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
            const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
            std::string description = std::string("OpenGL ") + (version ? version : "?") + ", " +
                                      (renderer ? renderer : "?") + ", through the " + m.description;
            return std::unique_ptr<HeadlessContext>(new HeadlessContext(std::move(handles), std::move(description)));
        }
    }
    if (tried.empty()) {
        tried.push_back({std::string("MOTE_EGL_METHOD=") + only, "not a method: use surfaceless, device or default"});
    }
    if (attempts) *attempts = std::move(tried);
    return nullptr;
}

std::string HeadlessContext::describe_failure(const std::vector<ContextAttempt>& attempts) {
    std::string message = "could not create a headless OpenGL 3.3 core context. Tried:";
    for (const ContextAttempt& a : attempts) message += "\n  - " + a.method + ": " + a.failure;
    message += "\nNeeds libEGL with a driver: on Debian, libegl1 and libgl1-mesa-dri (llvmpipe renders without a GPU).";
    return message;
}

HeadlessContext::HeadlessContext(std::unique_ptr<Handles> handles, std::string description)
    : handles_(std::move(handles)), description_(std::move(description)) {}

HeadlessContext::~HeadlessContext() {
    if (!handles_ || handles_->display == EGL_NO_DISPLAY) return;
    if (eglGetCurrentContext() == handles_->context) {
        eglMakeCurrent(handles_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
    if (handles_->surface != EGL_NO_SURFACE) eglDestroySurface(handles_->display, handles_->surface);
    eglDestroyContext(handles_->display, handles_->context);
    release(handles_->display);
}

void HeadlessContext::make_current() {
    eglMakeCurrent(handles_->display, handles_->surface, handles_->surface, handles_->context);
}

}  // namespace mote::render
