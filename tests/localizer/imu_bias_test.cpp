// The online gyro-bias estimate: the filter's steady state against its closed form, and the
// motion model's estimate on a synthetic rotation sequence with a known bias.
#include "spanbench/localizer/imu_bias.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "spanbench/localizer/motion.hpp"

namespace spanbench::localizer {
namespace {

constexpr double kDeg = M_PI / 180.0;

Eigen::Matrix3d Exp(const Eigen::Vector3d& w) {
    const double a = w.norm();
    return a < 1e-15 ? Eigen::Matrix3d::Identity() : Eigen::AngleAxisd(a, w / a).toRotationMatrix();
}

// Steady state: a step in the measured bias is followed as a first-order lag with the time
// constant √(R_c)/σ_bw (63 % after τ).
TEST(GyroBiasFilter, StepResponseHasTheSteadyStateTimeConstant) {
    ImuBiasConfig c;
    GyroBiasFilter f(c);
    const double dt = 0.1;
    const Eigen::MatrixX3d all = Eigen::Matrix3d::Identity();
    for (int k = 0; k < 40000; ++k) f.Update(Eigen::Vector3d::Zero(), dt, all);  // converge
    ASSERT_LT(f.bias().norm(), 1e-12);
    const double tau = f.TimeConstant(dt);
    EXPECT_GT(tau, 150.0);  // ≈ 200 s for the ADIS16448 and 0.06° fits
    EXPECT_LT(tau, 260.0);
    // The measured bias steps to 1e-3 rad/s: r = −b·dt on the zero estimate, then tracked.
    const double step = 1e-3;
    double t63 = -1.0;
    for (int k = 1; k <= 20000 && t63 < 0.0; ++k) {
        const Eigen::Vector3d r = -(Eigen::Vector3d::Constant(step) - f.bias()) * dt;
        ASSERT_TRUE(f.Update(r, dt, all));
        if (f.bias().x() >= (1.0 - std::exp(-1.0)) * step) t63 = k * dt;
    }
    std::printf("tau %.1f s, 63 %% after %.1f s\n", tau, t63);
    EXPECT_NEAR(t63, tau, 0.1 * tau);
}

TEST(GyroBiasFilter, GateRefusesAnOutlierAndKeepsTheEstimate) {
    ImuBiasConfig c;
    GyroBiasFilter f(c);
    const Eigen::MatrixX3d all = Eigen::Matrix3d::Identity();
    for (int k = 0; k < 1000; ++k) f.Update(Eigen::Vector3d::Zero(), 0.1, all);
    const Eigen::Vector3d before = f.bias();
    EXPECT_FALSE(f.Update(Eigen::Vector3d(0.0, 0.0, 5.0 * kDeg), 0.1, all));  // a 5° jump
    EXPECT_EQ(f.bias(), before);
}

// A wobbling, turning body: gyro = ω + b + white noise (the ADIS16448's density) at 200 Hz;
// fits of the true attitude (0.06° noise) at 10 Hz.
class SyntheticRotation {
  public:
    explicit SyntheticRotation(const Eigen::Vector3d& bias) : bias_(bias) {}
    Eigen::Vector3d Rate(double t) const {  // body frame
        return Eigen::Vector3d(0.05 * std::sin(0.7 * t), 0.04 * std::cos(0.5 * t),
                               0.03 + 0.05 * std::sin(0.2 * t));
    }
    // Integrates the true attitude and emits the frame's IMU samples.
    std::vector<ImuSample> Frame(double t_end) {
        std::vector<ImuSample> out;
        const double h = 0.005, sd = ImuBiasConfig{}.gyro_noise_density / std::sqrt(h);
        std::normal_distribution<double> n(0.0, 1.0);
        while (t_ + h <= t_end + 1e-9) {
            const Eigen::Vector3d w = Rate(t_);
            R_ = R_ * Exp(w * h);  // zero-order hold, as the model integrates
            t_ += h;
            out.push_back({t_, Rate(t_) + bias_ + sd * Eigen::Vector3d(n(rng_), n(rng_), n(rng_)),
                           R_.transpose() * Eigen::Vector3d(0, 0, 9.80665)});
        }
        return out;
    }
    Eigen::Matrix3d FitAt(double noise_deg) {
        std::normal_distribution<double> n(0.0, noise_deg * kDeg);
        return R_ * Exp(Eigen::Vector3d(n(rng_), n(rng_), n(rng_)));
    }
    double t() const { return t_; }

  private:
    Eigen::Vector3d bias_;
    Eigen::Matrix3d R_ = Eigen::Matrix3d::Identity();
    double t_ = 0.0;
    std::mt19937_64 rng_{42};
};

Eigen::Vector3d RunOnline(const Eigen::Vector3d& bias, bool yaw_only, double seconds,
                          Eigen::Matrix3d* P) {
    MotionConfig c;
    c.bias.static_init = false;
    LocalizerInit init;
    MotionModel m(c, init);
    SyntheticRotation sim(bias);
    for (int k = 0; k * 0.1 < seconds; ++k) {
        const double t = k * 0.1;
        if (k > 0)
            m.AddImu(sim.Frame(t));
        else
            m.AddImu({{0.0, sim.Rate(0.0) + bias, Eigen::Vector3d(0, 0, 9.80665)}});
        Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
        T.linear() = sim.FitAt(c.bias.rotation_noise_deg);
        m.ObserveRotation(t, T.linear(), yaw_only);
        m.Correct(t, T);
    }
    *P = m.bias_filter().covariance();
    return m.gyro_bias();
}

TEST(MotionModelGyroBias, ConvergesToAKnownBiasFromFullRotationFits) {
    const Eigen::Vector3d b(0.2 * kDeg, -0.15 * kDeg, 0.25 * kDeg);  // turn-on, σ 0.2°/s
    Eigen::Matrix3d P;
    const Eigen::Vector3d est = RunOnline(b, false, 120.0, &P);
    std::printf("bias %.4f %.4f %.4f -> %.4f %.4f %.4f deg/s, sigma %.4f\n", b.x() / kDeg,
                b.y() / kDeg, b.z() / kDeg, est.x() / kDeg, est.y() / kDeg, est.z() / kDeg,
                std::sqrt(P(0, 0)) / kDeg);
    for (int i = 0; i < 3; ++i) {
        EXPECT_LT(std::abs(est[i] - b[i]), 4.0 * std::sqrt(P(i, i))) << i;
        EXPECT_LT(std::abs(est[i] - b[i]), 0.02 * kDeg) << i;  // a tenth of the turn-on σ
    }
}

// Yaw fits (a scan match's or a key frame's heading) see the bias about the vertical only.
TEST(MotionModelGyroBias, YawFitsEstimateTheVerticalComponent) {
    const Eigen::Vector3d b(0.2 * kDeg, -0.15 * kDeg, 0.25 * kDeg);
    Eigen::Matrix3d P;
    const Eigen::Vector3d est = RunOnline(b, true, 120.0, &P);
    EXPECT_LT(std::abs(est.z() - b.z()), 0.02 * kDeg);
    EXPECT_LT(std::abs(est.z() - b.z()), 4.0 * std::sqrt(P(2, 2)));
    EXPECT_GT(P(0, 0), 10.0 * P(2, 2));  // the level axes stay (nearly) unobserved
}

}  // namespace
}  // namespace spanbench::localizer

namespace spanbench::localizer {
namespace {

// IMU samples at 200 Hz with the noise model's white noise and a constant bias: at rest for
// `hold_s`, then a minimum-jerk ramp along x (10 m/s over 10 s: the flights' take-off).
std::vector<ImuSample> HoldThenRamp(double hold_s, double seconds, const ImuBiasConfig& c,
                                    const Eigen::Vector3d& gyro_bias,
                                    const Eigen::Vector3d& accel_bias) {
    std::mt19937_64 rng(7);
    std::normal_distribution<double> n(0.0, 1.0);
    const double rate = 200.0, sg = c.gyro_noise_density * std::sqrt(rate),
                 sa = c.accel_noise_density * std::sqrt(rate);
    std::vector<ImuSample> out;
    for (int k = 0; k < seconds * rate; ++k) {
        const double t = k / rate, u = std::clamp((t - hold_s) / 10.0, 0.0, 1.0);
        const double ax = 10.0 / 10.0 * (30 * u * u - 60 * u * u * u + 30 * u * u * u * u);
        out.push_back({t, gyro_bias + sg * Eigen::Vector3d(n(rng), n(rng), n(rng)),
                       Eigen::Vector3d(ax, 0.0, 9.80665) + accel_bias +
                           sa * Eigen::Vector3d(n(rng), n(rng), n(rng))});
    }
    return out;
}

// The hold is found in the IMU data: it ends where the ramp begins (within the 0.25 s window
// and the ramp's first detectable accelerations), and its alignment recovers the biases.
TEST(StartHoldDetection, FindsTheHoldAndAlignsOverIt) {
    MotionConfig c;
    const Eigen::Vector3d bg(0.002, -0.003, 0.0035), ba(0.05, -0.02, 0.03);
    for (double hold : {2.0, 5.0}) {
        MotionModel m(c, LocalizerInit{});
        m.AddImu(HoldThenRamp(hold, hold + 4.0, c.bias, bg, ba));
        const StaticAlignment& a = m.alignment();
        ASSERT_TRUE(a.ok) << hold;
        EXPECT_GT(a.duration_s, hold - 0.3) << hold;
        EXPECT_LE(a.duration_s, hold + 0.5) << hold;
        EXPECT_LT((a.gyro_bias - bg).norm(), 1e-3) << hold;
        EXPECT_LT((a.accel_bias - ba).norm(), 0.02) << hold;
    }
    // A minute at rest is never taken for motion: still in the hold, on its running means.
    MotionModel still(c, LocalizerInit{});
    still.AddImu(HoldThenRamp(100.0, 60.0, c.bias, bg, ba));
    EXPECT_EQ(still.alignment().samples, 0);
    EXPECT_LT((still.gyro_bias() - bg).norm(), 2e-4);
}

// No hold: a start in motion (a known start velocity) or a hold shorter than min_still_s gives
// no alignment, and the biases stay the filter's prior.
TEST(StartHoldDetection, NoHoldNoAlignment) {
    MotionConfig c;
    const Eigen::Vector3d bg(0.002, -0.003, 0.0035), ba(0.05, -0.02, 0.03);
    LocalizerInit moving;
    moving.v_map0 = Eigen::Vector3d(5.0, 0.0, 0.0);
    MotionModel in_motion(c, moving);
    in_motion.AddImu(HoldThenRamp(3.0, 6.0, c.bias, bg, ba));
    EXPECT_FALSE(in_motion.alignment().ok);
    EXPECT_EQ(in_motion.alignment().samples, 0);
    MotionModel short_hold(c, LocalizerInit{});
    short_hold.AddImu(HoldThenRamp(0.5, 4.0, c.bias, bg, ba));
    EXPECT_FALSE(short_hold.alignment().ok);
    EXPECT_EQ(short_hold.gyro_bias(), Eigen::Vector3d::Zero());
}

}  // namespace
}  // namespace spanbench::localizer
