// A frame sequence → Motion-JPEG AVI (OpenCV's built-in writer: no codec libraries needed),
// written under a temporary name and renamed by Close().
#pragma once

#include <memory>
#include <string>

#include "spanbench/render/renderer.hpp"

namespace spanbench::render {

class VideoFile {
  public:
    /// Throws std::runtime_error when the file cannot be opened.
    VideoFile(const std::string& path, double fps, int width_px, int height_px);
    ~VideoFile();  ///< without Close(): the partial file is removed
    VideoFile(const VideoFile&) = delete;
    VideoFile& operator=(const VideoFile&) = delete;

    /// Throws std::invalid_argument for an image of another size.
    void Write(const Image& image);
    /// Finishes the file and moves it to its name.
    void Close();
    int frames() const { return frames_; }

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    int frames_ = 0;
};

}  // namespace spanbench::render
