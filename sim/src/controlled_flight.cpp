// The multirotor's closed-loop flight: fixed-rate integration and the C¹ interpolant between steps.
#include "spanbench/sim/controlled_flight.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "spanbench/sim/flight_policy.hpp"
#include "spanbench/sim/position_controller.hpp"

namespace spanbench::sim {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMinAirspeed = 1.0;  // [m/s] floor of the turbulence's advection speed

const Eigen::Vector3d kGravityVector(0.0, 0.0, -kControlGravity);

double Wrap(double a) { return std::remainder(a, 2.0 * kPi); }

// x'' = −ω²x − 2ωx' from (x0, x0') over τ, exactly: x = (x0 + (x0' + ωx0)τ)e^{−ωτ}.
template <class T>
void CriticallyDamped(const T& x0, const T& v0, double w, double tau, T* x, T* v) {
    const double e = std::exp(-w * tau);
    const T b = v0 + w * x0;
    *x = (x0 + b * tau) * e;
    *v = (v0 - w * b * tau) * e;
}

// Cubic Hermite basis on s ∈ [0, 1] (h00, h10, h01, h11), their derivatives, and their first
// and second integrals from 0.
struct Hermite {
    double h[4], dh[4], H[4], G[4];
    explicit Hermite(double s) {
        const double s2 = s * s, s3 = s2 * s, s4 = s3 * s, s5 = s4 * s;
        h[0] = 2 * s3 - 3 * s2 + 1, h[1] = s3 - 2 * s2 + s, h[2] = -2 * s3 + 3 * s2, h[3] = s3 - s2;
        dh[0] = 6 * s2 - 6 * s, dh[1] = 3 * s2 - 4 * s + 1, dh[2] = -6 * s2 + 6 * s,
        dh[3] = 3 * s2 - 2 * s;
        H[0] = s4 / 2 - s3 + s, H[1] = s4 / 4 - 2 * s3 / 3 + s2 / 2, H[2] = -s4 / 2 + s3,
        H[3] = s4 / 4 - s3 / 3;
        G[0] = s5 / 10 - s4 / 4 + s2 / 2, G[1] = s5 / 20 - s4 / 6 + s3 / 6,
        G[2] = -s5 / 10 + s4 / 4, G[3] = s5 / 20 - s4 / 12;
    }
};

}  // namespace

void ThrustAttitude(const Eigen::Vector3d& f, const Eigen::Vector3d& df, double yaw,
                    double yaw_rate, Eigen::Matrix3d* R, Eigen::Vector3d* w) {
    const Eigen::Vector3d xc(std::cos(yaw), std::sin(yaw), 0.0);
    const Eigen::Vector3d dxc = yaw_rate * Eigen::Vector3d(-std::sin(yaw), std::cos(yaw), 0.0);
    const double nf = f.norm();
    const Eigen::Vector3d z = f / nf, dz = (df - z * z.dot(df)) / nf;
    const Eigen::Vector3d u = z.cross(xc), du = dz.cross(xc) + z.cross(dxc);
    const double nu = u.norm();
    const Eigen::Vector3d y = u / nu, dy = (du - y * y.dot(du)) / nu;
    const Eigen::Vector3d x = y.cross(z), dx = dy.cross(z) + y.cross(dz);
    R->col(0) = x, R->col(1) = y, R->col(2) = z;
    if (!w) return;
    Eigen::Matrix3d dR;
    dR.col(0) = dx, dR.col(1) = dy, dR.col(2) = dz;
    const Eigen::Matrix3d W = R->transpose() * dR;
    *w = 0.5 * Eigen::Vector3d(W(2, 1) - W(1, 2), W(0, 2) - W(2, 0), W(1, 0) - W(0, 1));
}

ControlledFlight::ControlledFlight(std::shared_ptr<const ReferencePath> reference,
                                   const FlightControlConfig& control,
                                   const Eigen::Vector3d& mean_wind, double height_agl_m,
                                   std::uint64_t seed)
    : reference_(std::move(reference)), control_(control), dt_(1.0 / control.rate_hz) {
    duration_ = reference_->duration_s();
    if (control.turbulence && mean_wind.norm() > 0.0) {
        const double w20 = WindAt20Ft(mean_wind.norm(), height_agl_m, control.roughness_length_m);
        dryden_ = LowAltitudeDryden(height_agl_m, w20);
    }
    Simulate(control, mean_wind, seed);
}

Eigen::Matrix3d ControlledFlight::DragMatrix(const Eigen::Vector3d& thrust, double yaw) const {
    Eigen::Matrix3d R;
    ThrustAttitude(thrust, Eigen::Vector3d::Zero(), yaw, 0.0, &R, nullptr);
    const Eigen::Vector3d d(control_.drag_xy_per_s, control_.drag_xy_per_s, control_.drag_z_per_s);
    return R * d.asDiagonal() * R.transpose();
}

void ControlledFlight::Simulate(const FlightControlConfig& c, const Eigen::Vector3d& W,
                                std::uint64_t seed) {
    const auto steps = static_cast<std::size_t>(std::ceil(duration_ / dt_ + 1e-9)) + 1;
    knots_.reserve(steps + 1);
    const Eigen::Vector3d u_axis = W.head<2>().norm() > 0.0
                                       ? Eigen::Vector3d(W.x(), W.y(), 0.0).normalized()
                                       : Eigen::Vector3d::UnitX();
    const Eigen::Vector3d v_axis = Eigen::Vector3d::UnitZ().cross(u_axis);
    DrydenTurbulence turbulence(dryden_, seed);
    const auto gust_world = [&](const Eigen::Vector3d& g) {
        return Eigen::Vector3d(g.x() * u_axis + g.y() * v_axis + g.z() * Eigen::Vector3d::UnitZ());
    };
    const auto yaw_target = [&](double t, double* rate) {
        const ReferenceState r = reference_->Reference(t);
        const double y = YawTarget(c.yaw_policy, r.yaw, r.v, W, c.max_crab_rad);
        if (c.yaw_policy == YawPolicy::kAlongLine) {
            *rate = r.yaw_rate;
        } else {
            const double h = 1e-3, tm = std::max(0.0, t - h);
            const ReferenceState a = reference_->Reference(t + h), b = reference_->Reference(tm);
            *rate = Wrap(YawTarget(c.yaw_policy, a.yaw, a.v, W, c.max_crab_rad) -
                         YawTarget(c.yaw_policy, b.yaw, b.v, W, c.max_crab_rad)) /
                    (t + h - tm);
        }
        return y;
    };
    // Start trimmed in the mean wind at the reference's start.
    const ReferenceState r0 = reference_->Reference(0.0);
    Knot k0;
    k0.p = r0.p, k0.v = r0.v, k0.wind = W + gust_world(turbulence.gust());
    k0.yaw = yaw_target(0.0, &k0.yaw_rate);
    k0.thrust = r0.a - kGravityVector;
    for (int i = 0; i < 20; ++i) {
        k0.thrust = r0.a - kGravityVector + DragMatrix(k0.thrust, k0.yaw) * (r0.v - W);
    }
    k0.thrust_rate.setZero();
    k0.drag = -DragMatrix(k0.thrust, k0.yaw) * (k0.v - k0.wind);
    // The integral holds the trim where there is one (K_i = 0: the loop starts without it).
    PositionController controller(c);
    Eigen::Vector3d trim = k0.thrust - r0.a + kGravityVector;
    if (c.xy.velocity_i == 0.0) trim.head<2>().setZero();
    if (c.z.velocity_i == 0.0) trim.z() = 0.0;
    controller.set_integral(trim);
    knots_.push_back(k0);
    for (std::size_t k = 0; k + 1 < steps; ++k) {
        const Knot& a = knots_.back();
        const double t = k * dt_;
        const ReferenceState r = reference_->Reference(t);
        const Eigen::Vector3d acc = a.thrust + kGravityVector + a.drag;
        const Eigen::Vector3d cmd = controller.Update(r.p, r.v, r.a, a.p, a.v, acc, dt_);
        Knot b;
        Eigen::Vector3d e, de;
        CriticallyDamped<Eigen::Vector3d>(a.thrust - cmd, a.thrust_rate,
                                          c.attitude_natural_freq_radps, dt_, &e, &de);
        b.thrust = cmd + e, b.thrust_rate = de;
        double yaw_rate_t = 0.0;
        const double yaw_t = yaw_target(t, &yaw_rate_t);
        const double e0 = Wrap(a.yaw - yaw_t);
        double e1 = 0.0, de1 = 0.0;
        CriticallyDamped<double>(e0, a.yaw_rate - yaw_rate_t, c.yaw_natural_freq_radps, dt_, &e1,
                                 &de1);
        b.yaw = a.yaw - e0 + yaw_rate_t * dt_ + e1;
        b.yaw_rate = yaw_rate_t + de1;
        const double airspeed = std::max(kMinAirspeed, (r.v - W).norm());
        b.wind = W + gust_world(turbulence.Step(dt_, airspeed, k));
        // Velocity at the step's end with the drag there (implicit in v, linear in drag).
        const Eigen::Matrix3d M = DragMatrix(b.thrust, b.yaw);
        const Hermite h(1.0);
        const Eigen::Vector3d int_thrust = dt_ * (h.H[0] * a.thrust + h.H[1] * dt_ * a.thrust_rate +
                                                  h.H[2] * b.thrust + h.H[3] * dt_ * b.thrust_rate);
        const Eigen::Vector3d rhs =
            a.v + int_thrust + kGravityVector * dt_ + 0.5 * dt_ * a.drag + 0.5 * dt_ * M * b.wind;
        const Eigen::Vector3d v1 =
            (Eigen::Matrix3d::Identity() + 0.5 * dt_ * M).partialPivLu().solve(rhs);
        b.drag = -M * (v1 - b.wind);
        knots_.push_back(b);
        const Sample end = Interpolate(k, dt_);
        knots_.back().p = end.p, knots_.back().v = end.v;
    }
}

ControlledFlight::Sample ControlledFlight::Interpolate(std::size_t k, double tau) const {
    const Knot& a = knots_[k];
    const Knot& b = knots_[k + 1];
    const Hermite h(tau / dt_);
    const double s = tau / dt_;
    Sample o;
    o.thrust = h.h[0] * a.thrust + h.h[1] * dt_ * a.thrust_rate + h.h[2] * b.thrust +
               h.h[3] * dt_ * b.thrust_rate;
    o.thrust_rate = (h.dh[0] * a.thrust + h.dh[1] * dt_ * a.thrust_rate + h.dh[2] * b.thrust +
                     h.dh[3] * dt_ * b.thrust_rate) /
                    dt_;
    const Eigen::Vector3d int1 = dt_ * (h.H[0] * a.thrust + h.H[1] * dt_ * a.thrust_rate +
                                        h.H[2] * b.thrust + h.H[3] * dt_ * b.thrust_rate);
    const Eigen::Vector3d int2 = dt_ * dt_ *
                                 (h.G[0] * a.thrust + h.G[1] * dt_ * a.thrust_rate +
                                  h.G[2] * b.thrust + h.G[3] * dt_ * b.thrust_rate);
    const Eigen::Vector3d dd = b.drag - a.drag;
    const Eigen::Vector3d drag = a.drag + s * dd;
    const Eigen::Vector3d drag1 = dt_ * (s * a.drag + 0.5 * s * s * dd);
    const Eigen::Vector3d drag2 = dt_ * dt_ * (0.5 * s * s * a.drag + s * s * s / 6.0 * dd);
    o.a = o.thrust + kGravityVector + drag;
    o.v = a.v + int1 + kGravityVector * tau + drag1;
    o.p = a.p + a.v * tau + int2 + 0.5 * kGravityVector * tau * tau + drag2;
    o.yaw = h.h[0] * a.yaw + h.h[1] * dt_ * a.yaw_rate + h.h[2] * b.yaw + h.h[3] * dt_ * b.yaw_rate;
    o.yaw_rate = (h.dh[0] * a.yaw + h.dh[1] * dt_ * a.yaw_rate + h.dh[2] * b.yaw +
                  h.dh[3] * dt_ * b.yaw_rate) /
                 dt_;
    return o;
}

ControlledFlight::Sample ControlledFlight::At_(double t) const {
    const double tc = std::clamp(t, 0.0, (knots_.size() - 1) * dt_);
    const std::size_t k =
        std::min(static_cast<std::size_t>(std::floor(tc / dt_)), knots_.size() - 2);
    return Interpolate(k, tc - k * dt_);
}

BodyState ControlledFlight::Motion(double t) const {
    const Sample s = At_(t);
    BodyState st;
    Eigen::Matrix3d R;
    ThrustAttitude(s.thrust, s.thrust_rate, s.yaw, s.yaw_rate, &R, &st.angular_velocity_body);
    st.T_world_body.linear() = R;
    st.T_world_body.translation() = s.p;
    st.velocity_world = s.v;
    st.acceleration_world = s.a;
    return st;
}

BodyState ControlledFlight::At(double t) const {
    BodyState st = Motion(t);
    // α from ω at t ± h (ω is continuous; α jumps at the steps, where the thrust's second
    // derivative does).
    const double h = 1e-4;
    st.angular_acceleration_body =
        (Motion(t + h).angular_velocity_body - Motion(t - h).angular_velocity_body) / (2.0 * h);
    return st;
}

Eigen::Vector3d ControlledFlight::Wind(double t) const {
    const double tc = std::clamp(t, 0.0, (knots_.size() - 1) * dt_);
    return knots_[static_cast<std::size_t>(std::floor(tc / dt_ + 1e-9))].wind;
}

double MeanHeightAboveGround(const worlds::World& world, const ReferencePath& path) {
    const worlds::Terrain& g = world.terrain;
    double base = 0.0;
    for (const worlds::Tower& t : world.towers) base += t.base.z() / world.towers.size();
    double sum = 0.0;
    int n = 0;
    for (double t = 0.0; t <= path.duration_s(); t += 1.0, ++n) {
        const Eigen::Vector3d p = path.Reference(t).p;
        sum += p.z() - (g.nx >= 2 && g.ny >= 2 ? g.Height(p.x(), p.y()) : base);
    }
    return n > 0 ? sum / n : 0.0;
}

std::unique_ptr<Trajectory> MakeFlightTrajectory(const worlds::World& world,
                                                 const FlightConfig& flight,
                                                 const FlightControlConfig& control,
                                                 const worlds::ConductorWeather& weather,
                                                 double imu_rate_hz) {
    if (control.Kinematic()) {
        return std::make_unique<FlightTrajectory>(world, flight, control.height_policy);
    }
    if (control.rate_hz < imu_rate_hz) {
        throw std::invalid_argument("uav.rate_hz " + std::to_string(control.rate_hz) +
                                    " is below the IMU rate " + std::to_string(imu_rate_hz) +
                                    ": integrate the flight at least as fast as it is sampled");
    }
    // The start hold is the aircraft held still (as on the ground before take-off), not a
    // hover: the controller flies the path without it, from the trim at its start.
    FlightConfig path_config = flight;
    path_config.start_hold_s = 0.0;
    if (flight.duration_s > 0.0) {
        path_config.duration_s = std::max(1e-3, flight.duration_s - flight.start_hold_s);
    }
    auto path = std::make_shared<const FlightTrajectory>(world, path_config, control.height_policy);
    const double h = MeanHeightAboveGround(world, *path);
    auto flown =
        std::make_unique<ControlledFlight>(path, control, WindVector(weather), h, flight.seed);
    if (flight.start_hold_s <= 0.0) return flown;
    return std::make_unique<HeldStart>(std::move(flown), flight.start_hold_s);
}

}  // namespace spanbench::sim
