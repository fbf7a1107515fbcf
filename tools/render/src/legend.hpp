// Legend box, title and colour bar stamped onto the read-back image with OpenCV.
#pragma once

#include <opencv2/core.hpp>

#include "spanbench/render/camera.hpp"
#include "spanbench/render/scene.hpp"

namespace spanbench::render {

/// `bgr` is the final-resolution image; `scale` multiplies the text size (1 at 720 px high).
void DrawOverlays(const Scene& scene, const Camera& camera, double scale, cv::Mat& bgr);

}  // namespace spanbench::render
