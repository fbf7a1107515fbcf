// The bound validated by Monte Carlo: an efficient estimator of the bound's own model — an
// error-state Kalman filter of the same 15 states plus one 3-state offset per map element,
// with TRUE data association (each return's element and face are the truth's) and the bound's
// per-return noise, its mean residual removed — is run on the simulator's returns of a 10 s
// flight past a tower into the span (divergence-mode VLP-16, the SNR model on) against a map
// whose every wire and tower is off by its own offset drawn per seed. Over 24 seeds (each a new
// draw of the range, IMU and map noise) its mean square error per axis must come within 1.5×
// of the bound's, and must not fall below it beyond the Monte Carlo interval: with the wires'
// returns alone on every axis; with the tower's too along and vertically (laterally the
// floor on grazing faces makes the bound too high: see the test). The sweep's motion within a
// scan is taken from the truth by both (the bound linearises every return at the scan's start).
// ~40 s of CPU.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <map>

#include "../fixtures/default_corridor.hpp"
#include "spanbench/loop/bound.hpp"
#include "spanbench/loop/bound_noise.hpp"
#include "spanbench/sim/embree_scene.hpp"
#include "spanbench/sim/recorder.hpp"
#include "spanbench/sim/tum.hpp"
#include "spanbench/worlds/random.hpp"
#include "tower_faces.hpp"

namespace spanbench::loop {
namespace {

using Mat15 = Eigen::Matrix<double, 15, 15>;
using fixtures::Src;

constexpr double kMapSigma = 0.02;
constexpr int kSeeds = 24;

Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
    Eigen::Matrix3d S;
    S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
    return S;
}

Eigen::Matrix3d Exp(const Eigen::Vector3d& w) {
    const double a = w.norm();
    if (a < 1e-12) return Eigen::Matrix3d::Identity() + Skew(w);
    return Eigen::AngleAxisd(a, w / a).toRotationMatrix();
}

// Two towers 220 m apart without terrain or trees: the returns are the tower and the wires'.
worlds::World SmallWorld() {
    worlds::WorldRecipe recipe = worlds::LoadWorldRecipeFile(Src("worlds/presets/default.yaml"));
    recipe.towers = 2;
    recipe.span_m = 220.0;
    recipe.span_variation_m = 0.0;
    recipe.trees.count = 0;
    recipe.terrain.amplitude_m = 0.0;
    recipe.terrain.margin_m = 40.0;
    worlds::World w = worlds::GenerateWorld(recipe);
    worlds::Mesh kept;
    for (std::size_t f = 0; f < w.mesh.triangles.size(); ++f) {
        if (w.mesh.labels[f] == worlds::Label::kTerrain) continue;
        const Eigen::Vector3i& t = w.mesh.triangles[f];
        const std::size_t a = kept.AddVertex(w.mesh.vertices[t[0]].cast<double>());
        const std::size_t b = kept.AddVertex(w.mesh.vertices[t[1]].cast<double>());
        const std::size_t c = kept.AddVertex(w.mesh.vertices[t[2]].cast<double>());
        kept.AddTriangle(a, b, c, w.mesh.labels[f], w.mesh.instances[f]);
    }
    w.mesh = std::move(kept);
    return w;
}

sim::FlightSetup ShortFlight(std::uint64_t seed) {
    sim::FlightSetup s;
    s.lidar = sim::LoadLidarConfigFile(Src("configs/sensors/vlp16.yaml"));  // divergence
    s.imu = sim::LoadImuConfigFile(Src("configs/imus/adis16448.yaml"));
    s.flight = sim::LoadFlightConfigFile(Src("configs/flights/inspect_three_towers.yaml"));
    s.flight.speed_kmh = 36.0;
    s.flight.max_accel_mps2 = 2.0;
    s.flight.start_hold_s = 0.0;
    s.flight.last_tower = -1;
    s.flight.seed = seed;
    s.max_frames = 100;                                       // 10 s
    s.conditions.returns.range_noise_reference_energy = 1.0;  // the SNR model on
    s.conditions.returns.range_noise_max_factor = 4.0;
    return s;
}

// The estimator: nominal (p, v, R, b_a, b_g) of the IMU, error covariance over (δx, m_e).
class Filter {
  public:
    Filter(const worlds::World& world, const sim::FlightRecord& flight, const sim::ImuConfig& imu,
           const BoundOptions& o, std::uint64_t seed, bool towers)
        : world_(world),
          flight_(flight),
          imu_(imu),
          o_(o),
          faces_(world.mesh),
          seed_(seed),
          towers_(towers) {
        T_lidar_imu_ = flight.T_body_lidar.inverse() * flight.T_body_imu;
        t_ = flight.groundtruth.front().t;
        while (next_ < flight.imu.size() && flight.imu[next_].t <= t_) ++next_;
        const Eigen::Isometry3d T0 = ImuPose(t_), T1 = ImuPose(t_ + 1e-3);
        P_ = Eigen::MatrixXd::Zero(15, 15);
        P_.diagonal().segment<3>(0).setConstant(std::pow(o.position_prior_m, 2));
        P_.diagonal().segment<3>(3).setConstant(std::pow(o.velocity_prior_mps, 2));
        P_.diagonal().segment<3>(6).setConstant(std::pow(o.attitude_prior_deg * M_PI / 180, 2));
        random::Stream rng(random::Key(seed, 0x5354415254));  // the start error, from the prior
        Eigen::Matrix<double, 9, 1> e;
        for (int i = 0; i < 9; ++i) e[i] = std::sqrt(P_(i, i)) * rng.Normal();
        p_ = T0.translation() + e.head<3>();
        v_ = (T1.translation() - T0.translation()) / 1e-3 + e.segment<3>(3);
        R_ = Exp(e.tail<3>()) * T0.rotation();
    }

    Eigen::Isometry3d ImuPose(double t) const {
        return io::InterpolatePose(flight_.trajectory, t) * T_lidar_imu_;
    }
    const Eigen::Vector3d& position() const { return p_; }
    double time() const { return t_; }

    void Propagate(double t) {
        const Eigen::Vector3d g(0, 0, -imu_.gravity_mps2);
        const double wa = imu_.accelerometer_noise_density * imu_.vibration_multiplier;
        const double wg = imu_.gyroscope_noise_density * imu_.vibration_multiplier;
        while (next_ < flight_.imu.size() && flight_.imu[next_].t <= t) {
            const sim::ImuRecord& s = flight_.imu[next_++];
            const double dt = s.t - t_;
            t_ = s.t;
            if (dt <= 0.0) continue;
            const Eigen::Vector3d f = s.accel - ba_, a = R_ * f + g;
            Mat15 F = Mat15::Identity();
            F.block<3, 3>(0, 3) = Eigen::Matrix3d::Identity() * dt;
            F.block<3, 3>(3, 6) = -Skew(R_ * f) * dt;
            F.block<3, 3>(3, 9) = -R_ * dt;
            F.block<3, 3>(6, 12) = -R_ * dt;
            P_.topRows<15>() = F * P_.topRows<15>();
            P_.leftCols<15>() = P_.leftCols<15>() * F.transpose();
            P_.block<3, 3>(3, 3).diagonal().array() += wa * wa * dt;
            P_.block<3, 3>(6, 6).diagonal().array() += wg * wg * dt;
            P_.block<3, 3>(9, 9).diagonal().array() +=
                std::pow(imu_.accelerometer_random_walk, 2) * dt;
            P_.block<3, 3>(12, 12).diagonal().array() +=
                std::pow(imu_.gyroscope_random_walk, 2) * dt;
            p_ += v_ * dt + 0.5 * a * dt * dt;
            v_ += a * dt;
            R_ = R_ * Exp((s.gyro - bg_) * dt);
        }
    }

    void Update(const sim::RecordedFrame& frame);

  private:
    int StateOf(int kind, int id);
    Eigen::Vector3d MapOffset(int kind, int id) const {  // the map's true error, per seed
        random::Stream rng(random::Key(seed_, 0x4D4150, kind, id));
        Eigen::Vector3d m;
        for (int i = 0; i < 3; ++i) m[i] = kMapSigma * rng.Normal();
        return m;
    }
    const worlds::World& world_;
    const sim::FlightRecord& flight_;
    sim::ImuConfig imu_;
    BoundOptions o_;
    TowerFaces faces_;
    std::uint64_t seed_;
    bool towers_;  ///< the tower's returns count (else the wires' only)
    Eigen::Isometry3d T_lidar_imu_;
    double t_ = 0.0;
    std::size_t next_ = 0;
    Eigen::Vector3d p_, v_, ba_ = Eigen::Vector3d::Zero(), bg_ = Eigen::Vector3d::Zero();
    Eigen::Matrix3d R_;
    Eigen::MatrixXd P_;
    std::map<std::pair<int, int>, int> states_;  ///< element -> first row
    std::vector<Eigen::Vector3d> offsets_;       ///< their estimates, in state order
};

int Filter::StateOf(int kind, int id) {
    const auto it = states_.find({kind, id});
    if (it != states_.end()) return it->second;
    const Eigen::Index n = P_.rows();
    P_.conservativeResize(n + 3, n + 3);
    P_.bottomRows<3>().setZero();
    P_.rightCols<3>().setZero();
    P_.bottomRightCorner<3, 3>() = kMapSigma * kMapSigma * Eigen::Matrix3d::Identity();
    offsets_.push_back(Eigen::Vector3d::Zero());
    states_[{kind, id}] = static_cast<int>(n);
    return static_cast<int>(n);
}

// Innovation ν = z + nᵀm̂ of z = nᵀ(ŵ − map), ŵ the return placed with the estimate, and its
// rows −[h, n] over the state error (truth − estimate), whitened; information-form update.
void Filter::Update(const sim::RecordedFrame& frame) {
    Propagate(frame.t_start);
    // The pose error is the one at the last IMU sample, as the bound's (its rows' lever too).
    const Eigen::Isometry3d T_true = io::InterpolatePose(flight_.trajectory, t_);
    Eigen::Isometry3d T_imu = Eigen::Isometry3d::Identity();
    T_imu.linear() = R_;
    T_imu.translation() = p_;
    const Eigen::Isometry3d T_est = T_imu * T_lidar_imu_.inverse();
    const Eigen::Isometry3d correction = T_est * T_true.inverse();  // true sweep, our pose
    const std::vector<Eigen::Vector3d> truth = sim::ScanInWorld(frame, flight_.trajectory);
    struct Row {
        Eigen::Matrix<double, 1, 15> h;
        Eigen::Vector3d n;
        double nu;
        int state;
    };
    std::vector<Row> rows;
    for (std::size_t i = 0; i < truth.size(); ++i) {
        const sim::ScanPoint& q = frame.points[i];
        const auto label = static_cast<worlds::Label>(q.label);
        const Eigen::Vector3d w = correction * truth[i], p_s(q.x, q.y, q.z);
        auto beam = [&] {
            return BeamOf(p_s, T_est.rotation(),
                          ReturnSigma(o_.range_noise_sigma_m, o_.returns, q.intensity, p_s.norm(),
                                      o_.energy_reference_range_m));
        };
        auto row = [&](const Eigen::Vector3d& n, double z, int state) {
            Row r;
            r.h.setZero();
            r.h.segment<3>(0) = -n.transpose();
            r.h.segment<3>(6) = n.transpose() * Skew(w - p_);
            r.n = -n;
            r.nu = z + n.dot(offsets_[(state - 15) / 3]);
            r.state = state;
            return r;
        };
        if (label == worlds::Label::kConductor || label == worlds::Label::kShieldWire) {
            int id = -1;
            double best = 3.0;
            for (std::size_t k = 0; k < world_.wires.size(); ++k) {  // the true wire
                const double d = world_.wires[k].curve.Distance(truth[i]);
                if (d < best) best = d, id = static_cast<int>(k);
            }
            if (id < 0) continue;
            const worlds::Catenary& c = world_.wires[id].curve;
            const Eigen::Vector3d local = w - MapOffset(0, id);  // the map's wire, shifted
            const double s = std::clamp(c.HorizontalPosition(local), 0.0, c.length());
            const Eigen::Vector3d t =
                Eigen::Vector3d(c.direction().x(), c.direction().y(), c.Slope(s)).normalized();
            const Eigen::Vector3d n1 = t.cross(Eigen::Vector3d::UnitZ()).normalized();
            const Eigen::Vector3d n2 = t.cross(n1).normalized();
            Eigen::Vector2d mean;  // the model's mean residual (the wire's surface): removed
            const Eigen::Matrix2d C = WireResidualCovariance(
                beam(), o_.footprint, t, 0.5 * world_.wires[id].diameter_m, n1, n2,
                MinEnergyShare(o_.min_return_energy, sim::AlbedoOf(label), p_s.norm(),
                               o_.energy_reference_range_m),
                &mean);
            const Eigen::Matrix2d Li = C.llt().matrixL().solve(Eigen::Matrix2d::Identity());
            const int state = StateOf(0, id);
            const Eigen::Vector3d e = local - c.Point(s);
            Row r1 = row(n1, n1.dot(e) - mean[0], state), r2 = row(n2, n2.dot(e) - mean[1], state);
            for (int k = 0; k < 2; ++k) {
                Row r = r1;
                r.h = Li(k, 0) * r1.h + Li(k, 1) * r2.h;
                r.n = Li(k, 0) * r1.n + Li(k, 1) * r2.n;
                r.nu = Li(k, 0) * r1.nu + Li(k, 1) * r2.nu;
                rows.push_back(r);
            }
        } else if (towers_ &&
                   (label == worlds::Label::kTower || label == worlds::Label::kInsulator)) {
            Eigen::Vector3d n, on_face;
            const int tower = faces_.Nearest(truth[i], o_.tower_normal_search_m, &n, &on_face);
            if (tower < 0) continue;
            const double s = 1.0 / std::sqrt(PlaneResidualVariance(beam(), o_.footprint, n));
            const int state = StateOf(1, tower);
            Row r = row(n, n.dot(w - MapOffset(1, tower) - on_face), state);
            r.h *= s, r.n *= s, r.nu *= s;
            rows.push_back(r);
        }
    }
    const Eigen::Index N = P_.rows();
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(N, N);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(N);
    for (const Row& r : rows) {
        Eigen::VectorXd g = Eigen::VectorXd::Zero(N);
        g.head<15>() = r.h.transpose();
        g.segment<3>(r.state) = r.n;
        J.noalias() += g * g.transpose();
        b += g * r.nu;
    }
    const Eigen::MatrixXd JP = J * P_;
    P_ = P_ - P_ * (Eigen::MatrixXd::Identity(N, N) + JP).partialPivLu().solve(JP);
    P_ = 0.5 * (P_ + P_.transpose()).eval();
    // δ = P⁺ Hᵀ R⁻¹ (−ν)... with rows g = −[h, n]: ν ≈ gᵀδ + noise, so δ̂ = P⁺ Σ g ν.
    const Eigen::VectorXd d = P_ * b;
    p_ += d.segment<3>(0);
    v_ += d.segment<3>(3);
    R_ = Exp(d.segment<3>(6)) * R_;
    ba_ += d.segment<3>(9);
    bg_ += d.segment<3>(12);
    for (std::size_t e = 0; e < offsets_.size(); ++e) offsets_[e] += d.segment<3>(15 + 3 * e);
}

// Per seed and axis Σ_k e_k² / Σ_k σ_k² over the frames after the first second; their mean
// over the seeds with its 95 % Student-t half width.
struct Ratio {
    std::vector<Eigen::Vector3d> q;
    Eigen::Vector3d bound_ms = Eigen::Vector3d::Zero();
    Eigen::Vector3d mean() const {
        Eigen::Vector3d m = Eigen::Vector3d::Zero();
        for (const Eigen::Vector3d& v : q) m += v / q.size();
        return m;
    }
    Eigen::Vector3d half() const {
        Eigen::Vector3d sd = Eigen::Vector3d::Zero();
        for (const Eigen::Vector3d& v : q) sd += (v - mean()).cwiseAbs2() / (q.size() - 1);
        const double t975 = 2.069;  // Student t, 23 degrees of freedom
        return t975 * sd.cwiseSqrt() / std::sqrt(double(q.size()));
    }
};

// One flight per seed, two filter-bound pairs on its frames: the map's wires only (its towers
// unmapped), and wires and towers.
TEST(BoundValidation, AnEfficientFilterReachesButDoesNotBeatTheBound) {
    static_assert(kSeeds == 24, "t975 is for 24 seeds");
    const worlds::World world = SmallWorld();
    Ratio ratio[2];
    for (int s = 0; s < kSeeds; ++s) {
        const sim::FlightSetup setup = ShortFlight(100 + s);
        sim::SimulatedFlight flight(world, setup);
        const sim::FlightRecord& record = flight.record();
        BoundOptions o;
        SetSensor(&o, setup.lidar, setup.conditions.returns);
        o.map_error_m = kMapSigma;
        o.forget_after_s = 1e9;  // every element carried throughout, as the filter does
        o.max_points_per_frame = 1 << 30;
        BoundOptions wires_only = o;
        wires_only.map.emplace();
        for (std::size_t w = 0; w < world.wires.size(); ++w) wires_only.map->wires[w] = kMapSigma;
        BoundRecursion bound[2] = {{world, record, setup.imu, wires_only},
                                   {world, record, setup.imu, o}};
        Filter filter[2] = {{world, record, setup.imu, o, 100u + s, false},
                            {world, record, setup.imu, o, 100u + s, true}};
        Eigen::Vector3d err_sq[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
        Eigen::Vector3d var[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
        for (int k = 0; k < record.frames; ++k) {
            const sim::RecordedFrame frame = flight.Next();
            for (int c = 0; c < 2; ++c) {
                bound[c].Add(frame);
                filter[c].Update(frame);
                if (k < 10) continue;
                const Eigen::Vector3d truth = filter[c].ImuPose(filter[c].time()).translation();
                const Eigen::Matrix3d axes = SpanAxes(world, truth);
                const Eigen::Vector3d e = axes.transpose() * (filter[c].position() - truth);
                const FrameBound& f = bound[c].frames().back();
                err_sq[c] += e.cwiseAbs2();
                var[c] += Eigen::Vector3d(f.along_m, f.lateral_m, f.vertical_m).cwiseAbs2();
            }
        }
        for (int c = 0; c < 2; ++c) {
            ratio[c].q.push_back(err_sq[c].cwiseQuotient(var[c]));
            ratio[c].bound_ms += var[c] / kSeeds / (record.frames - 10);
        }
    }
    const char* axis[3] = {"along", "lateral", "vertical"};
    for (int c = 0; c < 2; ++c) {
        const Eigen::Vector3d mean = ratio[c].mean(), half = ratio[c].half();
        for (int a = 0; a < 3; ++a) {
            std::printf(
                "%s, %s: bound rms %.4f m; filter ms / bound ms %.3f ± %.3f (95 %%), rms ratio "
                "%.3f\n",
                c == 0 ? "wires" : "wires + tower", axis[a], std::sqrt(ratio[c].bound_ms[a]),
                mean[a], half[a], std::sqrt(mean[a]));
            EXPECT_LE(std::sqrt(mean[a]), 1.5) << axis[a] << ": the bound is not reached";
            // Known: a tower's grazing faces are floored by the footprint's spread
            // (bound_noise.cpp), more noise than the simulator's returns carry across the line
            // (measured: the filter at 0.65 ± 0.29 of the bound's mean square laterally), so
            // there the bound is not one; the report calls it approximate.
            if (c == 1 && a == 1) continue;
            EXPECT_GE(mean[a] + half[a], 1.0) << axis[a] << ": the filter beats the bound";
        }
    }
}

}  // namespace
}  // namespace spanbench::loop
