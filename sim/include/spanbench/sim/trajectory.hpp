// Ground-truth motion of the UAV body: pose and its derivatives at any time.
#pragma once

#include <Eigen/Geometry>
#include <memory>

namespace spanbench::sim {

struct BodyState {
    Eigen::Isometry3d T_world_body = Eigen::Isometry3d::Identity();
    Eigen::Vector3d velocity_world = Eigen::Vector3d::Zero();             ///< [m/s]
    Eigen::Vector3d acceleration_world = Eigen::Vector3d::Zero();         ///< [m/s²]
    Eigen::Vector3d angular_velocity_body = Eigen::Vector3d::Zero();      ///< [rad/s]
    Eigen::Vector3d angular_acceleration_body = Eigen::Vector3d::Zero();  ///< [rad/s²]
};

class Trajectory {
  public:
    virtual ~Trajectory() = default;
    virtual BodyState At(double t) const = 0;
    /// Like At, but angular_acceleration_body may be left zero: the cheaper call the lidar
    /// makes once per firing sequence.
    virtual BodyState Motion(double t) const { return At(t); }
    virtual double duration_s() const = 0;
};

/// A planned motion for a controller to follow: position and its derivatives, heading.
struct ReferenceState {
    Eigen::Vector3d p = Eigen::Vector3d::Zero(), v = Eigen::Vector3d::Zero(),
                    a = Eigen::Vector3d::Zero();
    double yaw = 0.0, yaw_rate = 0.0;
};

class ReferencePath {
  public:
    virtual ~ReferencePath() = default;
    virtual ReferenceState Reference(double t) const = 0;
    virtual double duration_s() const = 0;
};

/// `inner` after `hold_s` at rest in its start pose: the platform held still for the IMU's
/// static alignment before it moves (rates, velocity and acceleration zero during the hold).
class HeldStart : public Trajectory {
  public:
    HeldStart(std::unique_ptr<Trajectory> inner, double hold_s)
        : inner_(std::move(inner)), hold_(hold_s) {
        rest_ = inner_->At(0.0);
        rest_.velocity_world.setZero();
        rest_.acceleration_world.setZero();
        rest_.angular_velocity_body.setZero();
        rest_.angular_acceleration_body.setZero();
    }
    BodyState At(double t) const override { return t < hold_ ? rest_ : inner_->At(t - hold_); }
    BodyState Motion(double t) const override {
        return t < hold_ ? rest_ : inner_->Motion(t - hold_);
    }
    double duration_s() const override { return hold_ + inner_->duration_s(); }

  private:
    std::unique_ptr<Trajectory> inner_;
    double hold_;
    BodyState rest_;
};

/// Constant linear velocity and constant body yaw rate from an initial pose (tests, benches).
class ConstantTwistTrajectory : public Trajectory {
  public:
    ConstantTwistTrajectory(const Eigen::Isometry3d& T_world_body0,
                            const Eigen::Vector3d& velocity_world, double yaw_rate,
                            double duration_s)
        : T0_(T_world_body0), v_(velocity_world), yaw_rate_(yaw_rate), duration_(duration_s) {}

    BodyState At(double t) const override {
        BodyState s;
        s.T_world_body = T0_;
        s.T_world_body.translation() += v_ * t;
        s.T_world_body.linear() =
            T0_.linear() * Eigen::AngleAxisd(yaw_rate_ * t, Eigen::Vector3d::UnitZ()).matrix();
        s.velocity_world = v_;
        s.angular_velocity_body = Eigen::Vector3d(0, 0, yaw_rate_);
        return s;
    }
    double duration_s() const override { return duration_; }

  private:
    Eigen::Isometry3d T0_;
    Eigen::Vector3d v_;
    double yaw_rate_;
    double duration_;
};

}  // namespace spanbench::sim
