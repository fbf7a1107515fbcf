#include "spanbench/render/video.hpp"

#include <unistd.h>

#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>

#include "spanbench/common/atomic_file.hpp"

namespace spanbench::render {

struct VideoFile::Impl {
    std::string path, tmp;
    cv::Size size;
    cv::VideoWriter writer;
};

VideoFile::VideoFile(const std::string& path, double fps, int width_px, int height_px)
    : impl_(std::make_unique<Impl>()) {
    impl_->path = path;
    impl_->tmp = io::FileStage(path, ".avi");  // OpenCV picks the container by extension
    impl_->size = cv::Size(width_px, height_px);
    impl_->writer.open(impl_->tmp, cv::CAP_OPENCV_MJPEG,
                       cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps, impl_->size, true);
    if (!impl_->writer.isOpened()) {
        throw io::WriteError("cannot write " + path + ": the video writer does not open it");
    }
}

VideoFile::~VideoFile() {
    if (!impl_) return;
    impl_->writer.release();
    std::error_code ec;
    std::filesystem::remove(impl_->tmp, ec);
}

void VideoFile::Write(const Image& image) {
    if (image.width != impl_->size.width || image.height != impl_->size.height) {
        throw std::invalid_argument("video frame of another size");
    }
    cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.rgb.data()));
    cv::Mat bgr;
    cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
    impl_->writer.write(bgr);
    ++frames_;
}

void VideoFile::Close() {
    impl_->writer.release();
    io::CommitFileStage(impl_->tmp, impl_->path);
    impl_.reset();
}

}  // namespace spanbench::render
