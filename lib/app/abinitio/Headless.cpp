#include "abinitio/Headless.h"

#include <epoxy/egl.h>

#include <new>

#include "abinitio/ContextResources.h"
#include "abinitio/DemoRunner.h"
#include "abinitio/FileCheck.h"

namespace abinitio {

namespace {

struct HeadlessContext {
    EGLDisplay display = EGL_NO_DISPLAY;
    EGLContext context = EGL_NO_CONTEXT;
    // Draw's and Text's programs, fonts, location cache, default framebuffer of this context.
    // Never freed at exit unless released: by then EGL may be gone.
    ContextResources *resources = nullptr;
};

EGLDisplay sharedDisplay = EGL_NO_DISPLAY;
HeadlessContext contexts[2];  // indexed by Profile

// The surfaceless display: plain eglGetDisplay would pick X11 and fail without DISPLAY.
EGLDisplay OpenDisplay(std::string *error) {
    if (sharedDisplay != EGL_NO_DISPLAY) return sharedDisplay;
    EGLDisplay d = EGL_NO_DISPLAY;
    if (epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_MESA_platform_surfaceless"))
        d = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (d == EGL_NO_DISPLAY && epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_EXT_platform_device")) {
        EGLDeviceEXT devices[8];
        EGLint n = 0;
        if (eglQueryDevicesEXT(8, devices, &n) && n > 0)
            d = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[0], nullptr);
    }
    EGLint major = 0, minor = 0;
    if (d == EGL_NO_DISPLAY || !eglInitialize(d, &major, &minor)) {
        if (error)
            *error =
                "no usable OpenGL: EGL has no surfaceless or device display (install Mesa's libegl-mesa0)";
        return EGL_NO_DISPLAY;
    }
    return sharedDisplay = d;
}

}  // namespace

bool MakeHeadlessContextCurrent(Profile profile, std::string *error) {
    HeadlessContext &hc = contexts[int(profile)];
    if (hc.context == EGL_NO_CONTEXT) {
        EGLDisplay d = OpenDisplay(error);
        if (d == EGL_NO_DISPLAY) return false;
        if (!eglBindAPI(EGL_OPENGL_API)) {
            if (error) *error = "no usable OpenGL: EGL cannot bind the desktop OpenGL API";
            return false;
        }
        EGLint profileBit = profile == Profile::Core ? EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT
                                                     : EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT;
        for (int minor : {5, 3, 1}) {
            EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                   4,
                                   EGL_CONTEXT_MINOR_VERSION,
                                   minor,
                                   EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                   profileBit,
                                   EGL_CONTEXT_OPENGL_FORWARD_COMPATIBLE,
                                   profile == Profile::Core ? EGL_TRUE : EGL_FALSE,
                                   EGL_NONE};
            hc.context = eglCreateContext(d, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attributes);
            if (hc.context != EGL_NO_CONTEXT) break;
        }
        if (hc.context == EGL_NO_CONTEXT) {
            if (error)
                *error = std::string("no usable OpenGL: cannot create an OpenGL 4.1+ ") +
                         (profile == Profile::Core ? "core" : "compatibility") + " context through EGL";
            return false;
        }
        hc.display = d;
        hc.resources = new ContextResources;
    }
    if (!eglMakeCurrent(hc.display, EGL_NO_SURFACE, EGL_NO_SURFACE, hc.context)) {
        if (error) *error = "cannot make the headless OpenGL context current";
        return false;
    }
    SetCurrentResources(hc.resources);
    return true;
}

void ReleaseHeadlessContexts() {
    if (sharedDisplay == EGL_NO_DISPLAY) return;
    eglMakeCurrent(sharedDisplay, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    for (HeadlessContext &hc : contexts) {
        if (hc.context == EGL_NO_CONTEXT) continue;
        // Its fonts and programs go while it is current; a later context may reuse their names.
        if (eglMakeCurrent(hc.display, EGL_NO_SURFACE, EGL_NO_SURFACE, hc.context)) delete hc.resources;
        SetCurrentResources(nullptr);
        eglMakeCurrent(hc.display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(hc.display, hc.context);
        hc = HeadlessContext();
    }
    eglTerminate(sharedDisplay);
    sharedDisplay = EGL_NO_DISPLAY;
}

bool RenderDemo(const RenderRequest &request, RenderResult &result, std::string *error) {
    const DemoInfo *info = request.info ? request.info : FindDemo(request.id);
    if (!info) {
        if (error) *error = "unknown demo '" + request.id + "' (abinitio list shows the ids)";
        return false;
    }
    if (!info->HasVariant(request.variant)) {
        if (error) *error = "demo '" + request.id + "' has no variant '" + request.variant + "'";
        return false;
    }
    if (!MakeHeadlessContextCurrent(info->profile, error)) return false;
    EnableDebugOutput();
    while (glGetError() != GL_NO_ERROR) {
    }
    ResetGLErrorCount();
    RenderTarget target;
    if (!target.Create(request.width, request.height, request.samples, error)) return false;
    SetDefaultFramebuffer(target.DrawFramebuffer());
    bool ok = true;
    {
        DemoRunner runner;
        BindDefaultFramebuffer();
        if (!runner.Start(*info, request.variant, request.width, request.height, error)) {
            ok = false;
        } else {
            // A frame before each event, as a real loop would draw, so demos see consistent state;
            // events within 1 ms of the last frame arrive together, as a real loop delivers all that
            // came since its last frame (so a million-event script does not draw a million frames).
            bool drawn = false;
            double frameTime = 0;
            for (const Event &e : request.events) {
                if (e.time > request.time) break;
                if (!drawn || e.time - frameTime >= 0.001) {
                    runner.Display(e.time);
                    drawn = true, frameTime = e.time;
                }
                runner.Dispatch(e);
            }
            runner.Display(request.time);
            glFinish();
            try {
                result.image = target.Read();
                result.status = runner.demo()->Status();
            } catch (const std::bad_alloc &) {
                if (error)
                    *error = "out of memory for the " + std::to_string(request.width) + "x" +
                             std::to_string(request.height) + " picture read back (" +
                             SizeInWords(uintmax_t(request.width) * uintmax_t(request.height) * 4) + ")";
                ok = false;
            }
        }
    }
    PrintGLErrors("after render");
    result.glErrors = GLErrorCount();
    SetDefaultFramebuffer(0);
    return ok;
}

}  // namespace abinitio
