#include "app/platform/egl_context.h"

#include "render/gl/debug_output.h"
#include "render/log.h"

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <dlfcn.h>

#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace cliphud {

struct EglContext::Native {
    EGLDisplay display = EGL_NO_DISPLAY;
    EGLContext context = EGL_NO_CONTEXT;
    std::string platform;
};

namespace {

bool hasExtension(const char* list, const char* name) {
    if (list == nullptr) {
        return false;
    }
    const std::size_t n = std::strlen(name);
    for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n) {
        bool startOk = p == list || p[-1] == ' ';
        bool endOk = p[n] == ' ' || p[n] == '\0';
        if (startOk && endOk) {
            return true;
        }
    }
    return false;
}

// Initialises `display` and makes a 4.5 core context on it; false (and cleaned up) on failure.
bool tryDisplay(EGLDisplay display, bool debug, EglContext::Native& out, std::string& why) {
    EGLint major = 0;
    EGLint minor = 0;
    if (display == EGL_NO_DISPLAY || !eglInitialize(display, &major, &minor)) {
        why = "eglInitialize failed";
        return false;
    }
    const EGLint configAttribs[] = {EGL_SURFACE_TYPE, 0, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                    EGL_NONE};
    EGLConfig config = nullptr;
    EGLint count = 0;
    if (!eglChooseConfig(display, configAttribs, &config, 1, &count) || count < 1) {
        why = "no EGL config for desktop OpenGL without a surface";
        eglTerminate(display);
        return false;
    }
    if (!eglBindAPI(EGL_OPENGL_API)) {
        why = "eglBindAPI(EGL_OPENGL_API) failed";
        eglTerminate(display);
        return false;
    }
    const EGLint contextAttribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                     4,
                                     EGL_CONTEXT_MINOR_VERSION,
                                     5,
                                     EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                     EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                     EGL_CONTEXT_OPENGL_DEBUG,
                                     debug ? EGL_TRUE : EGL_FALSE,
                                     EGL_NONE};
    EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttribs);
    if (context == EGL_NO_CONTEXT) {
        why = "the driver has no OpenGL 4.5 core context";
        eglTerminate(display);
        return false;
    }
    if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
        why = "eglMakeCurrent without a surface failed";
        eglDestroyContext(display, context);
        eglTerminate(display);
        return false;
    }
    out.display = display;
    out.context = context;
    return true;
}

} // namespace

EglContext::EglContext(int width, int height, bool debug) : mNative(std::make_unique<Native>()) {
    // epoxy aborts the process when libEGL is missing; find out first and say so.
    void* lib = dlopen("libEGL.so.1", RTLD_LAZY | RTLD_LOCAL);
    if (lib == nullptr) {
        const char* why = dlerror(); // may be null when a loader shim refused quietly
        throw PlatformError("cannot load libEGL.so.1 (install libegl1 and a GL driver): " +
                            std::string(why ? why : "not found"));
    }
    dlclose(lib);

    const char* clientExts = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    const char* forced = std::getenv("CLIPHUD_EGL_PLATFORM");
    std::string only = forced ? forced : "";
    std::string failures;

    bool wantDevice = only.empty() || only == "device";
    bool wantSurfaceless = only.empty() || only == "surfaceless";
    if (!wantDevice && !wantSurfaceless) {
        throw PlatformError("CLIPHUD_EGL_PLATFORM must be 'device' or 'surfaceless', not '" + only +
                            "'");
    }
    // NVIDIA lists EGL_EXT_device_base rather than EGL_EXT_device_enumeration.
    bool canEnumerate = hasExtension(clientExts, "EGL_EXT_device_enumeration") ||
                        hasExtension(clientExts, "EGL_EXT_device_base");
    if (wantDevice && canEnumerate && hasExtension(clientExts, "EGL_EXT_platform_device")) {
        EGLint count = 0;
        eglQueryDevicesEXT(0, nullptr, &count);
        std::vector<EGLDeviceEXT> devices(std::size_t(count > 0 ? count : 0));
        if (count > 0) {
            eglQueryDevicesEXT(count, devices.data(), &count);
        }
        for (EGLint i = 0; i < count && mNative->context == EGL_NO_CONTEXT; ++i) {
            EGLDisplay dpy =
                eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[std::size_t(i)], nullptr);
            std::string why;
            if (tryDisplay(dpy, debug, *mNative, why)) {
                mNative->platform = "EGL device " + std::to_string(i);
            } else {
                failures += "device " + std::to_string(i) + ": " + why + "; ";
            }
        }
    }
    if (mNative->context == EGL_NO_CONTEXT && wantSurfaceless &&
        hasExtension(clientExts, "EGL_MESA_platform_surfaceless")) {
        // eglGetPlatformDisplay (EGL 1.5) aborts in epoxy before a display exists: use EXT.
        EGLDisplay dpy =
            eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        std::string why;
        if (tryDisplay(dpy, debug, *mNative, why)) {
            mNative->platform = "EGL surfaceless";
        } else {
            failures += "surfaceless: " + why + "; ";
        }
    }
    if (mNative->context == EGL_NO_CONTEXT) {
        if (failures.empty() && (clientExts == nullptr || *clientExts == '\0')) {
            // glvnd's libEGL is there but no vendor library answered.
            failures = "libEGL found no GL driver (install one: libegl-mesa0 for Mesa, or the "
                       "GPU vendor's)";
        } else if (failures.empty()) {
            failures = "no EGL platform without a window system (client extensions: " +
                       std::string(clientExts) + ")";
        }
        throw PlatformError("no headless OpenGL 4.5 context: " + failures);
    }
    if (debug) {
        gl::installDebugOutput();
    }
    resize(width, height);
}

EglContext::~EglContext() {
    // GL objects must go while the context is still current.
    mFramebuffer = gl::Framebuffer();
    mColour = gl::Texture();
    mDepth = gl::Texture();
    if (mNative->context != EGL_NO_CONTEXT) {
        eglMakeCurrent(mNative->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(mNative->display, mNative->context);
        eglTerminate(mNative->display);
        eglReleaseThread();
    }
}

void EglContext::resize(int width, int height) {
    if (width <= 0 || height <= 0) {
        throw PlatformError("headless size must be at least 1x1, got " + std::to_string(width) +
                            "x" + std::to_string(height));
    }
    if (width == mWidth && height == mHeight) {
        return;
    }
    GLint maxSize = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
    if (width > maxSize || height > maxSize) {
        throw PlatformError("size " + std::to_string(width) + "x" + std::to_string(height) +
                            " is larger than this GPU allows (" + std::to_string(maxSize) + ")");
    }
    mColour = gl::Texture(GL_RGBA8, width, height);
    mDepth = gl::Texture(GL_DEPTH_COMPONENT24, width, height);
    mFramebuffer = gl::Framebuffer({&mColour}, &mDepth);
    mWidth = width;
    mHeight = height;
}

RenderTarget EglContext::target() const {
    return {mFramebuffer.name(), mWidth, mHeight};
}

void EglContext::present() {
    glFinish();
}

std::string EglContext::description() const {
    return mNative->platform + " | " + gl::contextDescription();
}

} // namespace cliphud
