// Off-screen rasteriser: draws a Scene from a Camera into a framebuffer object on a headless
// context (gl_context.hpp), reads it back, averages supersamples down and stamps the legend.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "spanbench/render/camera.hpp"
#include "spanbench/render/gl_context.hpp"
#include "spanbench/render/scene.hpp"

namespace spanbench::render {

struct RenderOptions {
    int width_px = 1280;
    int height_px = 720;
    int supersample = 3;       ///< anti-aliasing: draw at k× the size, area-average down (1 = off)
    double fog_start_m = 0.0;  ///< linear fog to the background colour; fog_end_m <= start: off
    double fog_end_m = 0.0;
    double legend_scale = 1.0;  ///< text size relative to a 720-pixel-high image
};

/// Row-major RGB, top row first.
struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgb;
    Rgb At(int x, int y) const {
        const std::size_t i = 3 * (static_cast<std::size_t>(y) * width + x);
        return {rgb[i], rgb[i + 1], rgb[i + 2]};
    }
};

class Renderer {
  public:
    /// Throws RenderError when no headless backend works.
    explicit Renderer(const ContextOptions& context = {});
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    /// Same scene, camera and options → the same pixels. Throws RenderError on a GL failure or
    /// a size the backend cannot allocate.
    Image Render(const Scene& scene, const Camera& camera, const RenderOptions& options);
    const GlContext& context() const { return context_; }

  private:
    void EnsureFramebuffer(int width, int height);
    void Draw(const Scene& scene, const Camera& camera, const RenderOptions& options, int k);

    GlContext context_;
    unsigned fbo_ = 0, color_ = 0, depth_ = 0;
    int fb_width_ = 0, fb_height_ = 0;
    std::vector<std::uint8_t> readback_;  ///< kept between renders: no 33 MB page faults each time
};

/// PNG via OpenCV, written under a temporary name and renamed. Throws std::runtime_error.
void WritePng(const Image& image, const std::string& path);

}  // namespace spanbench::render
