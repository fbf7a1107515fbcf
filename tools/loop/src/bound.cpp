// Posterior Cramér–Rao bound: EKF covariance recursion linearised at the true state.
// Error state δx = (δp, δv, δθ, δb_a, δb_g), global angle errors (Solà 2017, Sec. 7.2):
//   δp' = δv,  δv' = −[R a_m]× δθ − R δb_a − R n_a,  δθ' = −R δb_g − R n_g,
//   δb_a' = n_ba,  δb_g' = n_bg.
#include "spanbench/loop/bound.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <unordered_map>

#include "spanbench/sim/tum.hpp"

namespace spanbench::loop {
namespace {

using Mat15 = Eigen::Matrix<double, 15, 15>;
using Row15 = Eigen::Matrix<double, 1, 15>;

Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
    Eigen::Matrix3d S;
    S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
    return S;
}

// ∂(nᵀ w)/∂δx for a return at world point w seen from the IMU at p: w = p + R b, so
// δw = δp + δθ × (w − p) = δp − [w − p]× δθ.
Row15 ResidualRow(const Eigen::Vector3d& n, const Eigen::Vector3d& w, const Eigen::Vector3d& p) {
    Row15 h = Row15::Zero();
    h.segment<3>(0) = n.transpose();
    h.segment<3>(6) = -n.transpose() * Skew(w - p);
    return h;
}

// The information of one map element's returns (rows h_i, normals n_i, noise σ) when the map
// element is off by a common offset m ~ N(0, σ_m² I): with R = σ² I + σ_m² A Aᵀ (rows of A = n_iᵀ),
// Woodbury gives J = σ⁻² [HᵀH − HᵀA (σ²/σ_m² I + AᵀA)⁻¹ AᵀH].
struct ElementInformation {
    Mat15 HtH = Mat15::Zero();
    Eigen::Matrix<double, 15, 3> HtA = Eigen::Matrix<double, 15, 3>::Zero();
    Eigen::Matrix3d AtA = Eigen::Matrix3d::Zero();
    void Add(const Row15& h, const Eigen::Vector3d& n, double weight) {
        HtH += weight * h.transpose() * h;
        HtA += weight * h.transpose() * n.transpose();
        AtA += weight * n * n.transpose();
    }
    // `weight` above is stride (thinning); σ enters here.
    Mat15 Information(double sigma, double sigma_map) const {
        const double s2 = sigma * sigma;
        if (sigma_map <= 0.0) return HtH / s2;
        const Eigen::Matrix3d M =
            (s2 / (sigma_map * sigma_map)) * Eigen::Matrix3d::Identity() + AtA;
        return (HtH - HtA * M.ldlt().solve(HtA.transpose())) / s2;
    }
};

// The conductor nearest to w within 3 m, its two unit normals across the tangent; false if none.
const worlds::Wire* WireNormals(const worlds::World& world, const Eigen::Vector3d& w,
                                Eigen::Vector3d* n1, Eigen::Vector3d* n2) {
    double best = 3.0;
    const worlds::Wire* nearest = nullptr;
    for (const worlds::Wire& wire : world.wires) {
        const worlds::Catenary& c = wire.curve;
        const double s = c.HorizontalPosition(w);
        if (s < -5.0 || s > c.length() + 5.0) continue;
        const double d = c.Distance(w);
        if (d < best) best = d, nearest = &wire;
    }
    if (nearest == nullptr) return nullptr;
    const worlds::Catenary& c = nearest->curve;
    const double s = std::clamp(c.HorizontalPosition(w), 0.0, c.length());
    const Eigen::Vector3d tangent =
        Eigen::Vector3d(c.direction().x(), c.direction().y(), c.Slope(s)).normalized();
    *n1 = tangent.cross(Eigen::Vector3d::UnitZ()).normalized();  // horizontal, across
    *n2 = tangent.cross(*n1).normalized();                       // in the vertical plane
    return nearest;
}

}  // namespace

// Tower and insulator faces in a spatial hash: the true face normal of a tower return.
struct BoundRecursion::Towers {
    double cell = 2.0;
    std::unordered_map<std::int64_t, std::vector<int>> cells;
    const worlds::Mesh& mesh;
    static std::int64_t Key(int x, int y, int z) {
        return (static_cast<std::int64_t>(x) * 73856093) ^
               (static_cast<std::int64_t>(y) * 19349663) ^
               (static_cast<std::int64_t>(z) * 83492791);
    }
    explicit Towers(const worlds::Mesh& m) : mesh(m) {
        for (std::size_t f = 0; f < m.triangles.size(); ++f) {
            if (m.labels[f] != worlds::Label::kTower && m.labels[f] != worlds::Label::kInsulator) {
                continue;
            }
            Eigen::Vector3f lo = m.vertices[m.triangles[f][0]], hi = lo;
            for (int k = 1; k < 3; ++k) {
                lo = lo.cwiseMin(m.vertices[m.triangles[f][k]]);
                hi = hi.cwiseMax(m.vertices[m.triangles[f][k]]);
            }
            for (int x = int(std::floor(lo.x() / cell)); x <= int(std::floor(hi.x() / cell)); ++x)
                for (int y = int(std::floor(lo.y() / cell)); y <= int(std::floor(hi.y() / cell));
                     ++y)
                    for (int z = int(std::floor(lo.z() / cell));
                         z <= int(std::floor(hi.z() / cell)); ++z)
                        cells[Key(x, y, z)].push_back(static_cast<int>(f));
        }
    }
    // Normal of the face whose plane is nearest to w (within `max_d`) and that face's tower
    // instance; -1 if none.
    int Normal(const Eigen::Vector3d& w, double max_d, Eigen::Vector3d* n) const {
        const auto it = cells.find(Key(int(std::floor(w.x() / cell)), int(std::floor(w.y() / cell)),
                                       int(std::floor(w.z() / cell))));
        if (it == cells.end()) return -1;
        double best = max_d;
        int found = -1;
        for (int f : it->second) {
            const Eigen::Vector3d a = mesh.vertices[mesh.triangles[f][0]].cast<double>();
            const Eigen::Vector3d b = mesh.vertices[mesh.triangles[f][1]].cast<double>();
            const Eigen::Vector3d c = mesh.vertices[mesh.triangles[f][2]].cast<double>();
            Eigen::Vector3d normal = (b - a).cross(c - a);
            if (normal.norm() < 1e-12) continue;
            normal.normalize();
            const double d = std::abs(normal.dot(w - a));
            // Inside the triangle's slab (projected point within the face's bounding box + 5 cm).
            const Eigen::Vector3d q = w - normal.dot(w - a) * normal;
            const Eigen::Vector3d lo = a.cwiseMin(b).cwiseMin(c).array() - 0.05;
            const Eigen::Vector3d hi = a.cwiseMax(b).cwiseMax(c).array() + 0.05;
            if ((q.array() < lo.array()).any() || (q.array() > hi.array()).any()) continue;
            if (d < best) best = d, *n = normal, found = mesh.instances[f];
        }
        return found;
    }
};

Eigen::Matrix3d SpanAxes(const worlds::World& world, const Eigen::Vector3d& position) {
    Eigen::Vector2d dir = Eigen::Vector2d::UnitX();
    if (world.towers.size() >= 2) {
        const worlds::Zone zone = world.ZoneAt(position.head<2>());
        const int s = std::min<int>(zone.index, static_cast<int>(world.towers.size()) - 2);
        dir = (world.towers[s + 1].base - world.towers[s].base).head<2>().normalized();
    }
    Eigen::Matrix3d axes;
    axes.col(0) = Eigen::Vector3d(dir.x(), dir.y(), 0.0);
    axes.col(1) = Eigen::Vector3d(-dir.y(), dir.x(), 0.0);
    axes.col(2) = Eigen::Vector3d::UnitZ();
    return axes;
}

BoundRecursion::BoundRecursion(const worlds::World& world, const sim::FlightRecord& flight,
                               const sim::ImuConfig& imu, const BoundOptions& options)
    : world_(world),
      flight_(flight),
      imu_(imu),
      options_(options),
      towers_(std::make_unique<Towers>(world.mesh)) {
    P_.setZero();
    const double deg = M_PI / 180.0;
    P_.block<3, 3>(0, 0).diagonal().setConstant(std::pow(options.position_prior_m, 2));
    P_.block<3, 3>(3, 3).diagonal().setConstant(std::pow(options.velocity_prior_mps, 2));
    P_.block<3, 3>(6, 6).diagonal().setConstant(std::pow(options.attitude_prior_deg * deg, 2));
    P_.block<3, 3>(9, 9).diagonal().setConstant(std::pow(options.accel_bias_prior_mps2, 2));
    P_.block<3, 3>(12, 12).diagonal().setConstant(std::pow(options.gyro_bias_prior_radps, 2));
    t_ = flight.groundtruth.empty() ? 0.0 : flight.groundtruth.front().t;
    while (next_imu_ < flight.imu.size() && flight.imu[next_imu_].t <= t_) ++next_imu_;
}

BoundRecursion::~BoundRecursion() = default;

void BoundRecursion::PropagateTo(double t) {
    const Eigen::Isometry3d T_lidar_imu =
        flight_.T_body_lidar.inverse() * flight_.T_body_imu;  // IMU pose from the lidar's
    const double white_a = imu_.accelerometer_noise_density * imu_.vibration_multiplier;
    const double white_g = imu_.gyroscope_noise_density * imu_.vibration_multiplier;
    while (next_imu_ < flight_.imu.size() && flight_.imu[next_imu_].t <= t) {
        const sim::ImuRecord& s = flight_.imu[next_imu_++];
        const double dt = s.t - t_;
        t_ = s.t;
        if (dt <= 0.0) continue;
        const Eigen::Matrix3d R =
            (io::InterpolatePose(flight_.trajectory, s.t) * T_lidar_imu).rotation();
        Mat15 F = Mat15::Identity();
        F.block<3, 3>(0, 3) = Eigen::Matrix3d::Identity() * dt;
        F.block<3, 3>(3, 6) = -Skew(R * s.accel) * dt;
        F.block<3, 3>(3, 9) = -R * dt;
        F.block<3, 3>(6, 12) = -R * dt;
        P_ = F * P_ * F.transpose();
        P_.block<3, 3>(3, 3).diagonal().array() += white_a * white_a * dt;
        P_.block<3, 3>(6, 6).diagonal().array() += white_g * white_g * dt;
        P_.block<3, 3>(9, 9).diagonal().array() +=
            imu_.accelerometer_random_walk * imu_.accelerometer_random_walk * dt;
        P_.block<3, 3>(12, 12).diagonal().array() +=
            imu_.gyroscope_random_walk * imu_.gyroscope_random_walk * dt;
    }
}

void BoundRecursion::Add(const sim::RecordedFrame& frame) {
    PropagateTo(frame.t_start);
    const Eigen::Isometry3d T_world_lidar = io::InterpolatePose(flight_.trajectory, frame.t_start);
    const Eigen::Vector3d p_imu =
        (T_world_lidar * flight_.T_body_lidar.inverse() * flight_.T_body_imu).translation();
    const std::vector<Eigen::Vector3d> world_points = sim::ScanInWorld(frame, flight_.trajectory);
    const std::size_t n = world_points.size();
    const double stride =
        std::max(1.0, static_cast<double>(n) / std::max(1, options_.max_points_per_frame));
    std::map<int, ElementInformation> wires, towers;  // ordered: the same sums on every run
    FrameBound b;
    b.t = frame.t_start;
    for (double x = 0.0; x < n; x += stride) {
        const std::size_t i = static_cast<std::size_t>(x);
        const auto label = static_cast<worlds::Label>(frame.points[i].label);
        const Eigen::Vector3d& w = world_points[i];
        if (label == worlds::Label::kConductor || label == worlds::Label::kShieldWire) {
            Eigen::Vector3d n1, n2;
            const worlds::Wire* wire = WireNormals(world_, w, &n1, &n2);
            if (wire == nullptr) continue;
            for (const Eigen::Vector3d& nrm : {n1, n2}) {
                wires[static_cast<int>(wire - world_.wires.data())].Add(ResidualRow(nrm, w, p_imu),
                                                                        nrm, stride);
            }
            ++b.wire_returns;
        } else if (label == worlds::Label::kTower || label == worlds::Label::kInsulator) {
            Eigen::Vector3d nrm;
            const int tower = towers_->Normal(w, options_.tower_normal_search_m, &nrm);
            if (tower < 0) continue;
            towers[tower].Add(ResidualRow(nrm, w, p_imu), nrm, stride);
            ++b.tower_returns;
        } else if (label == worlds::Label::kTerrain && options_.terrain) {
            const double e = 0.5;  // central differences of the true terrain surface
            const worlds::Terrain& ground = world_.terrain;
            const Eigen::Vector3d nrm =
                Eigen::Vector3d(
                    -(ground.Height(w.x() + e, w.y()) - ground.Height(w.x() - e, w.y())),
                    -(ground.Height(w.x(), w.y() + e) - ground.Height(w.x(), w.y() - e)), 2.0 * e)
                    .normalized();
            towers[-1].Add(ResidualRow(nrm, w, p_imu), nrm, stride);  // key -1: the terrain
        }
    }
    Mat15 information = Mat15::Zero();
    const double sigma = options_.range_noise_sigma_m, sigma_map = options_.map_error_m;
    for (const auto& [key, e] : wires) information += e.Information(sigma, sigma_map);
    for (const auto& [key, e] : towers) information += e.Information(sigma, sigma_map);
    // P⁺ = (P⁻¹ + J)⁻¹ in the information-safe form P⁺ = P − P (I + J P)⁻¹ J P.
    const Mat15 S = Mat15::Identity() + information * P_;
    P_ = P_ - P_ * S.partialPivLu().solve(information * P_);
    P_ = 0.5 * (P_ + P_.transpose());
    const Eigen::Matrix3d axes = SpanAxes(world_, p_imu);
    const Eigen::Matrix3d Pp = axes.transpose() * P_.block<3, 3>(0, 0) * axes;
    b.along_m = std::sqrt(std::max(0.0, Pp(0, 0)));
    b.lateral_m = std::sqrt(std::max(0.0, Pp(1, 1)));
    b.vertical_m = std::sqrt(std::max(0.0, Pp(2, 2)));
    b.zone = world_.towers.size() >= 2 ? world_.ZoneAt(p_imu.head<2>())
                                       : worlds::Zone{worlds::Zone::Kind::kSpan, 0};
    frames_.push_back(b);
}

std::string BoundCsv(const std::vector<FrameBound>& frames) {
    std::string out = "t,along_m,lateral_m,vertical_m,zone,wire_returns,tower_returns\n";
    char line[200];
    for (const FrameBound& f : frames) {
        std::snprintf(line, sizeof(line), "%.6f,%.6g,%.6g,%.6g,%s%d,%d,%d\n", f.t, f.along_m,
                      f.lateral_m, f.vertical_m,
                      f.zone.kind == worlds::Zone::Kind::kTower ? "T" : "S", f.zone.index,
                      f.wire_returns, f.tower_returns);
        out += line;
    }
    return out;
}

BoundSummary BoundRecursion::Summary() const {
    BoundSummary s;
    for (const FrameBound& f : frames_) {
        if (f.zone.kind != worlds::Zone::Kind::kSpan) continue;
        s.along_rms_m += f.along_m * f.along_m;
        s.lateral_rms_m += f.lateral_m * f.lateral_m;
        s.vertical_rms_m += f.vertical_m * f.vertical_m;
        ++s.span_frames;
    }
    if (s.span_frames > 0) {
        s.along_rms_m = std::sqrt(s.along_rms_m / s.span_frames);
        s.lateral_rms_m = std::sqrt(s.lateral_rms_m / s.span_frames);
        s.vertical_rms_m = std::sqrt(s.vertical_rms_m / s.span_frames);
    }
    return s;
}

}  // namespace spanbench::loop
