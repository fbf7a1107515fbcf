// What the renderer draws: batches of pre-coloured triangles, lines and points in world
// coordinates, plus the legend and colour bar stamped onto the finished image. Plain data, no GL.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace spanbench::render {

/// A colour; 4 bytes (alpha fixed at 255) so GL reads vertex colours on its aligned fast path.
struct Rgb {
    std::uint8_t r = 0, g = 0, b = 0;
    std::uint8_t a = 255;
    bool operator==(const Rgb& o) const { return r == o.r && g == o.g && b == o.b; }
};

struct Batch {
    enum class Kind { kTriangles, kLines, kPoints };  ///< kLines: vertex pairs (GL_LINES)
    Kind kind = Kind::kTriangles;
    std::vector<Eigen::Vector3f> positions;  ///< world frame
    std::vector<Rgb> colors;                 ///< one per position
    float size_px =
        1.0f;  ///< line width or point size in output pixels (scaled when supersampling)
    bool depth_test = true;  ///< false: drawn over everything before it (overlays)

    void Add(const Eigen::Vector3d& p, const Rgb& c) {
        positions.push_back(p.cast<float>());
        colors.push_back(c);
    }
};

struct LegendEntry {
    enum class Kind { kLine, kPoint, kBox };
    Kind kind = Kind::kLine;
    Rgb color;
    std::string text;
};

/// A vertical colour bar for scalar colourings (intensity, error), labelled with its range.
struct ColorBar {
    bool enabled = false;
    std::string title;
    double lo = 0.0;
    double hi = 1.0;
};

/// Text anchored at a world point (e.g. tower ids), projected with the camera and stamped on.
struct TextLabel {
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    std::string text;
};

struct Scene {
    std::vector<Batch> batches;  ///< drawn in order
    std::vector<TextLabel> labels;
    std::vector<LegendEntry> legend;
    ColorBar color_bar;
    std::string title;  ///< top-left caption ("" = none)
    Rgb background{236, 241, 246};
};

}  // namespace spanbench::render
