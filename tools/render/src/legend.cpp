#include "legend.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "spanbench/render/colors.hpp"

namespace spanbench::render {

namespace {

cv::Scalar Bgr(const Rgb& c) { return cv::Scalar(c.b, c.g, c.r); }

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

// A translucent white panel, so the legend stays legible over any background.
void Panel(cv::Mat& bgr, cv::Rect r) {
    r &= cv::Rect(0, 0, bgr.cols, bgr.rows);
    if (r.area() <= 0) return;
    cv::Mat roi = bgr(r);
    cv::Mat white(roi.size(), roi.type(), cv::Scalar(255, 255, 255));
    cv::addWeighted(roi, 0.2, white, 0.8, 0.0, roi);
    cv::rectangle(bgr, r, cv::Scalar(90, 90, 90), 1, cv::LINE_AA);
}

void Legend(const Scene& scene, double s, cv::Mat& bgr) {
    if (scene.legend.empty()) return;
    const double font = 0.5 * s;
    const int thick = std::max(1, static_cast<int>(std::lround(s)));
    const int row = static_cast<int>(std::lround(22 * s)), pad = static_cast<int>(8 * s);
    const int swatch = static_cast<int>(std::lround(26 * s));
    int text_w = 0;
    for (const LegendEntry& e : scene.legend) {
        int base = 0;
        text_w = std::max(text_w, cv::getTextSize(e.text, kFont, font, thick, &base).width);
    }
    const int top = scene.title.empty() ? pad : pad + row + pad;
    const cv::Rect box(pad, top, swatch + text_w + 3 * pad,
                       static_cast<int>(scene.legend.size()) * row + pad);
    Panel(bgr, box);
    for (std::size_t i = 0; i < scene.legend.size(); ++i) {
        const LegendEntry& e = scene.legend[i];
        const int cy = box.y + pad / 2 + static_cast<int>(i) * row + row / 2;
        const int x0 = box.x + pad, x1 = x0 + swatch;
        const cv::Scalar c = Bgr(e.color);
        if (e.kind == LegendEntry::Kind::kLine) {
            cv::line(bgr, {x0, cy}, {x1, cy}, c, std::max(2, 3 * thick / 2 + 1), cv::LINE_AA);
        } else if (e.kind == LegendEntry::Kind::kPoint) {
            cv::circle(bgr, {(x0 + x1) / 2, cy}, std::max(3, row / 5), c, cv::FILLED, cv::LINE_AA);
        } else {
            cv::rectangle(bgr, cv::Rect(x0 + swatch / 4, cy - row / 4, swatch / 2, row / 2), c,
                          cv::FILLED);
        }
        cv::putText(bgr, e.text, {x1 + pad, cy + static_cast<int>(5 * s)}, kFont, font,
                    cv::Scalar(20, 20, 20), thick, cv::LINE_AA);
    }
}

void Title(const Scene& scene, double s, cv::Mat& bgr) {
    if (scene.title.empty()) return;
    const double font = 0.55 * s;
    const int thick = std::max(1, static_cast<int>(std::lround(s)));
    const int pad = static_cast<int>(8 * s);
    int base = 0;
    const cv::Size t = cv::getTextSize(scene.title, kFont, font, thick, &base);
    Panel(bgr, cv::Rect(pad, pad, t.width + 2 * pad, t.height + base + pad));
    cv::putText(bgr, scene.title, {2 * pad, pad + t.height + pad / 2}, kFont, font,
                cv::Scalar(20, 20, 20), thick, cv::LINE_AA);
}

void Bar(const ColorBar& bar, double s, cv::Mat& bgr) {
    if (!bar.enabled) return;
    const double font = 0.45 * s;
    const int thick = std::max(1, static_cast<int>(std::lround(s)));
    const int pad = static_cast<int>(std::lround(8 * s)), w = static_cast<int>(16 * s);
    const int h = bgr.rows / 3;
    char hi[32], lo[32];
    std::snprintf(hi, sizeof(hi), "%.3g", bar.hi);
    std::snprintf(lo, sizeof(lo), "%.3g", bar.lo);
    int base = 0;
    const cv::Size title = cv::getTextSize(bar.title, kFont, font, thick, &base);
    const int number_w = std::max(cv::getTextSize(hi, kFont, font, thick, &base).width,
                                  cv::getTextSize(lo, kFont, font, thick, &base).width);
    const int inner_w = std::max(title.width, w + pad + number_w);
    const cv::Rect box(bgr.cols - inner_w - 3 * pad, pad, inner_w + 2 * pad,
                       title.height + h + 3 * pad + base);
    Panel(bgr, box);
    cv::putText(bgr, bar.title, {box.x + pad, box.y + pad + title.height}, kFont, font,
                {20, 20, 20}, thick, cv::LINE_AA);
    const int x = box.x + pad, y = box.y + 2 * pad + title.height;
    for (int i = 0; i < h; ++i) {
        const Rgb c = ScalarColor(1.0 - static_cast<double>(i) / (h - 1));
        cv::line(bgr, {x, y + i}, {x + w - 1, y + i}, Bgr(c), 1);
    }
    cv::rectangle(bgr, cv::Rect(x, y, w, h), cv::Scalar(60, 60, 60), 1);
    cv::putText(bgr, hi, {x + w + pad / 2, y + title.height}, kFont, font, {20, 20, 20}, thick,
                cv::LINE_AA);
    cv::putText(bgr, lo, {x + w + pad / 2, y + h}, kFont, font, {20, 20, 20}, thick, cv::LINE_AA);
}

// Anchored labels, centred above their point, dark text on a white halo.
void WorldLabels(const Scene& scene, const Camera& camera, double s, cv::Mat& bgr) {
    const double font = 0.5 * s;
    const int thick = std::max(1, static_cast<int>(std::lround(s)));
    for (const TextLabel& l : scene.labels) {
        const Projection p = Project(camera, bgr.cols, bgr.rows, l.position);
        if (!p.visible) continue;
        int base = 0;
        const cv::Size t = cv::getTextSize(l.text, kFont, font, thick, &base);
        const cv::Point at(static_cast<int>(p.pixel.x()) - t.width / 2,
                           static_cast<int>(p.pixel.y()) - base);
        cv::putText(bgr, l.text, at, kFont, font, cv::Scalar(255, 255, 255), thick + 3,
                    cv::LINE_AA);
        cv::putText(bgr, l.text, at, kFont, font, cv::Scalar(30, 30, 30), thick, cv::LINE_AA);
    }
}

// Orthographic views only: a bar of a round length (1, 2 or 5 × 10^k m) near 15 % of the width.
void ScaleBar(const Camera& camera, double s, cv::Mat& bgr) {
    if (!camera.orthographic) return;
    const double m_per_px = camera.ortho_height_m / bgr.rows;
    const double target = 0.15 * bgr.cols * m_per_px;
    const double decade = std::pow(10.0, std::floor(std::log10(target)));
    double length = decade;
    for (double k : {2.0, 5.0}) {
        if (k * decade <= target) length = k * decade;
    }
    const int px = static_cast<int>(std::lround(length / m_per_px));
    const int pad = static_cast<int>(std::lround(10 * s));
    const int x = pad + static_cast<int>(std::lround(6 * s)), y = bgr.rows - 2 * pad;
    char text[32];
    std::snprintf(text, sizeof(text), "%g m", length);
    const double font = 0.45 * s;
    const int thick = std::max(1, static_cast<int>(std::lround(s)));
    int base = 0;
    const cv::Size t = cv::getTextSize(text, kFont, font, thick, &base);
    Panel(bgr, cv::Rect(pad, y - t.height - 2 * pad, px + 2 * pad + 2, t.height + 3 * pad));
    cv::rectangle(bgr, cv::Rect(x, y - 3, px, 6), cv::Scalar(30, 30, 30), cv::FILLED);
    cv::rectangle(bgr, cv::Rect(x + px / 2, y - 2, px - px / 2 - 1, 4), cv::Scalar(255, 255, 255),
                  cv::FILLED);
    cv::putText(bgr, text, {x + (px - t.width) / 2, y - pad / 2 - 3}, kFont, font,
                cv::Scalar(20, 20, 20), thick, cv::LINE_AA);
}

}  // namespace

void DrawOverlays(const Scene& scene, const Camera& camera, double scale, cv::Mat& bgr) {
    WorldLabels(scene, camera, scale, bgr);
    ScaleBar(camera, scale, bgr);
    Title(scene, scale, bgr);
    Legend(scene, scale, bgr);
    Bar(scene.color_bar, scale, bgr);
}

}  // namespace spanbench::render
