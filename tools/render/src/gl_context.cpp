#include "spanbench/render/gl_context.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <cstring>
#include <stdexcept>

#include "gl_api.hpp"

namespace spanbench::render {

const char* BackendName(Backend backend) {
    switch (backend) {
        case Backend::kAuto:
            return "auto";
        case Backend::kEgl:
            return "egl";
        case Backend::kOsmesa:
            return "osmesa";
    }
    return "?";
}

Backend ParseBackend(const std::string& name) {
    if (name == "auto") return Backend::kAuto;
    if (name == "egl") return Backend::kEgl;
    if (name == "osmesa") return Backend::kOsmesa;
    throw std::invalid_argument("unknown render backend '" + name + "' (auto, egl, osmesa)");
}

class GlContext::Impl {
  public:
    virtual ~Impl() = default;
    virtual void MakeCurrent() const = 0;
    Backend backend = Backend::kAuto;
    std::string description;
    std::string fallback_reason;
    GlApi api;
};

namespace {

/// dlopen that is never closed: llvmpipe keeps worker threads inside the library.
void* OpenLibrary(const std::string& name) {
    void* handle = ::dlopen(name.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
    if (handle == nullptr) {
        const char* e = ::dlerror();
        throw RenderError(e ? e : (name + ": cannot open"));
    }
    return handle;
}

template <typename F>
F Symbol(void* library, const char* name, const std::string& library_name) {
    void* p = ::dlsym(library, name);
    if (p == nullptr) throw RenderError(library_name + ": no symbol " + name);
    return reinterpret_cast<F>(p);
}

std::string Describe(const GlApi& gl, const char* prefix) {
    const auto* renderer = reinterpret_cast<const char*>(gl.GetString(GL_RENDERER));
    const auto* version = reinterpret_cast<const char*>(gl.GetString(GL_VERSION));
    if (renderer == nullptr || version == nullptr) throw RenderError("glGetString failed");
    return std::string(prefix) + ": " + renderer + ", " + version;
}

// EGL on EGL_PLATFORM_SURFACELESS_MESA: a context with no surface at all; the renderer draws
// into its own framebuffer object.
class EglImpl final : public GlContext::Impl {
  public:
    /// Throws RenderError; the destructor releases whatever was created before the failure.
    void Open(const std::string& library_name) {
        void* lib = OpenLibrary(library_name);
        auto get_proc = Symbol<PFNEGLGETPROCADDRESSPROC>(lib, "eglGetProcAddress", library_name);
        auto query = Symbol<PFNEGLQUERYSTRINGPROC>(lib, "eglQueryString", library_name);
        auto initialize = Symbol<PFNEGLINITIALIZEPROC>(lib, "eglInitialize", library_name);
        auto bind_api = Symbol<PFNEGLBINDAPIPROC>(lib, "eglBindAPI", library_name);
        auto create = Symbol<PFNEGLCREATECONTEXTPROC>(lib, "eglCreateContext", library_name);
        auto get_error = Symbol<PFNEGLGETERRORPROC>(lib, "eglGetError", library_name);
        make_current_ = Symbol<PFNEGLMAKECURRENTPROC>(lib, "eglMakeCurrent", library_name);
        destroy_ = Symbol<PFNEGLDESTROYCONTEXTPROC>(lib, "eglDestroyContext", library_name);
        terminate_ = Symbol<PFNEGLTERMINATEPROC>(lib, "eglTerminate", library_name);
        auto fail = [&](const std::string& what) {
            char code[32];
            std::snprintf(code, sizeof(code), " (EGL error 0x%04x)", get_error());
            throw RenderError(what + code);
        };

        const char* client = query(EGL_NO_DISPLAY, EGL_EXTENSIONS);
        if (client == nullptr || std::strstr(client, "EGL_MESA_platform_surfaceless") == nullptr) {
            fail("EGL_MESA_platform_surfaceless is not offered");
        }
        auto get_display =
            reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(get_proc("eglGetPlatformDisplayEXT"));
        if (get_display == nullptr) fail("no eglGetPlatformDisplayEXT");
        display_ = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        EGLint major = 0, minor = 0;
        if (display_ == EGL_NO_DISPLAY || !initialize(display_, &major, &minor)) {
            display_ = EGL_NO_DISPLAY;
            fail("eglInitialize on the surfaceless platform failed");
        }
        if (!bind_api(EGL_OPENGL_API)) fail("eglBindAPI(EGL_OPENGL_API) failed");
        // Configless (EGL_KHR_no_config_context): there is no surface to match.
        context_ = create(display_, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, nullptr);
        if (context_ == EGL_NO_CONTEXT) fail("eglCreateContext failed");
        MakeCurrent();
        const std::string missing =
            LoadGlApi([&](const char* n) { return reinterpret_cast<void*>(get_proc(n)); }, api);
        if (!missing.empty()) throw RenderError("EGL: no " + missing);
        backend = Backend::kEgl;
        description = Describe(api, "egl-surfaceless");
    }
    ~EglImpl() override {
        if (context_ != EGL_NO_CONTEXT) {
            make_current_(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
            destroy_(display_, context_);
        }
        if (display_ != EGL_NO_DISPLAY) terminate_(display_);
    }
    void MakeCurrent() const override {
        if (!make_current_(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
            throw RenderError("eglMakeCurrent without a surface failed");
        }
    }

  private:
    PFNEGLMAKECURRENTPROC make_current_ = nullptr;
    PFNEGLDESTROYCONTEXTPROC destroy_ = nullptr;
    PFNEGLTERMINATEPROC terminate_ = nullptr;
    EGLDisplay display_ = EGL_NO_DISPLAY;
    EGLContext context_ = EGL_NO_CONTEXT;
};

// OSMesa: Mesa's software off-screen context. It wants a client buffer; a 1×1 one serves, the
// drawing goes to the renderer's framebuffer object as with EGL.
class OsmesaImpl final : public GlContext::Impl {
  public:
    void Open(const std::string& library_name) {
        void* lib = OpenLibrary(library_name);
        using CreateFn = OSMesaContext (*)(GLenum, GLint, GLint, GLint, OSMesaContext);
        using ProcFn = OSMESAproc (*)(const char*);
        auto create = Symbol<CreateFn>(lib, "OSMesaCreateContextExt", library_name);
        auto get_proc = Symbol<ProcFn>(lib, "OSMesaGetProcAddress", library_name);
        make_current_ = Symbol<MakeCurrentFn>(lib, "OSMesaMakeCurrent", library_name);
        destroy_ = Symbol<DestroyFn>(lib, "OSMesaDestroyContext", library_name);
        context_ = create(OSMESA_RGBA, 24, 0, 0, nullptr);
        if (context_ == nullptr) throw RenderError("OSMesaCreateContextExt failed");
        MakeCurrent();
        const std::string missing =
            LoadGlApi([&](const char* n) { return reinterpret_cast<void*>(get_proc(n)); }, api);
        if (!missing.empty()) throw RenderError("OSMesa: no " + missing);
        backend = Backend::kOsmesa;
        description = Describe(api, "osmesa");
    }
    ~OsmesaImpl() override {
        if (context_ != nullptr) destroy_(context_);
    }
    void MakeCurrent() const override {
        if (!make_current_(context_, const_cast<unsigned char*>(pixel_), GL_UNSIGNED_BYTE, 1, 1)) {
            throw RenderError("OSMesaMakeCurrent failed");
        }
    }

  private:
    using MakeCurrentFn = GLboolean (*)(OSMesaContext, void*, GLenum, GLsizei, GLsizei);
    using DestroyFn = void (*)(OSMesaContext);
    MakeCurrentFn make_current_ = nullptr;
    DestroyFn destroy_ = nullptr;
    OSMesaContext context_ = nullptr;
    unsigned char pixel_[4] = {0, 0, 0, 0};
};

}  // namespace

GlContext::GlContext(const ContextOptions& options) {
    std::string reasons;
    if (options.backend != Backend::kOsmesa) {
        try {
            auto egl = std::make_unique<EglImpl>();
            egl->Open(options.egl_library);
            impl_ = std::move(egl);
        } catch (const RenderError& e) {
            reasons += std::string("egl: ") + e.what();
        }
    }
    if (!impl_ && options.backend != Backend::kEgl) {
        try {
            auto osmesa = std::make_unique<OsmesaImpl>();
            osmesa->Open(options.osmesa_library);
            impl_ = std::move(osmesa);
        } catch (const RenderError& e) {
            reasons += std::string(reasons.empty() ? "" : "; ") + "osmesa: " + e.what();
        }
    }
    if (!impl_) {
        throw RenderError(std::string("no headless OpenGL backend works (backend ") +
                          BackendName(options.backend) + "): " + reasons +
                          " — install libegl-mesa0 and libgl1-mesa-dri, or libosmesa6");
    }
    impl_->fallback_reason = reasons;
}

GlContext::~GlContext() = default;
GlContext::GlContext(GlContext&&) noexcept = default;
GlContext& GlContext::operator=(GlContext&&) noexcept = default;

Backend GlContext::backend() const { return impl_->backend; }
const std::string& GlContext::description() const { return impl_->description; }
const std::string& GlContext::fallback_reason() const { return impl_->fallback_reason; }
const GlApi& GlContext::gl() const { return impl_->api; }
void GlContext::MakeCurrent() const { impl_->MakeCurrent(); }

}  // namespace spanbench::render
