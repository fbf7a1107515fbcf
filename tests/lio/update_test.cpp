// lio's iterated update on analytic planar scenes: the residual's Jacobian against numeric
// differentiation, convergence from a 1 m / 2 deg offset onto three planes (the planes
// themselves are the oracle: noise-free points on them pin the true pose), and a corridor whose
// along direction is the information's weakest.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <random>

#include "lio_update.hpp"
#include "wire_residuals.hpp"

namespace spanbench::localizer {
namespace {

using Vector6d = Eigen::Matrix<double, 6, 1>;

struct Patch {
    Eigen::Vector3d origin, a, b;  // points origin + s a + t b, s in [0, la], t in [0, lb]
    double la, lb;
};

// Map points every 0.25 m on each patch.
std::vector<Eigen::Vector3f> Cloud(const std::vector<Patch>& patches) {
    std::vector<Eigen::Vector3f> out;
    for (const Patch& p : patches) {
        for (double s = 0; s <= p.la; s += 0.25) {
            for (double t = 0; t <= p.lb; t += 0.25) {
                out.push_back((p.origin + s * p.a + t * p.b).cast<float>());
            }
        }
    }
    return out;
}

NominalState TruePose() {
    NominalState x;
    x.p = {1.0, -2.0, 5.0};
    x.R = ExpSO3(Eigen::Vector3d(0.02, -0.03, 0.4));
    x.v = {5.0, 0.0, 0.0};
    return x;
}

// Noise-free body points seen from x: n points drawn anywhere on the patches (round robin),
// so almost none is a map point.
std::vector<LioPoint> Scan(const NominalState& x, const std::vector<Patch>& patches, int n,
                           const LioMatchConfig& c) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<LioPoint> pts;
    for (int i = 0; i < n; ++i) {
        const Patch& p = patches[std::size_t(i) % patches.size()];
        const Eigen::Vector3d w = p.origin + u(rng) * p.la * p.a + u(rng) * p.lb * p.b;
        const Eigen::Vector3d b = x.R.transpose() * (w - x.p);
        pts.push_back({b, LioPointVariance(c, b.norm())});
    }
    return pts;
}

Matrix15d PriorCov(double pos_m, double att_deg) {
    Vector15d s;
    s << Eigen::Vector3d::Constant(pos_m), Eigen::Vector3d::Constant(0.5),
        Eigen::Vector3d::Constant(att_deg * M_PI / 180.0), Eigen::Vector3d::Constant(0.1),
        Eigen::Vector3d::Constant(0.003);
    return s.cwiseAbs2().asDiagonal();
}

TEST(LioResidual, JacobianMatchesNumericDifferentiation) {
    const NominalState x = TruePose();
    const Eigen::Vector3d p_b(12.0, -3.0, 4.0), n = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
    const double d = -1.5;
    const auto r = [&](const NominalState& y) { return n.dot(y.R * p_b + y.p) + d; };
    const Eigen::Matrix<double, 1, 6> H = n.transpose() * PointPoseJacobian(x.R, p_b);
    const int cols[6] = {eskf::kP,     eskf::kP + 1,     eskf::kP + 2,
                         eskf::kTheta, eskf::kTheta + 1, eskf::kTheta + 2};
    for (int k = 0; k < 6; ++k) {
        Vector15d e = Vector15d::Zero();
        e(cols[k]) = 1e-6;
        const double numeric = (r(x.Plus(e)) - r(x.Plus(-e))) / 2e-6;
        EXPECT_NEAR(H(k), numeric, 1e-6) << k;
    }
}

TEST(LioUpdate, ConvergesOnThreePlanesFromAMetreAndTwoDegrees) {
    // Ground, and two walls facing each other's normals at right angles.
    const std::vector<Patch> scene = {{{-20, -20, 0}, {1, 0, 0}, {0, 1, 0}, 40, 40},
                                      {{15, -20, 0}, {0, 1, 0}, {0, 0, 1}, 40, 12},
                                      {{-20, 12, 0}, {1, 0, 0}, {0, 0, 1}, 40, 12}};
    LioMatchConfig c;
    const LioMap map(Cloud(scene), c);
    const NominalState truth = TruePose();
    const std::vector<LioPoint> pts = Scan(truth, scene, 1500, c);
    NominalState pred = truth;
    pred.p += Eigen::Vector3d(0.6, -0.6, 0.5);                     // 0.98 m
    pred.R = truth.R * ExpSO3(Eigen::Vector3d(0.0, 0.015, 0.03));  // 1.92 deg
    const LioUpdateResult u = LioUpdate(pred, PriorCov(1.0, 2.0), pts, map, {c, 10, 1e-4, 1e-5});
    EXPECT_LT((u.x.p - truth.p).norm(), 0.005);
    EXPECT_LT(LogSO3(truth.R.transpose() * u.x.R).norm() * 180.0 / M_PI, 0.01);
    EXPECT_GT(u.matched, 1000);
    EXPECT_GE(u.searches, 2);  // searched again once converged
    // The posterior is the prior and the information combined: tight in every pose direction.
    const Eigen::Matrix3d P_pos = u.P.block<3, 3>(eskf::kP, eskf::kP);
    EXPECT_LT(P_pos.diagonal().maxCoeff(), 0.01 * 0.01);
}

TEST(LioUpdate, TheCorridorsAlongDirectionIsTheWeakest) {
    // Two parallel walls and the ground along x: nothing fixes x.
    const std::vector<Patch> corridor = {{{-40, -5, 0}, {1, 0, 0}, {0, 1, 0}, 80, 10},
                                         {{-40, -5, 0}, {1, 0, 0}, {0, 0, 1}, 80, 8},
                                         {{-40, 5, 0}, {1, 0, 0}, {0, 0, 1}, 80, 8}};
    LioMatchConfig c;
    const LioMap map(Cloud(corridor), c);
    NominalState truth;
    truth.p = {0.0, 0.5, 2.0};
    const std::vector<LioPoint> pts = Scan(truth, corridor, 1000, c);
    NominalState pred = truth;
    pred.p += Eigen::Vector3d(0.3, 0.2, -0.2);
    const LioUpdateResult u = LioUpdate(pred, PriorCov(0.5, 0.5), pts, map, {c, 10, 1e-4, 1e-5});
    const Eigen::SelfAdjointEigenSolver<Matrix6d> es(u.information);
    const Vector6d weakest = es.eigenvectors().col(0);
    EXPECT_GT(std::abs(weakest(0)), 0.999) << weakest.transpose();
    EXPECT_LT(es.eigenvalues()(0), 1e-6 * es.eigenvalues()(1));
    // Across and up are fixed; along stays at the prediction (the prior's).
    EXPECT_LT(std::abs(u.x.p.y() - truth.p.y()), 0.005);
    EXPECT_LT(std::abs(u.x.p.z() - truth.p.z()), 0.005);
    EXPECT_NEAR(u.x.p.x(), pred.p.x(), 0.01);
}

TEST(LioUpdate, NoPlanesLeavesThePrediction) {
    const LioMap map(std::vector<Eigen::Vector3f>{}, LioMatchConfig{});
    NominalState x = TruePose();
    const std::vector<LioPoint> pts = {{Eigen::Vector3d(5, 0, 0), 0.001}};
    const Matrix15d P = PriorCov(1.0, 1.0);
    const LioUpdateResult u = LioUpdate(x, P, pts, map, {LioMatchConfig{}, 4, 1e-3, 1e-3});
    EXPECT_EQ(u.matched, 0);
    EXPECT_EQ((u.x.p - x.p).norm(), 0.0);
    EXPECT_EQ((u.P - P).norm(), 0.0);
}

}  // namespace
}  // namespace spanbench::localizer
