// The point-to-structure information behind csm/ndt/gicp's status (degeneracy.hpp), on
// analytic scenes: a wire leaves its own direction free, a plane two, a corner none.
#include "degeneracy.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "method_common.hpp"

namespace spanbench::localizer {
namespace {

std::vector<Eigen::Vector3f> Line(const Eigen::Vector3f& origin, const Eigen::Vector3f& dir,
                                  float length, float step) {
    std::vector<Eigen::Vector3f> pts;
    for (float s = -length / 2; s <= length / 2; s += step) pts.push_back(origin + s * dir);
    return pts;
}

std::vector<Eigen::Vector3f> Plane(const Eigen::Vector3f& origin, const Eigen::Vector3f& u,
                                   const Eigen::Vector3f& v, float size, float step) {
    std::vector<Eigen::Vector3f> pts;
    for (float a = -size / 2; a <= size / 2; a += step)
        for (float b = -size / 2; b <= size / 2; b += step) pts.push_back(origin + a * u + b * v);
    return pts;
}

// Three 20 m planes meeting at a corner (ground and two walls).
std::vector<Eigen::Vector3f> Corner() {
    auto target = Plane({0, 0, 0}, Eigen::Vector3f::UnitX(), Eigen::Vector3f::UnitY(), 20, 0.3f);
    for (const auto& p :
         Plane({10, 0, 10}, Eigen::Vector3f::UnitY(), Eigen::Vector3f::UnitZ(), 20, 0.3f))
        target.push_back(p);
    for (const auto& p :
         Plane({0, 10, 10}, Eigen::Vector3f::UnitX(), Eigen::Vector3f::UnitZ(), 20, 0.3f))
        target.push_back(p);
    return target;
}

Degeneracy Evaluate(const std::vector<Eigen::Vector3f>& target) {
    const IntegrityConfig config;
    return StructureInformation(target, config).Evaluate(target, Eigen::Isometry3d::Identity());
}

TEST(IntegrityDegeneracy, AWireLeavesItsDirectionFree) {
    // Two parallel wires (a single one also leaves the roll about it free).
    auto target = Line({0, 0, 10}, Eigen::Vector3f::UnitX(), 60, 0.2f);
    const auto second = Line({0, 5, 12}, Eigen::Vector3f::UnitX(), 60, 0.2f);
    target.insert(target.end(), second.begin(), second.end());
    const Degeneracy d = Evaluate(target);
    EXPECT_GT(d.matched, 100);
    EXPECT_LT(d.translation_ratio, 1e-6);
    EXPECT_GT(d.translation_sigma_m, 10.0);  // along the wires: nothing pins it
    // The weakest direction is the translation along the wires.
    EXPECT_GT(std::abs(d.weakest_direction[0]), 0.99);
}

TEST(IntegrityDegeneracy, AGroundPlaneLeavesTheHorizontalFree) {
    const Degeneracy d =
        Evaluate(Plane({0, 0, 0}, Eigen::Vector3f::UnitX(), Eigen::Vector3f::UnitY(), 40, 0.3f));
    EXPECT_LT(d.translation_ratio, 1e-6);
}

TEST(IntegrityDegeneracy, ACornerOfThreePlanesPinsEverything) {
    const Degeneracy d = Evaluate(Corner());
    EXPECT_GT(d.translation_ratio, 0.1);
    // Each plane's points pin its normal: the information's trace counts them, 1/sigma^2 each.
    const double trace = d.information.topLeftCorner<3, 3>().trace();
    EXPECT_GT(trace, d.matched / (2 * 0.03 * 0.03));
}

// The covariance the information implies is its inverse; a wire's free direction has none.
TEST(IntegrityDegeneracy, CovarianceIsTheInformationsInverseWhereItPinsEverything) {
    const Degeneracy d = Evaluate(Corner());
    Eigen::Matrix<double, 6, 6> p;
    ASSERT_TRUE(IntegrityMonitor::Covariance(d, &p));
    EXPECT_LT((p * d.information - Eigen::Matrix<double, 6, 6>::Identity()).norm(), 1e-6);
    const Degeneracy wire = Evaluate(Line({0, 0, 20}, Eigen::Vector3f::UnitX(), 60, 0.1f));
    EXPECT_FALSE(IntegrityMonitor::Covariance(wire, &p));
}

// The map's own error adds to the position block only (sigma^2 on the diagonal).
TEST(IntegrityDegeneracy, MapErrorAddsToThePositionBlock) {
    Eigen::Matrix<double, 6, 6> p = Eigen::Matrix<double, 6, 6>::Identity() * 1e-4;
    AddMapError({0.03, 0.05}, &p);
    EXPECT_NEAR(p(0, 0), 1e-4 + 9e-4, 1e-15);
    EXPECT_NEAR(p(1, 1), 1e-4 + 9e-4, 1e-15);
    EXPECT_NEAR(p(2, 2), 1e-4 + 25e-4, 1e-15);
    EXPECT_EQ(p(3, 3), 1e-4);
    EXPECT_EQ(p(0, 1), 0.0);
}

TEST(IntegrityDegeneracy, BlobsAndEmptyScansCarryNoInformation) {
    std::vector<Eigen::Vector3f> blob;  // a filled cube: no flat axis anywhere
    for (float x = 0; x < 3; x += 0.25f)
        for (float y = 0; y < 3; y += 0.25f)
            for (float z = 0; z < 3; z += 0.25f) blob.push_back({x, y, z});
    const StructureInformation info(blob, IntegrityConfig{});
    const Degeneracy inside = info.Evaluate({{1.5f, 1.5f, 1.5f}}, Eigen::Isometry3d::Identity());
    EXPECT_EQ(inside.matched, 0);
    EXPECT_EQ(inside.translation_ratio, 0.0);
    EXPECT_TRUE(std::isinf(inside.translation_sigma_m));  // nothing pins any direction
    EXPECT_EQ(info.Evaluate({}, Eigen::Isometry3d::Identity()).matched, 0);
}

TEST(IntegrityMonitor, DegradedWhenDegenerateLostAfterTheConfiguredTime) {
    IntegrityConfig config;
    config.lost_after_s = 1.0;
    IntegrityMonitor monitor(config, 0.0);
    Degeneracy good;
    good.translation_ratio = 0.5;
    Degeneracy degenerate;  // relatively weak, and weak in metres
    degenerate.translation_ratio = 1e-4;
    degenerate.translation_sigma_m = 1.0;
    // Relatively weak but pinned to 1 cm (a tower face among thousands of wire points): ok.
    Degeneracy pinned = degenerate;
    pinned.translation_sigma_m = 0.01;
    EXPECT_EQ(monitor.Grade(0.05, true, pinned), Status::kOk);
    EXPECT_EQ(monitor.Grade(0.06, true, Degeneracy{}), Status::kDegraded);  // no information
    EXPECT_EQ(monitor.Grade(0.1, true, good), Status::kOk);
    EXPECT_EQ(monitor.Grade(0.2, true, degenerate), Status::kDegraded);
    EXPECT_EQ(monitor.Grade(0.9, false, good), Status::kDegraded);  // 0.7 s without a fit
    EXPECT_EQ(monitor.Grade(1.3, false, good), Status::kLost);      // 1.1 s
    EXPECT_EQ(monitor.Grade(1.4, true, good), Status::kOk);         // it recovers by itself
}

}  // namespace
}  // namespace spanbench::localizer
