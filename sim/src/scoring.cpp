#include "spanbench/sim/scoring.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace spanbench::sim {
namespace {

double RotationDeg(const Eigen::Matrix3d& R_est, const Eigen::Matrix3d& R_gt) {
    return Eigen::AngleAxisd(R_est.transpose() * R_gt).angle() * 180.0 / M_PI;
}

ErrorStats Stats(const std::vector<double>& v) {
    ErrorStats s;
    s.count = static_cast<int>(v.size());
    if (v.empty()) return s;
    double sum = 0.0, sq = 0.0;
    for (double x : v) {
        sum += x;
        sq += x * x;
        s.max = std::max(s.max, x);
    }
    s.mean = sum / v.size();
    s.rmse = std::sqrt(sq / v.size());
    return s;
}

// Index of the ground-truth pose nearest in time (gt sorted by stamp), or -1.
int Match(const std::vector<io::StampedPose>& gt, double t, double max_dt) {
    auto it = std::lower_bound(gt.begin(), gt.end(), t,
                               [](const io::StampedPose& p, double x) { return p.t < x; });
    int best = -1;
    double best_dt = max_dt;
    for (auto c : {it, it == gt.begin() ? it : it - 1}) {
        if (c == gt.end()) continue;
        const double dt = std::abs(c->t - t);
        if (dt <= best_dt) {
            best_dt = dt;
            best = static_cast<int>(c - gt.begin());
        }
    }
    return best;
}

// KITTI devkit drift over segments of the given lengths, first frames every 10th pair.
void Drift(const std::vector<Eigen::Isometry3d>& gt, const std::vector<Eigen::Isometry3d>& est,
           const std::vector<double>& dist, const std::vector<double>& lengths, Score& score) {
    double t_sum = 0.0, r_sum = 0.0;
    int n = 0;
    for (std::size_t first = 0; first < gt.size(); first += 10) {
        for (double len : lengths) {
            std::size_t last = first;
            while (last < gt.size() && dist[last] < dist[first] + len) ++last;
            if (last >= gt.size()) continue;
            const Eigen::Isometry3d d_gt = gt[first].inverse() * gt[last];
            const Eigen::Isometry3d d_est = est[first].inverse() * est[last];
            const Eigen::Isometry3d e = d_est.inverse() * d_gt;
            t_sum += e.translation().norm() / len;
            r_sum += Eigen::AngleAxisd(e.rotation()).angle() / len;
            ++n;
        }
    }
    if (n == 0) return;
    score.trans_err_pct = 100.0 * t_sum / n;
    score.rot_err_deg_per_100m = 100.0 * (180.0 / M_PI) * r_sum / n;
}

// Ground-truth speed at each pose (central differences).
std::vector<double> Speeds(const std::vector<io::StampedPose>& gt) {
    std::vector<double> v(gt.size(), 0.0);
    for (std::size_t i = 0; i < gt.size() && gt.size() > 1; ++i) {
        const std::size_t a = i > 0 ? i - 1 : 0, b = std::min(i + 1, gt.size() - 1);
        const double dt = gt[b].t - gt[a].t;
        if (dt > 0) v[i] = (gt[b].T.translation() - gt[a].T.translation()).norm() / dt;
    }
    return v;
}

// "A".."Z", "AA", "AB", ... like spreadsheet columns.
std::string AreaName(int k) {
    std::string name;
    for (++k; k > 0; k = (k - 1) / 26) name.insert(name.begin(), char('A' + (k - 1) % 26));
    return name;
}

// Consecutive frames in the same zone form one area, in flight order.
void Areas(Score& score) {
    std::vector<double> t, r;
    auto close = [&](const worlds::Zone& zone) {
        if (t.empty()) return;
        score.areas.push_back(
            {AreaName(static_cast<int>(score.areas.size())), zone, Stats(t), Stats(r)});
        t.clear(), r.clear();
    };
    for (std::size_t i = 0; i < score.frames.size(); ++i) {
        const FrameError& f = score.frames[i];
        if (i > 0 && (f.zone.kind != score.frames[i - 1].zone.kind ||
                      f.zone.index != score.frames[i - 1].zone.index)) {
            close(score.frames[i - 1].zone);
        }
        t.push_back(f.trans_m), r.push_back(f.rot_deg);
    }
    if (!score.frames.empty()) close(score.frames.back().zone);
}

void Cruise(const std::vector<double>& speeds, const ScoreOptions& o, Score& score) {
    double cruise = o.cruise_speed_mps;
    if (cruise <= 0.0) {
        for (double v : speeds) cruise = std::max(cruise, v);
    }
    std::vector<double> t, r;
    for (const FrameError& f : score.frames) {
        if (std::abs(f.speed_mps - cruise) <= o.cruise_tolerance * cruise) {
            t.push_back(f.trans_m), r.push_back(f.rot_deg);
        }
    }
    score.ate_cruise = Stats(t);
    score.are_cruise = Stats(r);
}

}  // namespace

std::vector<double> DistanceTravelled(const std::vector<io::StampedPose>& poses) {
    std::vector<double> d(poses.size(), 0.0);
    for (std::size_t i = 1; i < poses.size(); ++i) {
        d[i] = d[i - 1] + (poses[i].T.translation() - poses[i - 1].T.translation()).norm();
    }
    return d;
}

Score ScoreTrajectory(const std::vector<io::StampedPose>& groundtruth,
                      const std::vector<io::StampedPose>& estimate, const worlds::World* world,
                      const ScoreOptions& options) {
    Score score;
    std::vector<double> trans[3], rot[3], along[3], lateral[3], vertical[3];  // all, tower, span
    std::vector<Eigen::Isometry3d> gt_poses, est_poses;
    std::vector<double> dist;
    const std::vector<double> travelled_to = DistanceTravelled(groundtruth);
    const std::vector<double> speeds = Speeds(groundtruth);
    for (const io::StampedPose& e : estimate) {
        const int i = Match(groundtruth, e.t, options.max_dt_s);
        if (i < 0) {
            ++score.unmatched;
            continue;
        }
        const Eigen::Isometry3d& g = groundtruth[i].T;
        const double travelled = travelled_to[i];
        FrameError f;
        f.t = e.t;
        f.distance_m = travelled;
        f.speed_mps = speeds[i];
        const Eigen::Vector3d err = e.T.translation() - g.translation();
        f.trans_m = err.norm();
        f.rot_deg = RotationDeg(e.T.rotation(), g.rotation());
        f.zone = {worlds::Zone::Kind::kSpan, 0};
        Eigen::Vector2d span_dir = Eigen::Vector2d::UnitX();
        if (world && world->towers.size() >= 2) {
            f.zone = world->ZoneAt(g.translation().head<2>());
            // In a tower zone, the span that leaves that tower (the last span for the last).
            const int s = std::min<int>(f.zone.index, static_cast<int>(world->towers.size()) - 2);
            span_dir = (world->towers[s + 1].base - world->towers[s].base).head<2>().normalized();
        }
        f.along_m = std::abs(err.head<2>().dot(span_dir));
        f.lateral_m = std::abs(err.x() * -span_dir.y() + err.y() * span_dir.x());
        f.vertical_m = std::abs(err.z());
        const int zone = f.zone.kind == worlds::Zone::Kind::kTower ? 1 : 2;
        for (int k : {0, zone}) {
            trans[k].push_back(f.trans_m);
            rot[k].push_back(f.rot_deg);
            along[k].push_back(f.along_m);
            lateral[k].push_back(f.lateral_m);
            vertical[k].push_back(f.vertical_m);
        }
        score.frames.push_back(f);
        gt_poses.push_back(g);
        est_poses.push_back(e.T);
        dist.push_back(travelled);
    }
    score.ate_all = Stats(trans[0]);
    score.ate_tower = Stats(trans[1]);
    score.ate_span = Stats(trans[2]);
    score.are_all = Stats(rot[0]);
    score.are_tower = Stats(rot[1]);
    score.are_span = Stats(rot[2]);
    for (int k = 0; k < 3; ++k) {
        score.along[k] = Stats(along[k]);
        score.lateral[k] = Stats(lateral[k]);
        score.vertical[k] = Stats(vertical[k]);
    }
    score.along_span = score.along[2];
    Drift(gt_poses, est_poses, dist, options.segment_lengths_m, score);
    Areas(score);
    Cruise(speeds, options, score);
    return score;
}

}  // namespace spanbench::sim
