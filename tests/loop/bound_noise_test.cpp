// The bound's measurement model against closed forms: a plane return's residual along its
// normal is σ_r·cos θ at incidence θ, floored at grazing by the footprint's spread; a wire
// return's across-wire error is where the wire crossed the footprint (uniform within the
// wire's radius for a single ray; over the sub-rays' offsets for a footprint).
#include "spanbench/loop/bound_noise.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "spanbench/sim/lidar_config.hpp"

namespace spanbench::loop {
namespace {

constexpr double kSigma = 0.03;

// A beam along +x at 30 m: e_az = −y, e_el = +z (BeamOf of a point straight ahead).
BeamGeometry Ahead(double range_m = 30.0) {
    return BeamOf(Eigen::Vector3d(range_m, 0, 0), Eigen::Matrix3d::Identity(), kSigma);
}

TEST(BoundNoise, BeamOfSpansTheFootprintAsTheSimulatorDoes) {
    const BeamGeometry b = Ahead();
    EXPECT_NEAR((b.d - Eigen::Vector3d::UnitX()).norm(), 0.0, 1e-12);
    EXPECT_NEAR((b.e_az + Eigen::Vector3d::UnitY()).norm(), 0.0, 1e-12);
    EXPECT_NEAR((b.e_el - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-12);
    const BeamGeometry o = BeamOf(Eigen::Vector3d(3, -4, 5), Eigen::Matrix3d::Identity(), kSigma);
    EXPECT_NEAR(o.d.dot(o.e_az), 0.0, 1e-12);
    EXPECT_NEAR(o.d.dot(o.e_el), 0.0, 1e-12);
    EXPECT_NEAR(o.e_az.dot(o.e_el), 0.0, 1e-12);
    EXPECT_NEAR(o.range_m, std::sqrt(50.0), 1e-12);
}

TEST(BoundNoise, ThePlanesNormalResidualIsTheRangeNoiseTimesCosIncidence) {
    const std::vector<sim::SubRay> single = {sim::SubRay{}};
    for (const double deg : {0.0, 30.0, 60.0, 80.0}) {
        const double th = deg * M_PI / 180.0;
        // The face tilted by θ about z: its normal at θ from the beam.
        const Eigen::Vector3d n(-std::cos(th), std::sin(th), 0.0);
        EXPECT_NEAR(std::sqrt(PlaneResidualVariance(Ahead(), single, n)), kSigma * std::cos(th),
                    1e-6)
            << deg << "°";
        // A porous crown's free path 1/μ adds along the beam: (n·d)²/μ².
        EXPECT_NEAR(PlaneResidualVariance(Ahead(), single, n, 0.3),
                    std::pow(std::cos(th), 2) * (kSigma * kSigma + 1.0 / 0.09), 1e-9);
    }
}

// At grazing the footprint's own spread along n is the floor: r²·Var_w(h) for a face whose
// normal lies along the footprint's azimuth direction; at normal incidence there is none.
TEST(BoundNoise, AGrazingPlaneIsFlooredByTheFootprintsSpread) {
    const std::vector<sim::SubRay> fp = sim::BeamFootprint(sim::LidarConfig{});
    ASSERT_EQ(fp.size(), 8u);
    double m1 = 0.0, m2 = 0.0;
    for (const sim::SubRay& k : fp) m1 += k.weight * k.h_rad, m2 += k.weight * k.h_rad * k.h_rad;
    const double floor = 30.0 * 30.0 * (m2 - m1 * m1);
    std::printf("footprint floor at 30 m: %.4f m\n", std::sqrt(floor));
    EXPECT_NEAR(PlaneResidualVariance(Ahead(), fp, Eigen::Vector3d(0, 1, 0)), floor, 1e-12);
    EXPECT_NEAR(PlaneResidualVariance(Ahead(), fp, Eigen::Vector3d(-1, 0, 0)), kSigma * kSigma,
                1e-12);
    // The floor is the footprint's: about 0.6 mrad · r along the azimuth, half that in elevation.
    EXPECT_GT(std::sqrt(floor), 0.4e-3 * 30.0);
    EXPECT_LT(std::sqrt(floor), 0.8e-3 * 30.0);
}

TEST(BoundNoise, TheSnrFactorComesFromTheRecordedIntensity) {
    sim::ReturnEffectsConfig fx;
    EXPECT_DOUBLE_EQ(ReturnSigma(kSigma, fx, 10.0, 100.0, 100.0), kSigma);  // model off
    fx.range_noise_reference_energy = 1.0;
    fx.range_noise_max_factor = 4.0;
    // Intensity 10 at the reference range: E = 0.1, σ = σ_0·√(1/0.1).
    EXPECT_NEAR(ReturnSigma(kSigma, fx, 10.0, 100.0, 100.0), kSigma * std::sqrt(10.0), 1e-12);
    EXPECT_NEAR(ReturnSigma(kSigma, fx, 10.0, 50.0, 100.0), kSigma * std::sqrt(2.5), 1e-12);
    EXPECT_NEAR(ReturnSigma(kSigma, fx, 1.0, 100.0, 100.0), 4.0 * kSigma, 1e-12);  // clamped
    EXPECT_NEAR(ReturnSigma(kSigma, fx, 50.0, 20.0, 100.0), kSigma, 1e-12);        // strong echo
}

// A wire across the beam (tangent z, beam x): n1 = ê (across, y), n2 = m̂ (the beam's
// direction in the normal plane). A single ray hits it at an impact parameter uniform in
// [−R, R]: across variance R²/3; along the beam σ² plus the surface depth √(R² − b²)'s spread,
// R²(2/3 − π²/16).
TEST(BoundNoise, ASingleRaySeesTheWireWithinItsRadius) {
    const double R = 0.014;
    const Eigen::Vector3d t = Eigen::Vector3d::UnitZ(), across = Eigen::Vector3d::UnitY();
    const Eigen::Vector3d beam = Eigen::Vector3d::UnitX();
    Eigen::Vector2d mean;
    const Eigen::Matrix2d C =
        WireResidualCovariance(Ahead(), {sim::SubRay{}}, t, R, across, beam, 0.0, &mean);
    // On average the surface is π/4·R in front of the axis (towards the sensor), not aside.
    EXPECT_NEAR(mean[0], 0.0, 1e-6);
    EXPECT_NEAR(mean[1], -M_PI / 4.0 * R, 1e-3 * R);
    const double depth = R * R * (2.0 / 3.0 - M_PI * M_PI / 16.0);
    EXPECT_NEAR(C(0, 0), R * R / 3.0 + 1e-8, 0.01 * R * R / 3.0);
    EXPECT_NEAR(C(1, 1), kSigma * kSigma + depth + 1e-8, 1e-3 * kSigma * kSigma);
    EXPECT_NEAR(C(0, 1), 0.0, 1e-9);
}

// Two sub-rays at ±α in azimuth, farther apart than the wire is thick: the wire crossing the
// footprint is hit by one or the other, the offset c uniform over [±rα − R, ±rα + R]: across
// variance (rα)² + R²/3 (the return lies on the axis, rα from the wire). Seen along the wire's
// tilt a sub-ray's offset along the wire folds into the range instead: a_k·cos β in the normal
// plane.
TEST(BoundNoise, AFootprintPutsTheWireWhereverItCrossedIt) {
    const double R = 0.01, alpha = 1.5e-3, r = 30.0;
    std::vector<sim::SubRay> two(2);
    two[0].h_rad = alpha, two[1].h_rad = -alpha;
    two[0].weight = two[1].weight = 0.5;
    const Eigen::Vector3d t = Eigen::Vector3d::UnitZ();
    const Eigen::Matrix2d C = WireResidualCovariance(Ahead(r), two, t, R, Eigen::Vector3d::UnitY(),
                                                     Eigen::Vector3d::UnitX());
    const double across = std::pow(r * alpha, 2) + R * R / 3.0;
    std::printf("across-wire σ: %.4f m (closed form %.4f m)\n", std::sqrt(C(0, 0)),
                std::sqrt(across));
    EXPECT_NEAR(C(0, 0), across, 0.01 * across);
    EXPECT_NEAR(C(1, 1), kSigma * kSigma + R * R * (2.0 / 3.0 - M_PI * M_PI / 16.0),
                1e-3 * kSigma * kSigma);
    // The same sub-rays along the wire (tangent y, tilted by β from the beam in the x-y plane):
    // they hit it at ranges a_k·cot β apart, the point off it by a_k·cos β = ±rα·cos β in the
    // normal plane; across (z) only the radius remains.
    const double beta = 60.0 * M_PI / 180.0;
    const Eigen::Vector3d tilted(std::cos(beta), std::sin(beta), 0.0);
    const Eigen::Vector3d m(std::sin(beta), -std::cos(beta), 0.0);  // beam's part ⊥ the wire
    const Eigen::Matrix2d T =
        WireResidualCovariance(Ahead(r), two, tilted, R, Eigen::Vector3d::UnitZ(), m);
    // Both sub-rays on the wire's image: each hit alone only if |u| ≥ ... here u_k = 0, so
    // both always hit together and the mean cancels their offsets: no along-wire term.
    EXPECT_NEAR(T(0, 0), R * R / 3.0, 0.02 * R * R / 3.0);
    EXPECT_LT(T(1, 1), kSigma * kSigma * std::pow(std::sin(beta), 2) + R * R);
}

TEST(BoundNoise, ABeamAlongTheWireGivesNothing) {
    const Eigen::Matrix2d C =
        WireResidualCovariance(Ahead(), {sim::SubRay{}}, Eigen::Vector3d::UnitX(), 0.01,
                               Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ());
    EXPECT_GT(C.diagonal().minCoeff(), 1e5);
}

}  // namespace
}  // namespace spanbench::loop
