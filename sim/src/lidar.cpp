// The spinning-lidar firing loop: per-firing pose (motion distortion), sub-ray casting, returns,
// range noise, quantisation and per-return faults.
#include "spanbench/sim/lidar.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "spanbench/common/random.hpp"

namespace spanbench::sim {

namespace {

constexpr int kSequencesPerChunk = 16;
constexpr std::uint64_t kFrameLossStream = 0x6c6f737300000000ull;  // "loss"
constexpr std::uint64_t kOutlierSlot = 2;

inline void InitRay(RTCRayHit& rh, const Eigen::Vector3d& o, const Eigen::Vector3d& d, float tfar) {
    rh.ray.org_x = static_cast<float>(o.x());
    rh.ray.org_y = static_cast<float>(o.y());
    rh.ray.org_z = static_cast<float>(o.z());
    rh.ray.tnear = 0.0f;
    rh.ray.dir_x = static_cast<float>(d.x());
    rh.ray.dir_y = static_cast<float>(d.y());
    rh.ray.dir_z = static_cast<float>(d.z());
    rh.ray.time = 0.0f;
    rh.ray.tfar = tfar;
    rh.ray.mask = 0xFFFFFFFFu;
    rh.ray.id = 0;
    rh.ray.flags = 0;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
}

template <int N>
struct PacketOf;
template <>
struct PacketOf<8> {
    using type = RTCRayHit8;
};
template <>
struct PacketOf<16> {
    using type = RTCRayHit16;
};

// Casts n ≤ N rays as one packet; got[k] tells whether ray k hit, out[k] what it hit.
template <int N, class Intersect>
void CastPacket(const WorldScene& scene, RTCIntersectContext* context, const Eigen::Vector3d* orgs,
                const Eigen::Vector3d* dirs, int n, float tfar, SubHit* out, bool* got,
                Intersect intersect) {
    using Packet = typename PacketOf<N>::type;
    Packet rh;
    alignas(64) int valid[N];
    for (int k = 0; k < N; ++k) {
        valid[k] = k < n ? -1 : 0;
        const int i = k < n ? k : 0;
        rh.ray.org_x[k] = static_cast<float>(orgs[i].x());
        rh.ray.org_y[k] = static_cast<float>(orgs[i].y());
        rh.ray.org_z[k] = static_cast<float>(orgs[i].z());
        rh.ray.dir_x[k] = static_cast<float>(dirs[i].x());
        rh.ray.dir_y[k] = static_cast<float>(dirs[i].y());
        rh.ray.dir_z[k] = static_cast<float>(dirs[i].z());
        rh.ray.tnear[k] = 0.0f;
        rh.ray.tfar[k] = tfar;
        rh.ray.time[k] = 0.0f;
        rh.ray.mask[k] = 0xFFFFFFFFu;
        rh.ray.id[k] = static_cast<unsigned>(k);
        rh.ray.flags[k] = 0;
        rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
        rh.hit.primID[k] = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
    }
    intersect(valid, scene.scene(), context, &rh);
    for (int k = 0; k < n; ++k) {
        got[k] = rh.hit.geomID[k] != RTC_INVALID_GEOMETRY_ID;
        if (!got[k]) continue;
        const SurfaceHit sh = scene.Resolve(rh.hit.geomID[k], rh.hit.primID[k]);
        const Eigen::Vector3d ng(rh.hit.Ng_x[k], rh.hit.Ng_y[k], rh.hit.Ng_z[k]);
        const double nn = ng.norm();
        const double ci = nn > 0.0 ? std::abs(ng.dot(dirs[k])) / nn : 1.0;
        out[k] = {rh.ray.tfar[k], 1.0, sh.albedo, ci, sh.label};
    }
}

}  // namespace

struct LidarSimulator::SequencePose {
    Eigen::Matrix3d R;  ///< R_world_lidar
    Eigen::Vector3d p;  ///< lidar origin, world
    Eigen::Vector3d v;  ///< velocity of the lidar origin, world
    Eigen::Vector3d w;  ///< angular velocity, world
    /// World direction of a sensor-frame vector at dt after the sequence start (first order in
    /// dt: within 55 µs the second-order term is below 1e-9 rad).
    Eigen::Vector3d Rotate(const Eigen::Vector3d& x, double dt) const {
        const Eigen::Vector3d Rx = R * x;
        return Rx + dt * w.cross(Rx);
    }
    Eigen::Vector3d Origin(const Eigen::Vector3d& o_s, double dt) const {
        return p + dt * v + Rotate(o_s, dt);
    }
};

LidarSimulator::LidarSimulator(const WorldScene& scene, const LidarConfig& lidar,
                               const FaultConfig& faults, std::uint64_t seed)
    : scene_(scene), lidar_(lidar), faults_(faults), seed_(seed), footprint_(BeamFootprint(lidar)) {
    const int n = lidar_.lasers();
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
        return lidar_.elevation_deg[a] < lidar_.elevation_deg[b];
    });
    lasers_.resize(n);
    const double omega = 2.0 * M_PI * lidar_.rotation_hz;
    for (int l = 0; l < n; ++l) {
        Laser& L = lasers_[l];
        const double el = lidar_.elevation_deg[l] * M_PI / 180.0;
        L.cos_el = std::cos(el);
        L.sin_el = std::sin(el);
        L.offset_z = 1e-3 * lidar_.vertical_offset_mm[l];
        L.daz = omega * l * lidar_.laser_period_s();
        L.cos_daz = std::cos(L.daz);
        L.sin_daz = std::sin(L.daz);
    }
    for (int rank = 0; rank < n; ++rank)
        lasers_[order[rank]].ring = static_cast<std::uint16_t>(rank);
}

LidarSimulator::SequencePose LidarSimulator::PoseAt(const Trajectory& trajectory, double t) const {
    const BodyState s = trajectory.At(t);
    const Eigen::Matrix3d R_wb = s.T_world_body.linear();
    SequencePose P;
    const Eigen::Isometry3d T = s.T_world_body * lidar_.T_body_lidar;
    P.R = T.linear();
    P.p = T.translation();
    P.w = R_wb * s.angular_velocity_body;
    P.v = s.velocity_world + P.w.cross(R_wb * lidar_.T_body_lidar.translation());
    return P;
}

void LidarSimulator::SequenceRange(int frame, std::int64_t* first, std::int64_t* end) const {
    // Sequences fire at j·Δ in absolute time; scan k holds those in [k·T, (k+1)·T).
    const double dt = lidar_.sequence_period_s();
    const double T = lidar_.scan_period_s();
    *first = static_cast<std::int64_t>(std::ceil(frame * T / dt - 1e-9));
    *end = static_cast<std::int64_t>(std::ceil((frame + 1) * T / dt - 1e-9));
}

Scan LidarSimulator::Simulate(const Trajectory& trajectory, int frame) const {
    Scan scan;
    scan.frame = frame;
    scan.t_start = ScanStart(frame);
    if (faults_.frame_loss_rate > 0.0 && random::Stream(random::Key(seed_, kFrameLossStream, frame))
                                             .Bernoulli(faults_.frame_loss_rate)) {
        scan.lost = true;
        return scan;
    }
    std::int64_t j0 = 0, j1 = 0;
    SequenceRange(frame, &j0, &j1);
    const int n_seq = static_cast<int>(j1 - j0);
    const int n_chunks = (n_seq + kSequencesPerChunk - 1) / kSequencesPerChunk;
    std::vector<std::vector<ScanPoint>> parts(n_chunks);
    const double seq_dt = lidar_.sequence_period_s();
    const double laser_dt = lidar_.laser_period_s();
    const float tfar = static_cast<float>(lidar_.max_range_m);
    const int n_lasers = lidar_.lasers();
    const std::size_t n_sub = footprint_.size();

    // Each chunk of sequences fills its own point list; lists are joined in chunk order.
    tbb::parallel_for(tbb::blocked_range<int>(0, n_chunks), [&](const tbb::blocked_range<int>& r) {
        RTCIntersectContext context;
        rtcInitIntersectContext(&context);
        if (n_sub > 1) context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
        std::vector<SubHit> hits;
        hits.reserve(16);
        for (int chunk = r.begin(); chunk != r.end(); ++chunk) {
            std::vector<ScanPoint>& out = parts[chunk];
            const std::int64_t jb = j0 + static_cast<std::int64_t>(chunk) * kSequencesPerChunk;
            const std::int64_t je = std::min<std::int64_t>(j1, jb + kSequencesPerChunk);
            for (std::int64_t j = jb; j < je; ++j) {
                const double t_seq = j * seq_dt;
                const SequencePose P = PoseAt(trajectory, t_seq);
                const double az = 2.0 * M_PI * std::fmod(lidar_.rotation_hz * t_seq, 1.0);
                const double ca = std::cos(az), sa = std::sin(az);
                if (n_sub == 1 && n_lasers <= 16) {
                    SingleRaySequence(P, ca, sa, j - j0, frame, t_seq - scan.t_start, &context,
                                      hits, out);
                    continue;
                }
                for (int l = 0; l < n_lasers; ++l) {
                    const Laser& L = lasers_[l];
                    const double dt = l * laser_dt;
                    const std::uint64_t ray = static_cast<std::uint64_t>(j - j0) * n_lasers + l;
                    // Azimuth grows clockwise seen from above (x forward, y left).
                    const double c = ca * L.cos_daz - sa * L.sin_daz;
                    const double s = sa * L.cos_daz + ca * L.sin_daz;
                    const Eigen::Vector3d d_s(L.cos_el * c, -L.cos_el * s, L.sin_el);
                    const Eigen::Vector3d o_s(0.0, 0.0, L.offset_z);
                    const Eigen::Vector3d o_w = P.Origin(o_s, dt);
                    const Eigen::Vector3d d_w = P.Rotate(d_s, dt);
                    hits.clear();
                    if (n_sub == 1) {
                        RTCRayHit rh;
                        InitRay(rh, o_w, d_w, tfar);
                        rtcIntersect1(scene_.scene(), &context, &rh);
                        if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID) {
                            const SurfaceHit sh = scene_.Resolve(rh.hit.geomID, rh.hit.primID);
                            const Eigen::Vector3d ng(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z);
                            const double nn = ng.norm();
                            const double ci = nn > 0.0 ? std::abs(ng.dot(d_w)) / nn : 1.0;
                            hits.push_back({rh.ray.tfar, 1.0, sh.albedo, ci, sh.label});
                        }
                    } else {
                        const Eigen::Vector3d e_az = P.Rotate(Eigen::Vector3d(-s, -c, 0.0), dt);
                        const Eigen::Vector3d e_el =
                            P.Rotate(Eigen::Vector3d(-L.sin_el * c, L.sin_el * s, L.cos_el), dt);
                        Eigen::Vector3d dirs[16];
                        for (std::size_t k = 0; k < n_sub; ++k) {
                            const SubRay& sub = footprint_[k];
                            dirs[k] = (d_w + sub.h_rad * e_az + sub.v_rad * e_el).normalized();
                        }
                        // One coherent packet per footprint (Embree's 8- or 16-wide kernels).
                        Eigen::Vector3d orgs[16];
                        SubHit res[16];
                        bool got[16];
                        std::fill(orgs, orgs + n_sub, o_w);
                        const int n = static_cast<int>(n_sub);
                        if (n_sub <= 8) {
                            CastPacket<8>(scene_, &context, orgs, dirs, n, tfar, res, got,
                                          rtcIntersect8);
                        } else {
                            CastPacket<16>(scene_, &context, orgs, dirs, n, tfar, res, got,
                                           rtcIntersect16);
                        }
                        for (int k = 0; k < n; ++k) {
                            if (!got[k]) continue;
                            res[k].weight = footprint_[k].weight;
                            hits.push_back(res[k]);
                        }
                    }
                    EmitPoints(hits, d_s, o_s, L, frame, ray,
                               static_cast<float>(t_seq + dt - scan.t_start), out);
                }
            }
        }
    });
    std::size_t total = 0;
    for (const auto& p : parts) total += p.size();
    scan.points.reserve(total);
    for (const auto& p : parts) scan.points.insert(scan.points.end(), p.begin(), p.end());
    scan.stats.firings = static_cast<std::int64_t>(n_seq) * n_lasers;
    scan.stats.rays = scan.stats.firings * static_cast<std::int64_t>(n_sub);
    scan.stats.points = static_cast<std::int64_t>(scan.points.size());
    return scan;
}

void LidarSimulator::SingleRaySequence(const SequencePose& P, double ca, double sa,
                                       std::int64_t sequence, int frame, double t_offset,
                                       RTCIntersectContext* context, std::vector<SubHit>& hits,
                                       std::vector<ScanPoint>& out) const {
    // The 16 firings of one sequence as one packet: same origin up to the vertical offsets.
    const int n = lidar_.lasers();
    Eigen::Vector3d d_s[16], o_s[16], orgs[16], dirs[16];
    for (int l = 0; l < n; ++l) {
        const Laser& L = lasers_[l];
        const double dt = l * lidar_.laser_period_s();
        const double c = ca * L.cos_daz - sa * L.sin_daz;
        const double s = sa * L.cos_daz + ca * L.sin_daz;
        d_s[l] = Eigen::Vector3d(L.cos_el * c, -L.cos_el * s, L.sin_el);
        o_s[l] = Eigen::Vector3d(0.0, 0.0, L.offset_z);
        orgs[l] = P.Origin(o_s[l], dt);
        dirs[l] = P.Rotate(d_s[l], dt);
    }
    SubHit res[16];
    bool got[16];
    CastPacket<16>(scene_, context, orgs, dirs, n, static_cast<float>(lidar_.max_range_m), res, got,
                   rtcIntersect16);
    for (int l = 0; l < n; ++l) {
        hits.clear();
        if (got[l]) hits.push_back(res[l]);  // no hit still passes: outliers may appear
        const std::uint64_t ray = static_cast<std::uint64_t>(sequence) * n + l;
        EmitPoints(hits, d_s[l], o_s[l], lasers_[l], frame, ray,
                   static_cast<float>(t_offset + l * lidar_.laser_period_s()), out);
    }
}

void LidarSimulator::EmitPoints(std::vector<SubHit>& hits, const Eigen::Vector3d& d_s,
                                const Eigen::Vector3d& o_s, const Laser& laser, int frame,
                                std::uint64_t ray, float time, std::vector<ScanPoint>& out) const {
    Return returns[2];
    const int n = FormReturns(hits, lidar_, returns);
    auto push = [&](double range, double intensity, worlds::Label label) {
        const Eigen::Vector3d p = o_s + range * d_s;
        out.push_back({static_cast<float>(p.x()), static_cast<float>(p.y()),
                       static_cast<float>(p.z()), static_cast<float>(intensity), laser.ring, time,
                       static_cast<std::uint16_t>(label)});
    };
    for (int i = 0; i < n; ++i) {
        // Draw order is fixed (noise, dropout, drop-off) so one fault does not shift another.
        random::Stream rng(random::Key(seed_, frame, ray, i));
        const double noise = rng.Normal();
        const double u_drop = rng.Uniform();
        const double u_intensity = rng.Uniform();
        double range = returns[i].range_m + lidar_.range_noise_sigma_m * noise;
        if (lidar_.range_quantum_m > 0.0) {
            range = std::round(range / lidar_.range_quantum_m) * lidar_.range_quantum_m;
        }
        if (range < lidar_.min_range_m || range > lidar_.max_range_m) continue;
        if (u_drop < faults_.dropout_rate) continue;
        const double intensity =
            std::round(std::clamp(100.0 * returns[i].reflectivity, 0.0, 100.0));
        if (faults_.intensity_drop_limit > 0.0) {
            const double level = intensity / 100.0 * std::exp(-faults_.attenuation_per_m * range);
            if (level < faults_.intensity_drop_limit &&
                u_intensity <
                    faults_.zero_intensity_drop * (1.0 - level / faults_.intensity_drop_limit)) {
                continue;
            }
        }
        push(range, intensity, returns[i].label);
    }
    if (faults_.outlier_rate > 0.0) {
        random::Stream rng(random::Key(seed_, frame, ray, kOutlierSlot));
        if (rng.Bernoulli(faults_.outlier_rate)) {
            const double hi = std::min(faults_.outlier_max_range_m, lidar_.max_range_m);
            const double range = rng.Uniform(lidar_.min_range_m, std::max(hi, lidar_.min_range_m));
            push(range, std::round(rng.Uniform(0.0, 10.0)), worlds::Label::kOutlier);
        }
    }
}

std::vector<WorldRay> LidarSimulator::CollectRays(const Trajectory& trajectory, int frame) const {
    std::int64_t j0 = 0, j1 = 0;
    SequenceRange(frame, &j0, &j1);
    const int n_lasers = lidar_.lasers();
    std::vector<WorldRay> rays;
    rays.reserve(static_cast<std::size_t>(j1 - j0) * n_lasers);
    for (std::int64_t j = j0; j < j1; ++j) {
        const double t_seq = j * lidar_.sequence_period_s();
        const SequencePose P = PoseAt(trajectory, t_seq);
        const double az = 2.0 * M_PI * std::fmod(lidar_.rotation_hz * t_seq, 1.0);
        const double ca = std::cos(az), sa = std::sin(az);
        for (int l = 0; l < n_lasers; ++l) {
            const Laser& L = lasers_[l];
            const double dt = l * lidar_.laser_period_s();
            const double c = ca * L.cos_daz - sa * L.sin_daz;
            const double s = sa * L.cos_daz + ca * L.sin_daz;
            const Eigen::Vector3d o = P.Origin(Eigen::Vector3d(0.0, 0.0, L.offset_z), dt);
            const Eigen::Vector3d d =
                P.Rotate(Eigen::Vector3d(L.cos_el * c, -L.cos_el * s, L.sin_el), dt);
            WorldRay w;
            for (int k = 0; k < 3; ++k) {
                w.org[k] = static_cast<float>(o[k]);
                w.dir[k] = static_cast<float>(d[k]);
            }
            w.tfar = static_cast<float>(lidar_.max_range_m);
            rays.push_back(w);
        }
    }
    return rays;
}

}  // namespace spanbench::sim
