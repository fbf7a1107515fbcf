// Static IMU alignment and the online gyro-bias filter.
#include "spanbench/localizer/imu_bias.hpp"

#include <cmath>

namespace spanbench::localizer {

StaticAlignment AlignStatic(const std::vector<ImuSample>& samples, const Eigen::Matrix3d& R_map_imu,
                            double gravity_mps2, const ImuBiasConfig& config) {
    StaticAlignment a;
    a.samples = static_cast<int>(samples.size());
    if (samples.size() < 3) return a;
    a.duration_s = samples.back().t - samples.front().t;
    if (!(a.duration_s > 0.0)) return a;
    Eigen::Vector3d mg = Eigen::Vector3d::Zero(), ma = Eigen::Vector3d::Zero();
    for (const ImuSample& s : samples) mg += s.gyro, ma += s.accel;
    const double n = static_cast<double>(samples.size());
    mg /= n, ma /= n;
    Eigen::Vector3d vg = Eigen::Vector3d::Zero(), va = Eigen::Vector3d::Zero();
    for (const ImuSample& s : samples) {
        vg += (s.gyro - mg).cwiseAbs2();
        va += (s.accel - ma).cwiseAbs2();
    }
    vg /= n - 1.0, va /= n - 1.0;
    // White noise of density σ sampled at rate f (each sample its period's mean): σ²·f.
    const double rate = (n - 1.0) / a.duration_s;
    const double sg = config.gyro_noise_density * std::sqrt(rate);
    const double sa = config.accel_noise_density * std::sqrt(rate);
    a.gyro_spread_ratio = vg.cwiseSqrt() / sg;
    a.accel_spread_ratio = va.cwiseSqrt() / sa;
    a.gyro_bias = mg;
    a.accel_bias = ma - R_map_imu.transpose() * Eigen::Vector3d(0.0, 0.0, gravity_mps2);
    // The mean's variance: σ_gd²/T, and the bias's drift over the hold (σ_bw²·T/3).
    const double T = a.duration_s;
    const double var = config.gyro_noise_density * config.gyro_noise_density / T +
                       config.gyro_random_walk * config.gyro_random_walk * T / 3.0;
    a.gyro_bias_cov = var * Eigen::Matrix3d::Identity();
    a.ok = a.gyro_spread_ratio.maxCoeff() <= config.still_spread_ratio &&
           a.accel_spread_ratio.maxCoeff() <= config.still_spread_ratio;
    return a;
}

GyroBiasFilter::GyroBiasFilter(const ImuBiasConfig& config) : config_(config) {
    const double s = config.turn_on_sigma_dps * M_PI / 180.0;
    P_ = s * s * Eigen::Matrix3d::Identity();
}

void GyroBiasFilter::Set(const Eigen::Vector3d& bias, const Eigen::Matrix3d& covariance) {
    b_ = bias;
    P_ = covariance;
}

bool GyroBiasFilter::Update(const Eigen::Vector3d& r, double dt, const Eigen::MatrixX3d& axes) {
    if (!(dt > 0.0) || axes.rows() == 0) return false;
    const double bw = config_.gyro_random_walk, gd = config_.gyro_noise_density;
    P_ += bw * bw * dt * Eigen::Matrix3d::Identity();
    const double rot = config_.rotation_noise_deg * M_PI / 180.0;
    const double var = 2.0 * rot * rot / (dt * dt) + gd * gd / dt;
    const Eigen::VectorXd z = -(axes * r) / dt;  // measures b − b̂ along the axes
    const Eigen::MatrixXd S =
        axes * P_ * axes.transpose() + var * Eigen::MatrixXd::Identity(axes.rows(), axes.rows());
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(S);
    const double d2 = z.dot(ldlt.solve(z));
    if (!(d2 <= config_.gate_sigma * config_.gate_sigma * static_cast<double>(axes.rows()))) {
        return false;
    }
    const Eigen::MatrixXd K =
        P_ * axes.transpose() * ldlt.solve(Eigen::MatrixXd::Identity(S.rows(), S.cols()));
    b_ += K * z;
    P_ = (Eigen::Matrix3d::Identity() - K * axes) * P_;
    P_ = 0.5 * (P_ + P_.transpose());
    return true;
}

double GyroBiasFilter::TimeConstant(double dt) const {
    const double rot = config_.rotation_noise_deg * M_PI / 180.0;
    const double r_c =
        2.0 * rot * rot / dt + config_.gyro_noise_density * config_.gyro_noise_density;
    return std::sqrt(r_c) / config_.gyro_random_walk;
}

}  // namespace spanbench::localizer
