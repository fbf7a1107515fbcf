// Principal axes of each reference point's neighbourhood (line / plane / neither).
#include "csm_structure.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "spatial_hash.hpp"

namespace spanbench::localizer {
namespace {

constexpr double kFlatRatio = 0.05;  // eigenvalue ratio below which an axis counts as flat

}  // namespace

std::vector<Eigen::Matrix3f> StructureProjectors(const std::vector<Eigen::Vector3f>& pts,
                                                 double radius_m) {
    std::vector<Eigen::Matrix3f> out;
    if (radius_m <= 0.0) return out;
    const SpatialHash hash(pts, radius_m);
    out.assign(pts.size(), Eigen::Matrix3f::Identity());
    for (std::size_t i = 0; i < pts.size(); ++i) {
        Eigen::Vector3d mean = Eigen::Vector3d::Zero();
        Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
        int n = 0;
        hash.ForEachNear(pts[i], radius_m, [&](int j) {
            const Eigen::Vector3d p = pts[j].cast<double>();
            mean += p, second += p * p.transpose(), ++n;
        });
        if (n < 3) continue;
        mean /= n;
        const Eigen::Matrix3d cov = second / n - mean * mean.transpose();
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);  // ascending
        const Eigen::Vector3d ev = es.eigenvalues().cwiseMax(0.0);
        if (ev[1] < kFlatRatio * ev[2]) {
            const Eigen::Vector3d u = es.eigenvectors().col(2);
            out[i] = (Eigen::Matrix3d::Identity() - u * u.transpose()).cast<float>();
        } else if (ev[0] < kFlatRatio * ev[1]) {
            const Eigen::Vector3d nrm = es.eigenvectors().col(0);
            out[i] = (nrm * nrm.transpose()).cast<float>();
        }
    }
    return out;
}

std::vector<Eigen::Vector3f> DrawAlongLines(const std::vector<Eigen::Vector3f>& pts,
                                            const std::vector<Eigen::Matrix3f>& projectors,
                                            float half_length_m, float step_m) {
    std::vector<Eigen::Vector3f> drawn = pts;
    for (std::size_t i = 0; i < projectors.size(); ++i) {
        const Eigen::Matrix3f& P = projectors[i];
        if (std::abs(P.trace() - 2.0f) > 1e-3f) continue;  // not I - u u^T
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3f> es(P);
        const Eigen::Vector3f u = es.eigenvectors().col(0);  // eigenvalue 0: the line direction
        for (float s = step_m; s <= half_length_m; s += step_m) {
            drawn.push_back(pts[i] + s * u);
            drawn.push_back(pts[i] - s * u);
        }
    }
    return drawn;
}

}  // namespace spanbench::localizer
