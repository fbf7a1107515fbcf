// The renderer on a known scene: what lands where, determinism, headless back-ends and their
// fallback.
#include "spanbench/render/renderer.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "scene_fixture.hpp"
#include "spanbench/render/colors.hpp"
#include "spanbench/render/scene_builder.hpp"

namespace spanbench::render {
namespace {

using testing::FacingTowerCamera;
using testing::OneTowerWorld;

class RendererTest : public ::testing::Test {
  protected:
    void SetUp() override { ::unsetenv("DISPLAY"); }  // no X server, ever
    static Scene KnownScene() {
        static const worlds::World world = OneTowerWorld();
        Scene s;
        AddWorld(world, WorldStyle{}, s);
        return s;
    }
    static RenderOptions SmallOptions() {
        RenderOptions o;
        o.width_px = 320;
        o.height_px = 240;
        return o;
    }
};

int Difference(const Rgb& a, const Rgb& b) {
    return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
}

TEST_F(RendererTest, TowerPixelHasTheTowersShadedColour) {
    Renderer renderer;
    const Scene scene = KnownScene();
    const RenderOptions o = SmallOptions();
    const Image img = renderer.Render(scene, FacingTowerCamera(), o);
    ASSERT_EQ(img.width, 320);
    ASSERT_EQ(img.height, 240);

    // The west face (normal −x) faces the camera; its centre projects to the image centre.
    const Projection p = Project(FacingTowerCamera(), o.width_px, o.height_px, {-2, 0, 15});
    ASSERT_TRUE(p.visible);
    EXPECT_NEAR(p.pixel.x(), 160.0, 1e-6);
    EXPECT_NEAR(p.pixel.y(), 120.0, 1e-6);
    const Rgb expected = Shade(SurfaceColor(worlds::Label::kTower), {-1, 0, 0}, Lighting{});
    const Rgb got = img.At(static_cast<int>(p.pixel.x()), static_cast<int>(p.pixel.y()));
    EXPECT_LE(Difference(got, expected), 2)
        << "got " << int(got.r) << "," << int(got.g) << "," << int(got.b);

    // Sky above the tower keeps the background colour.
    const Projection sky = Project(FacingTowerCamera(), o.width_px, o.height_px, {0, 0, 40});
    ASSERT_TRUE(sky.visible);
    EXPECT_EQ(img.At(static_cast<int>(sky.pixel.x()), static_cast<int>(sky.pixel.y())),
              scene.background);
}

TEST_F(RendererTest, ImageIsNotBlankAndTheWireIsDrawn) {
    Renderer renderer;
    const Scene scene = KnownScene();
    const RenderOptions o = SmallOptions();
    const Image img = renderer.Render(scene, FacingTowerCamera(), o);
    int non_background = 0;
    for (int y = 0; y < img.height; ++y) {
        for (int x = 0; x < img.width; ++x) non_background += !(img.At(x, y) == scene.background);
    }
    EXPECT_GT(non_background, img.width * img.height / 10);

    // Along the wire, some pixel is much darker than the sky (the conductor is near black).
    const worlds::World world = OneTowerWorld();
    int darkest = 255;
    for (double s = 20.0; s < 60.0; s += 1.0) {
        const Projection p =
            Project(FacingTowerCamera(), o.width_px, o.height_px, world.wires[0].curve.Point(s));
        if (!p.visible) continue;
        const Rgb c = img.At(static_cast<int>(p.pixel.x()), static_cast<int>(p.pixel.y()));
        darkest = std::min(darkest, static_cast<int>(c.g));
    }
    EXPECT_LT(darkest, scene.background.g - 60);
}

TEST_F(RendererTest, SameInputGivesIdenticalPng) {
    const Scene scene = KnownScene();
    const RenderOptions o = SmallOptions();
    const auto dir = std::filesystem::temp_directory_path();
    const std::string a = (dir / "spanbench_render_a.png").string();
    const std::string b = (dir / "spanbench_render_b.png").string();
    {
        Renderer r1;
        WritePng(r1.Render(scene, FacingTowerCamera(), o), a);
    }
    Renderer r2;
    r2.Render(scene, FacingTowerCamera(), SmallOptions());  // warm the framebuffer first
    WritePng(r2.Render(scene, FacingTowerCamera(), o), b);
    auto bytes = [](const std::string& p) {
        std::ifstream in(p, std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(in), {});
    };
    const std::string pa = bytes(a), pb = bytes(b);
    EXPECT_GT(pa.size(), 1000u);
    EXPECT_EQ(pa, pb);
    std::filesystem::remove(a);
    std::filesystem::remove(b);
}

TEST_F(RendererTest, EglAndOsmesaDrawTheSamePixels) {
    const Scene scene = KnownScene();
    ContextOptions egl, osmesa;
    egl.backend = Backend::kEgl;
    osmesa.backend = Backend::kOsmesa;
    Renderer re(egl);
    ASSERT_EQ(re.context().backend(), Backend::kEgl) << re.context().description();
    const Image a = re.Render(scene, FacingTowerCamera(), SmallOptions());
    Renderer ro(osmesa);
    ASSERT_EQ(ro.context().backend(), Backend::kOsmesa);
    const Image b = ro.Render(scene, FacingTowerCamera(), SmallOptions());
    // Both are llvmpipe here; on a machine whose EGL picks a GPU driver, pixels may differ.
    if (re.context().description().find("llvmpipe") == std::string::npos) {
        GTEST_SKIP() << "EGL runs on " << re.context().description();
    }
    EXPECT_EQ(a.rgb, b.rgb);
}

TEST_F(RendererTest, FallsBackToOsmesaWhenEglFails) {
    ContextOptions o;
    o.egl_library = "libEGL-not-installed.so.1";
    Renderer r(o);
    EXPECT_EQ(r.context().backend(), Backend::kOsmesa);
    EXPECT_NE(r.context().fallback_reason().find("egl"), std::string::npos);
    const Image img = r.Render(KnownScene(), FacingTowerCamera(), SmallOptions());
    EXPECT_EQ(img.width, 320);
}

TEST_F(RendererTest, ClearErrorWhenNoBackendWorks) {
    ContextOptions o;
    o.egl_library = "libEGL-not-installed.so.1";
    o.osmesa_library = "libOSMesa-not-installed.so.8";
    try {
        Renderer r(o);
        FAIL() << "expected RenderError";
    } catch (const RenderError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("egl: "), std::string::npos) << what;
        EXPECT_NE(what.find("osmesa: "), std::string::npos) << what;
        EXPECT_NE(what.find("libOSMesa-not-installed"), std::string::npos) << what;
    }
    // Forcing EGL when it is unavailable must not silently fall back.
    ContextOptions forced;
    forced.backend = Backend::kEgl;
    forced.egl_library = "libEGL-not-installed.so.1";
    EXPECT_THROW(Renderer{forced}, RenderError);
}

// A coarser terrain stride draws fewer triangles over exactly the same area.
TEST(SceneBuilderTest, TerrainStrideCoversTheSameGround) {
    worlds::World w;
    w.terrain.origin = {-50, -30};
    w.terrain.cell_m = 2.0;
    w.terrain.nx = 52;  // 51 cells: not a multiple of the stride
    w.terrain.ny = 31;
    for (int i = 0; i < w.terrain.nx * w.terrain.ny; ++i) w.terrain.z.push_back(0.1 * (i % 7));
    auto bounds = [&](int stride, std::size_t* n) {
        WorldStyle style;
        style.terrain_stride = stride;
        Scene s;
        AddWorld(w, style, s);
        *n = s.batches[0].positions.size();
        Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e9f), hi = -lo;
        for (const auto& p : s.batches[0].positions) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
        return std::pair{lo, hi};
    };
    std::size_t n1 = 0, n3 = 0;
    const auto [lo1, hi1] = bounds(1, &n1);
    const auto [lo3, hi3] = bounds(3, &n3);
    EXPECT_EQ(n1, 51u * 30u * 6u);
    EXPECT_EQ(n3, 17u * 10u * 6u);
    EXPECT_TRUE(lo1.head<2>().isApprox(lo3.head<2>()));
    EXPECT_TRUE(hi1.head<2>().isApprox(hi3.head<2>()));
    EXPECT_FLOAT_EQ(hi1.x(), 52.0f);
}

TEST_F(RendererTest, RejectsDegenerateSize) {
    Renderer r;
    RenderOptions o;
    o.width_px = 0;
    EXPECT_THROW(r.Render(KnownScene(), FacingTowerCamera(), o), RenderError);
}

}  // namespace
}  // namespace spanbench::render
