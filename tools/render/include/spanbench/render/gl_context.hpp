// A headless OpenGL context: EGL on Mesa's surfaceless platform first (llvmpipe, no X server,
// no window), OSMesa second. Both libraries are opened at run time, so a machine without one
// of them still renders with the other, and a machine with neither gets one clear error.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

namespace spanbench::render {

struct GlApi;

enum class Backend { kAuto, kEgl, kOsmesa };
const char* BackendName(Backend backend);
/// "auto", "egl" or "osmesa"; throws std::invalid_argument otherwise.
Backend ParseBackend(const std::string& name);

struct ContextOptions {
    Backend backend = Backend::kAuto;  ///< kAuto: EGL, then OSMesa
    std::string egl_library = "libEGL.so.1";
    std::string osmesa_library = "libOSMesa.so.8";
};

/// No backend could give a context; what() lists every attempt and why it failed.
class RenderError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// Move-only owner of one current context (on the creating thread) and its entry points.
class GlContext {
  public:
    /// Throws RenderError when no allowed backend works.
    explicit GlContext(const ContextOptions& options = {});
    ~GlContext();
    GlContext(GlContext&&) noexcept;
    GlContext& operator=(GlContext&&) noexcept;
    GlContext(const GlContext&) = delete;
    GlContext& operator=(const GlContext&) = delete;

    Backend backend() const;
    /// e.g. "egl-surfaceless: llvmpipe (LLVM 15.0.6, 256 bits), 4.5 (Compatibility Profile)".
    const std::string& description() const;
    /// Why the backends tried before this one failed ("" when the first one worked).
    const std::string& fallback_reason() const;
    const GlApi& gl() const;
    /// Makes this context current on the calling thread.
    void MakeCurrent() const;

    class Impl;

  private:
    std::unique_ptr<Impl> impl_;
};

}  // namespace spanbench::render
