// Wire clustering: Euclidean fragments of candidate points, then fragments merged into one
// group per conductor and span when they lie on the same vertical-plane curve (Sec. III-B's
// frame) with no tower between them.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "map_builder_steps.hpp"
#include "spatial_hash.hpp"

namespace spanbench::localizer {
namespace {

// Least-squares sums for z = c0 + c1 u + c2 u^2 in a group's fixed frame (yaw, u = (y' - y_c)
// / 100 m): fits of a group joined with a fragment cost O(fragment) (Eq. (6)-(7) in sums).
struct Sums {
    double s[5] = {0, 0, 0, 0, 0}, t[3] = {0, 0, 0}, zz = 0.0, lateral = 0.0;
    void Add(double u, double z, double x) {
        double p = 1.0;
        for (int k = 0; k < 5; ++k) {
            s[k] += p;
            if (k < 3) t[k] += p * z;
            p *= u;
        }
        zz += z * z;
        lateral += x;
    }
    void Add(const Sums& o) {
        for (int k = 0; k < 5; ++k) s[k] += o.s[k];
        for (int k = 0; k < 3; ++k) t[k] += o.t[k];
        zz += o.zz;
        lateral += o.lateral;
    }
    // RMS residual of the best quadratic.
    double Rms() const {
        Eigen::Matrix3d A;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) A(i, j) = s[i + j];
        const Eigen::Vector3d b(t[0], t[1], t[2]);
        const Eigen::Vector3d c = A.ldlt().solve(b);
        const double sse = zz - 2.0 * c.dot(b) + c.dot(A * c);
        return std::sqrt(std::max(0.0, sse) / s[0]);
    }
};

struct Group {
    std::vector<int> idx;
    double yaw = 0.0, y_c = 0.0, y_min = 0.0, y_max = 0.0;
    double frame_extent = 0.0;  // y' extent when yaw and y_c were last estimated
    bool has_yaw = false;
    Sums sums;
};

struct Frame {  // a fragment seen from one group's frame
    Sums sums;
    double y_min = 1e300, y_max = -1e300;
};

Frame InFrame(const std::vector<Eigen::Vector3f>& pts, const std::vector<int>& idx, double yaw,
              double y_c) {
    Frame f;
    for (int i : idx) {
        const Eigen::Vector2d r = RotateToWirePlane(yaw, pts[i].head<2>().cast<double>());
        f.sums.Add((r.y() - y_c) / 100.0, pts[i].z(), r.x());
        f.y_min = std::min(f.y_min, r.y());
        f.y_max = std::max(f.y_max, r.y());
    }
    return f;
}

// A new group from its first (largest) fragment: yaw from the horizontal principal direction.
Group StartGroup(const std::vector<Eigen::Vector3f>& pts, std::vector<int> idx) {
    Group g;
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (int i : idx) mean += pts[i].head<2>().cast<double>();
    mean /= double(idx.size());
    Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
    for (int i : idx) {
        const Eigen::Vector2d d = pts[i].head<2>().cast<double>() - mean;
        cov += d * d.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
    const Eigen::Vector2d axis = eig.eigenvectors().col(1);
    g.has_yaw = 4.0 * std::sqrt(std::max(0.0, eig.eigenvalues()[1] / idx.size())) >= 3.0;
    if (g.has_yaw) g.yaw = std::atan2(axis.x(), axis.y());
    g.y_c = RotateToWirePlane(g.yaw, mean).y();
    const Frame f = InFrame(pts, idx, g.yaw, g.y_c);
    g.sums = f.sums;
    g.y_min = f.y_min;
    g.y_max = f.y_max;
    g.frame_extent = f.y_max - f.y_min;
    g.idx = std::move(idx);
    return g;
}

std::vector<std::vector<int>> Fragments(const std::vector<Eigen::Vector3f>& points,
                                        const std::vector<std::uint8_t>& candidate, double r) {
    std::vector<int> ids;
    std::vector<Eigen::Vector3f> pts;
    for (std::size_t i = 0; i < points.size(); ++i) {
        if (candidate[i]) ids.push_back(int(i)), pts.push_back(points[i]);
    }
    const SpatialHash hash(pts, r);
    std::vector<bool> seen(pts.size(), false);
    std::vector<std::vector<int>> out;
    for (std::size_t s = 0; s < pts.size(); ++s) {
        if (seen[s]) continue;
        std::vector<int> frag, stack{int(s)};
        seen[s] = true;
        while (!stack.empty()) {
            const int k = stack.back();
            stack.pop_back();
            frag.push_back(ids[k]);
            hash.ForEachNear(pts[k], r, [&](int j) {
                if (!seen[j]) seen[j] = true, stack.push_back(j);
            });
        }
        out.push_back(std::move(frag));
    }
    return out;
}

double AngleDiff(double a, double b) {  // yaw of a line: modulo pi
    const double d = std::fmod(std::abs(a - b), M_PI);
    return std::min(d, M_PI - d);
}

// One pass: each fragment, largest first, joins the group it fits best or starts one.
std::vector<std::vector<int>> MergePass(const std::vector<Eigen::Vector3f>& points,
                                        std::vector<std::vector<int>> frags, const TowerMask& mask,
                                        const MapBuildConfig& c) {
    std::stable_sort(frags.begin(), frags.end(),
                     [](const auto& a, const auto& b) { return a.size() > b.size(); });
    std::vector<Group> groups;
    for (auto& frag : frags) {
        const Group own = StartGroup(points, frag);
        int best = -1;
        double best_rms = 1e300;
        Frame best_frame;
        for (int gi = 0; gi < int(groups.size()); ++gi) {
            const Group& g = groups[gi];
            if (own.has_yaw && g.has_yaw && AngleDiff(own.yaw, g.yaw) > 3.0 * M_PI / 180.0)
                continue;
            const Frame f = InFrame(points, frag, g.yaw, g.y_c);
            const double lat =
                std::abs(f.sums.lateral / f.sums.s[0] - g.sums.lateral / g.sums.s[0]);
            const double gap = std::max({0.0, f.y_min - g.y_max, g.y_min - f.y_max});
            if (lat > c.merge_lateral_m || gap > c.merge_gap_m) continue;
            Sums joint = g.sums;
            joint.Add(f.sums);
            const double rms = joint.Rms();  // one curve through both?
            if (rms > c.merge_height_m || rms >= best_rms) continue;
            if (gap > 0.0) {  // no tower between the group's nearest end and the fragment
                const bool after = f.y_min > g.y_max;
                const double lateral = g.sums.lateral / g.sums.s[0];
                const Eigen::Vector2d a =
                    RotateFromWirePlane(g.yaw, {lateral, after ? g.y_max : g.y_min});
                const Eigen::Vector2d b =
                    RotateFromWirePlane(g.yaw, {lateral, after ? f.y_min : f.y_max});
                if (mask.Crosses(a.cast<float>(), b.cast<float>(), 0.0f)) continue;
            }
            best = gi;
            best_rms = rms;
            best_frame = f;
        }
        if (best < 0) {
            groups.push_back(own);
            continue;
        }
        Group& g = groups[best];
        g.idx.insert(g.idx.end(), frag.begin(), frag.end());
        g.sums.Add(best_frame.sums);
        g.y_min = std::min(g.y_min, best_frame.y_min);
        g.y_max = std::max(g.y_max, best_frame.y_max);
        // Re-estimate the frame from all points once the group has grown by half.
        if (g.y_max - g.y_min > 1.5 * g.frame_extent + 1.0)
            g = StartGroup(points, std::move(g.idx));
    }
    std::vector<std::vector<int>> out;
    for (auto& g : groups) out.push_back(std::move(g.idx));
    return out;
}

}  // namespace

std::vector<std::vector<int>> ClusterWires(const std::vector<Eigen::Vector3f>& points,
                                           const std::vector<std::uint8_t>& candidate,
                                           const TowerMask& mask, const MapBuildConfig& c) {
    // Later passes merge groups that grew side by side from small fragments of one wire.
    std::vector<std::vector<int>> groups = Fragments(points, candidate, c.cluster_radius_m);
    for (int pass = 0; pass < 4; ++pass) {
        const std::size_t before = groups.size();
        groups = MergePass(points, std::move(groups), mask, c);
        if (groups.size() == before) break;
    }
    return groups;
}

}  // namespace spanbench::localizer
