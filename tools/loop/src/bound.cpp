// Posterior Cramér–Rao bound: EKF covariance recursion linearised at the true state.
// Error state δx = (δp, δv, δθ, δb_a, δb_g), global angle errors (Solà 2017, Sec. 7.2):
//   δp' = δv,  δv' = −[R a_m]× δθ − R δb_a − R n_a,  δθ' = −R δb_g − R n_g,
//   δb_a' = n_ba,  δb_g' = n_bg.
// Augmented with one 3-state offset m_e per map element in view (static, prior σ_e² I): a
// return's residual nᵀ(w − curve) is hᵀδx − nᵀm_e + noise, the noise the simulator's
// (bound_noise.hpp): a wire return's two residuals with their 2×2 covariance C, whitened by
// C^(−1/2); a plane return's with its variance along the normal.
#include "spanbench/loop/bound.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "spanbench/loop/bound_noise.hpp"
#include "spanbench/sim/embree_scene.hpp"
#include "spanbench/sim/tum.hpp"
#include "spanbench/worlds/random.hpp"
#include "tower_faces.hpp"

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

// The sums of one map element's whitened returns (rows h_i, normals n_i, each over its σ;
// `weight` the thinning stride): the information of (δx, m_e) is [HᵀH, −HᵀA; −AᵀH, AᵀA].
struct ElementSums {
    Mat15 HtH = Mat15::Zero();
    Eigen::Matrix<double, 15, 3> HtA = Eigen::Matrix<double, 15, 3>::Zero();
    Eigen::Matrix3d AtA = Eigen::Matrix3d::Zero();
    void Add(const Row15& h, const Eigen::Vector3d& n, double weight) {
        HtH += weight * h.transpose() * h;
        HtA += weight * h.transpose() * n.transpose();
        AtA += weight * n * n.transpose();
    }
};

// A plane return along its face normal n.
void AddPlane(ElementSums& sums, const BoundOptions& o, const BeamGeometry& beam,
              const Eigen::Vector3d& n, const Eigen::Vector3d& w, const Eigen::Vector3d& p,
              double weight, double extinction_per_m = 0.0) {
    const double var = o.beam_model ? PlaneResidualVariance(beam, o.footprint, n, extinction_per_m)
                                    : o.range_noise_sigma_m * o.range_noise_sigma_m;
    const double s = 1.0 / std::sqrt(var);
    sums.Add(s * ResidualRow(n, w, p), s * n, weight);
}

// The conductor nearest to w within 3 m, its two unit normals across the tangent (and the
// tangent); null if none.
const worlds::Wire* WireNormals(const worlds::World& world, const Eigen::Vector3d& w,
                                Eigen::Vector3d* n1, Eigen::Vector3d* n2, Eigen::Vector3d* t) {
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
    *t = tangent;
    return nearest;
}

// σ of a map element's offset (kind 0 wire, 1 tower, 2 ground tile, 3 tree); false if the map
// lacks it. A map without measured ground tiles gives the ground `map_error_m`.
bool MapSigma(const BoundOptions& o, int kind, int id, double* sigma) {
    *sigma = o.map_error_m;
    if (!o.map || (kind == 2 && o.map->ground.empty())) return true;
    const std::map<int, double>& held = kind == 0   ? o.map->wires
                                        : kind == 1 ? o.map->towers
                                        : kind == 2 ? o.map->ground
                                                    : o.map->trees;
    const auto it = held.find(id);
    if (it == held.end()) return false;
    *sigma = it->second;
    return true;
}

// Standard normal draws, keyed: the same realisations on every run.
Eigen::MatrixXd Normals(Eigen::Index rows, Eigen::Index cols, std::uint64_t key) {
    random::Stream rng(key);
    Eigen::MatrixXd z(rows, cols);
    for (Eigen::Index c = 0; c < cols; ++c)
        for (Eigen::Index r = 0; r < rows; ++r) z(r, c) = rng.Normal();
    return z;
}

}  // namespace

BoundRecursion::BoundRecursion(const worlds::World& world, const sim::FlightRecord& flight,
                               const sim::ImuConfig& imu, const BoundOptions& options)
    : world_(world),
      flight_(flight),
      imu_(imu),
      options_(options),
      towers_(std::make_unique<TowerFaces>(world.mesh)),
      trees_(options.trees ? std::make_unique<TowerFaces>(world.mesh, true) : nullptr) {
    P_ = Eigen::MatrixXd::Zero(15, 15);
    const double deg = M_PI / 180.0;
    P_.block<3, 3>(0, 0).diagonal().setConstant(std::pow(options.position_prior_m, 2));
    P_.block<3, 3>(3, 3).diagonal().setConstant(std::pow(options.velocity_prior_mps, 2));
    P_.block<3, 3>(6, 6).diagonal().setConstant(std::pow(options.attitude_prior_deg * deg, 2));
    P_.block<3, 3>(9, 9).diagonal().setConstant(std::pow(options.accel_bias_prior_mps2, 2));
    P_.block<3, 3>(12, 12).diagonal().setConstant(std::pow(options.gyro_bias_prior_radps, 2));
    const int runs = std::max(0, options.monte_carlo_runs);
    E_ = P_.diagonal().cwiseSqrt().asDiagonal() * Normals(15, runs, options.monte_carlo_seed);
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
        // The map offsets are static: only the 15 rows and columns of the pose states move.
        P_.topRows<15>() = F * P_.topRows<15>();
        P_.leftCols<15>() = P_.leftCols<15>() * F.transpose();
        if (E_.cols() > 0) {
            E_.topRows<15>() = F * E_.topRows<15>();
            const Eigen::MatrixXd z =
                Normals(12, E_.cols(), random::Key(options_.monte_carlo_seed, 0x494D55, next_imu_));
            const double sd = std::sqrt(dt);
            E_.middleRows<3>(3) += white_a * sd * z.topRows<3>();
            E_.middleRows<3>(6) += white_g * sd * z.middleRows<3>(3);
            E_.middleRows<3>(9) += imu_.accelerometer_random_walk * sd * z.middleRows<3>(6);
            E_.middleRows<3>(12) += imu_.gyroscope_random_walk * sd * z.bottomRows<3>();
        }
        P_.block<3, 3>(3, 3).diagonal().array() += white_a * white_a * dt;
        P_.block<3, 3>(6, 6).diagonal().array() += white_g * white_g * dt;
        P_.block<3, 3>(9, 9).diagonal().array() +=
            imu_.accelerometer_random_walk * imu_.accelerometer_random_walk * dt;
        P_.block<3, 3>(12, 12).diagonal().array() +=
            imu_.gyroscope_random_walk * imu_.gyroscope_random_walk * dt;
    }
}

int BoundRecursion::StateOf(int kind, int id, double sigma) {
    for (std::size_t i = 0; i < elements_.size(); ++i) {
        if (elements_[i].kind == kind && elements_[i].id == id) return 15 + 3 * int(i);
    }
    const Eigen::Index n = P_.rows();
    P_.conservativeResize(n + 3, n + 3);
    P_.bottomRows<3>().setZero();
    P_.rightCols<3>().setZero();
    P_.bottomRightCorner<3, 3>() = sigma * sigma * Eigen::Matrix3d::Identity();
    elements_.push_back({kind, id, t_});
    E_.conservativeResize(n + 3, E_.cols());  // this realisation's map offset
    E_.bottomRows<3>() =
        sigma * Normals(3, E_.cols(), random::Key(options_.monte_carlo_seed, 0x4D4150, kind, id));
    return static_cast<int>(n);
}

void BoundRecursion::Forget(double t) {
    // Marginalising a Gaussian state out of a covariance is dropping its rows and columns.
    std::vector<int> keep(15);
    for (int i = 0; i < 15; ++i) keep[i] = i;
    std::vector<Element> kept;
    for (std::size_t e = 0; e < elements_.size(); ++e) {
        if (t - elements_[e].last_seen >= options_.forget_after_s) continue;
        for (int k = 0; k < 3; ++k) keep.push_back(15 + 3 * int(e) + k);
        kept.push_back(elements_[e]);
    }
    if (kept.size() == elements_.size()) return;
    const Eigen::MatrixXd reduced = P_(keep, keep);
    P_ = reduced;
    const Eigen::MatrixXd errors = E_(keep, Eigen::all);
    E_ = errors;
    elements_ = std::move(kept);
}

std::optional<Eigen::Matrix3d> BoundRecursion::ElementCovariance(int kind, int id) const {
    for (std::size_t i = 0; i < elements_.size(); ++i) {
        if (elements_[i].kind == kind && elements_[i].id == id) {
            return Eigen::Matrix3d(P_.block<3, 3>(15 + 3 * i, 15 + 3 * i));
        }
    }
    return std::nullopt;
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
    // Keyed (kind, id), ordered: the same sums and states on every run.
    std::map<std::pair<int, int>, ElementSums> sums;
    FrameBound b;
    b.t = frame.t_start;
    double unused = 0.0;
    const Eigen::Matrix3d R_lidar = T_world_lidar.rotation();
    const double crowns = options_.returns.extinction_per_m();
    for (double x = 0.0; x < n; x += stride) {
        const std::size_t i = static_cast<std::size_t>(x);
        const sim::ScanPoint& q = frame.points[i];
        const auto label = static_cast<worlds::Label>(q.label);
        const Eigen::Vector3d& w = world_points[i];
        const Eigen::Vector3d p_s(q.x, q.y, q.z);
        auto beam = [&] {
            const double sigma =
                ReturnSigma(options_.range_noise_sigma_m, options_.returns, q.intensity, p_s.norm(),
                            options_.energy_reference_range_m);
            return BeamOf(p_s, R_lidar, sigma);
        };
        if (label == worlds::Label::kConductor || label == worlds::Label::kShieldWire) {
            Eigen::Vector3d n1, n2, tangent;
            const worlds::Wire* wire = WireNormals(world_, w, &n1, &n2, &tangent);
            if (wire == nullptr) continue;
            const int id = static_cast<int>(wire - world_.wires.data());
            if (!MapSigma(options_, 0, id, &unused)) continue;  // a wire the map does not hold
            Eigen::Matrix<double, 2, 15> H;
            H << ResidualRow(n1, w, p_imu), ResidualRow(n2, w, p_imu);
            Eigen::Matrix<double, 2, 3> A;
            A << n1.transpose(), n2.transpose();
            Eigen::Matrix2d C = Eigen::Matrix2d::Identity() * options_.range_noise_sigma_m *
                                options_.range_noise_sigma_m;
            if (options_.beam_model) {
                const double share =
                    MinEnergyShare(options_.min_return_energy, sim::AlbedoOf(label), p_s.norm(),
                                   options_.energy_reference_range_m);
                C = WireResidualCovariance(beam(), options_.footprint, tangent,
                                           0.5 * wire->diameter_m, n1, n2, share);
            }
            // Whitened by L⁻¹ (C = L Lᵀ): two independent unit-variance residuals.
            const Eigen::LLT<Eigen::Matrix2d> llt(C);
            const Eigen::Matrix<double, 2, 15> Hw = llt.matrixL().solve(H);
            const Eigen::Matrix<double, 2, 3> Aw = llt.matrixL().solve(A);
            for (int k = 0; k < 2; ++k) sums[{0, id}].Add(Hw.row(k), Aw.row(k), stride);
            ++b.wire_returns;
        } else if (label == worlds::Label::kTower || label == worlds::Label::kInsulator) {
            Eigen::Vector3d nrm;
            const int tower = towers_->Nearest(w, options_.tower_normal_search_m, &nrm);
            if (tower < 0 || !MapSigma(options_, 1, tower, &unused)) continue;
            AddPlane(sums[{1, tower}], options_, beam(), nrm, w, p_imu, stride);
            ++b.tower_returns;
        } else if (label == worlds::Label::kVegetation && trees_) {
            // A porous crown's echo lies a free path 1/μ deep (canopy.hpp): along the beam.
            Eigen::Vector3d nrm;
            const int tree = trees_->Nearest(w, options_.tower_normal_search_m, &nrm);
            if (tree < 0 || !MapSigma(options_, 3, tree, &unused)) continue;
            AddPlane(sums[{3, tree}], options_, beam(), nrm, w, p_imu, stride, crowns);
        } else if (label == worlds::Label::kTerrain && options_.terrain) {
            const int tile = GroundTile(w);
            if (!MapSigma(options_, 2, tile, &unused)) continue;
            const double e = 0.5;  // central differences of the true terrain surface
            const worlds::Terrain& ground = world_.terrain;
            const Eigen::Vector3d nrm =
                Eigen::Vector3d(
                    -(ground.Height(w.x() + e, w.y()) - ground.Height(w.x() - e, w.y())),
                    -(ground.Height(w.x(), w.y() + e) - ground.Height(w.x(), w.y() - e)), 2.0 * e)
                    .normalized();
            AddPlane(sums[{2, tile}], options_, beam(), nrm, w, p_imu, stride);
        }
    }
    // States first (they resize P), then the joint information σ⁻²[HᵀH, −HᵀA; −AᵀH, AᵀA].
    std::vector<std::pair<int, const ElementSums*>> offsets;
    for (const auto& [key, e] : sums) {
        double sigma_map = 0.0;
        MapSigma(options_, key.first, key.second, &sigma_map);
        if (sigma_map > 0.0) offsets.emplace_back(StateOf(key.first, key.second, sigma_map), &e);
        for (Element& el : elements_) {
            if (el.kind == key.first && el.id == key.second) el.last_seen = frame.t_start;
        }
    }
    const Eigen::Index N = P_.rows();
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(N, N);
    for (const auto& [key, e] : sums) J.topLeftCorner<15, 15>() += e.HtH;
    for (const auto& [k, e] : offsets) {
        J.block<15, 3>(0, k) = -e->HtA;
        J.block<3, 15>(k, 0) = -e->HtA.transpose();
        J.block<3, 3>(k, k) = e->AtA;
    }
    // P⁺ = (P⁻¹ + J)⁻¹ in the information-safe form P⁺ = P − P (I + J P)⁻¹ J P.
    const Eigen::MatrixXd JP = J * P_;
    const Eigen::MatrixXd S = Eigen::MatrixXd::Identity(N, N) + JP;
    P_ = P_ - P_ * S.partialPivLu().solve(JP);
    P_ = 0.5 * (P_ + P_.transpose()).eval();
    if (E_.cols() > 0) {
        // The optimal estimator's error, e⁺ = (I − P⁺J) e⁻ − P⁺u with u = Hᵀ R⁻¹ v ~ N(0, J):
        // its covariance is P⁺ (P⁺ P⁻⁻¹ P⁻ P⁻⁻¹ P⁺ + P⁺ J P⁺ = P⁺).
        const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(J);
        const Eigen::MatrixXd u =
            eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal() *
            Normals(N, E_.cols(),
                    random::Key(options_.monte_carlo_seed, 0x5343414E, frames_.size()));
        E_ = (E_ - P_ * (J * E_)) - P_ * u;
    }
    Forget(frame.t_start);
    const Eigen::Matrix3d axes = SpanAxes(world_, p_imu);
    const Eigen::Matrix3d Pp = axes.transpose() * P_.block<3, 3>(0, 0) * axes;
    b.along_m = std::sqrt(std::max(0.0, Pp(0, 0)));
    b.lateral_m = std::sqrt(std::max(0.0, Pp(1, 1)));
    b.vertical_m = std::sqrt(std::max(0.0, Pp(2, 2)));
    // The zone of the lidar's position, as the score takes it.
    b.zone = world_.towers.size() >= 2 ? world_.ZoneAt(T_world_lidar.translation().head<2>())
                                       : worlds::Zone{worlds::Zone::Kind::kSpan, 0};
    b.map_states = static_cast<int>(elements_.size());
    if (E_.cols() > 0) {
        std::vector<double>& sq = run_along_sq_.emplace_back(E_.cols());
        for (Eigen::Index r = 0; r < E_.cols(); ++r) {
            sq[r] = std::pow(axes.col(0).dot(E_.col(r).head<3>()), 2);
        }
    }
    frames_.push_back(b);
}

}  // namespace spanbench::loop
