// A rendered sequence goes into a readable Motion-JPEG AVI, and nothing is left under the final
// name when the writer is abandoned.
#include "spanbench/render/video.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/videoio.hpp>

#include "scene_fixture.hpp"
#include "spanbench/render/renderer.hpp"
#include "spanbench/render/scene_builder.hpp"

namespace spanbench::render {
namespace {

namespace fs = std::filesystem;

TEST(VideoTest, FramesRoundTripThroughTheAvi) {
    const worlds::World world = testing::OneTowerWorld();
    Scene scene;
    AddWorld(world, WorldStyle{}, scene);
    RenderOptions o;
    o.width_px = 160;
    o.height_px = 96;
    o.supersample = 1;
    Renderer renderer;
    const std::string path = (fs::temp_directory_path() / "spanbench_video_test.avi").string();
    {
        VideoFile video(path, 10.0, o.width_px, o.height_px);
        Camera c = testing::FacingTowerCamera();
        for (int i = 0; i < 3; ++i) {
            c.eye.y() = 5.0 * i;
            video.Write(renderer.Render(scene, c, o));
        }
        EXPECT_FALSE(fs::exists(path));  // not under its name until closed
        video.Close();
    }
    cv::VideoCapture in(path, cv::CAP_OPENCV_MJPEG);
    ASSERT_TRUE(in.isOpened());
    int frames = 0;
    cv::Mat f;
    while (in.read(f)) {
        EXPECT_EQ(f.cols, 160);
        EXPECT_EQ(f.rows, 96);
        ++frames;
    }
    EXPECT_EQ(frames, 3);
    fs::remove(path);

    {
        VideoFile abandoned(path, 10.0, o.width_px, o.height_px);
        abandoned.Write(renderer.Render(scene, testing::FacingTowerCamera(), o));
        RenderOptions other = o;
        other.width_px = 200;
        EXPECT_THROW(abandoned.Write(renderer.Render(scene, testing::FacingTowerCamera(), other)),
                     std::invalid_argument);
    }
    EXPECT_FALSE(fs::exists(path));
}

}  // namespace
}  // namespace spanbench::render
