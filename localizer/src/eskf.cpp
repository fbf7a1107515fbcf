// Error-state propagation after Sola (2017), Sec. 5.3-5.4 and 6.
#include "eskf.hpp"

#include <cmath>

namespace spanbench::localizer {

Eigen::Matrix<double, 6, 6> PoseBlock(const Matrix15d& P) {
    Eigen::Matrix<double, 6, 6> pose;
    pose << P.block<3, 3>(eskf::kP, eskf::kP), P.block<3, 3>(eskf::kP, eskf::kTheta),
        P.block<3, 3>(eskf::kTheta, eskf::kP), P.block<3, 3>(eskf::kTheta, eskf::kTheta);
    return pose;
}

NominalState StartState(const LocalizerInit& init) {
    NominalState x;
    const Eigen::Isometry3d T_map_imu = init.T_map_lidar0 * init.T_imu_lidar.inverse();
    x.p = T_map_imu.translation();
    x.R = T_map_imu.rotation();
    x.v = init.v_map0;
    return x;
}

ImuSample Midpoint(const ImuSample& a, const ImuSample& b) {
    ImuSample m = b;
    m.gyro = 0.5 * (a.gyro + b.gyro);
    m.accel = 0.5 * (a.accel + b.accel);
    return m;
}

Eigen::Matrix3d Skew(const Eigen::Vector3d& w) {
    Eigen::Matrix3d S;
    S << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
    return S;
}

Eigen::Matrix3d ExpSO3(const Eigen::Vector3d& w) {
    const double a = w.norm();
    if (a < 1e-12) return Eigen::Matrix3d::Identity() + Skew(w);
    return Eigen::AngleAxisd(a, w / a).toRotationMatrix();  // Rodrigues, eq. (77)
}

Eigen::Vector3d LogSO3(const Eigen::Matrix3d& R) {
    const Eigen::AngleAxisd aa(R);
    return aa.angle() * aa.axis();
}

Eigen::Matrix3d RightJacobianSO3(const Eigen::Vector3d& w) {
    const double a = w.norm();
    const Eigen::Matrix3d S = Skew(w);
    if (a < 1e-6) return Eigen::Matrix3d::Identity() - 0.5 * S;
    return Eigen::Matrix3d::Identity() - (1.0 - std::cos(a)) / (a * a) * S +
           (a - std::sin(a)) / (a * a * a) * S * S;  // eq. (183)
}

NominalState NominalState::Plus(const Vector15d& dx) const {
    NominalState y = *this;
    y.p += dx.segment<3>(eskf::kP);
    y.v += dx.segment<3>(eskf::kV);
    y.R = R * ExpSO3(dx.segment<3>(eskf::kTheta));
    y.ba += dx.segment<3>(eskf::kBa);
    y.bg += dx.segment<3>(eskf::kBg);
    return y;
}

Vector15d NominalState::Minus(const NominalState& other) const {
    Vector15d dx;
    dx.segment<3>(eskf::kP) = other.p - p;
    dx.segment<3>(eskf::kV) = other.v - v;
    dx.segment<3>(eskf::kTheta) = LogSO3(R.transpose() * other.R);
    dx.segment<3>(eskf::kBa) = other.ba - ba;
    dx.segment<3>(eskf::kBg) = other.bg - bg;
    return dx;
}

NominalState IntegrateNominal(const NominalState& x, const Eigen::Vector3d& gyro,
                              const Eigen::Vector3d& accel, const Eigen::Vector3d& gravity,
                              double dt) {
    NominalState y = x;
    const Eigen::Vector3d a = x.R * (accel - x.ba) + gravity;  // eq. (260)
    y.p = x.p + x.v * dt + 0.5 * a * dt * dt;
    y.v = x.v + a * dt;
    y.R = x.R * ExpSO3((gyro - x.bg) * dt);
    return y;
}

Matrix15d ErrorTransition(const NominalState& x, const Eigen::Vector3d& gyro,
                          const Eigen::Vector3d& accel, double dt) {
    using namespace eskf;
    const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
    const Eigen::Vector3d phi = (gyro - x.bg) * dt;
    const Eigen::Matrix3d dv_dtheta = -x.R * Skew(accel - x.ba);  // eq. (269)
    Matrix15d F = Matrix15d::Identity();
    F.block<3, 3>(kP, kV) = I * dt;
    F.block<3, 3>(kP, kTheta) = 0.5 * dv_dtheta * dt * dt;
    F.block<3, 3>(kP, kBa) = -0.5 * x.R * dt * dt;
    F.block<3, 3>(kV, kTheta) = dv_dtheta * dt;
    F.block<3, 3>(kV, kBa) = -x.R * dt;
    F.block<3, 3>(kTheta, kTheta) = ExpSO3(phi).transpose();
    F.block<3, 3>(kTheta, kBg) = -RightJacobianSO3(phi) * dt;
    return F;
}

Matrix15d ProcessNoise(const EskfNoiseConfig& n, double dt) {
    using namespace eskf;
    // Eq. (271) with sigma^2 = density^2 / dt per sample: V_i, Theta_i = density^2 dt,
    // A_i, Omega_i = random_walk^2 dt.
    const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
    Matrix15d Q = Matrix15d::Zero();
    Q.block<3, 3>(kV, kV) = I * n.accelerometer_noise_density * n.accelerometer_noise_density * dt;
    Q.block<3, 3>(kTheta, kTheta) = I * n.gyroscope_noise_density * n.gyroscope_noise_density * dt;
    Q.block<3, 3>(kBa, kBa) = I * n.accelerometer_random_walk * n.accelerometer_random_walk * dt;
    Q.block<3, 3>(kBg, kBg) = I * n.gyroscope_random_walk * n.gyroscope_random_walk * dt;
    return Q;
}

Eskf::Eskf(const EskfNoiseConfig& noise, const NominalState& x0, double t0, int consider_dims,
           double consider_length_m, int estimated_dims)
    : noise_(noise),
      x_(x0),
      C_(Matrix15Xd::Zero(15, consider_dims + estimated_dims)),
      consider_length_(consider_length_m),
      consider_dims_(consider_dims),
      t_(t0) {
    using namespace eskf;
    const double att = noise.attitude_sigma_deg * M_PI / 180.0;
    Vector15d sigma;
    sigma << Eigen::Vector3d::Constant(noise.position_sigma_m),
        Eigen::Vector3d::Constant(noise.velocity_sigma_mps), Eigen::Vector3d::Constant(att),
        Eigen::Vector3d::Constant(noise.accel_bias_sigma_mps2),
        Eigen::Vector3d::Constant(noise.gyro_bias_sigma_radps);
    P_ = sigma.cwiseAbs2().asDiagonal();
}

void Eskf::Propagate(const ImuSample& last, double t) {
    const double dt = t - t_;
    if (!(dt > 0.0)) return;
    const Matrix15d F = ErrorTransition(x_, last.gyro, last.accel, dt);
    x_ = IntegrateNominal(x_, last.gyro, last.accel, gravity(), dt);
    P_ = F * P_ * F.transpose() + ProcessNoise(noise_, dt);  // eq. (268)
    if (C_.cols() > 0) {  // m <- phi m + w: E[dx m^T] <- phi F E[dx m^T]
        C_ = F * C_;
        C_.leftCols(consider_dims_) *= std::exp(-x_.v.norm() * dt / consider_length_);
    }
    t_ = t;
}

void Eskf::Set(const NominalState& x, const Matrix15d& P) {
    x_ = x;
    P_ = 0.5 * (P + P.transpose());
}

void Eskf::Set(const NominalState& x, const Matrix15d& P, const Matrix15Xd& C) {
    Set(x, P);
    C_ = C;
}

}  // namespace spanbench::localizer
