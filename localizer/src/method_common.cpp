// Scan preparation shared by the methods.
#include "method_common.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

namespace spanbench::localizer {

std::vector<Eigen::Vector3f> PrepareScan(const LidarFrame& frame, const MotionModel& motion,
                                         const ScanConfig& config) {
    const double duration = FrameDuration(frame);
    std::vector<Eigen::Vector3f> pts =
        motion.deskew() && duration > 0.0
            ? Deskew(frame, motion.Relative(frame.t_start, frame.t_start + duration), duration)
            : Positions(frame);
    pts = VoxelDownsample(CropRange(pts, config.min_range_m, config.max_range_m), config.voxel_m);
    if (static_cast<int>(pts.size()) > config.max_points) {
        std::vector<Eigen::Vector3f> thin;
        const double stride = double(pts.size()) / config.max_points;
        for (int i = 0; i < config.max_points; ++i) thin.push_back(pts[std::size_t(i * stride)]);
        pts.swap(thin);
    }
    return pts;
}

void AddMapError(const MapErrorConfig& e, Eigen::Matrix<double, 6, 6>* covariance) {
    const double h = e.horizontal_sigma_m * e.horizontal_sigma_m;
    covariance->topLeftCorner<3, 3>() +=
        Eigen::Vector3d(h, h, e.vertical_sigma_m * e.vertical_sigma_m).asDiagonal();
}

void ReportPoseCovariance(const Eigen::Matrix<double, 6, 6>& J,
                          const Eigen::Matrix<double, 6, 6>& pose_covariance,
                          const Eigen::Matrix<double, 6, 6>& information,
                          const MapErrorConfig& map_error, FrameResult* out) {
    using Matrix6d = Eigen::Matrix<double, 6, 6>;
    out->covariance = J * pose_covariance * J.transpose();
    AddMapError(map_error, &out->covariance);
    out->has_covariance = true;
    const Matrix6d J_inv = J.inverse();
    const Matrix6d info = J_inv.transpose() * information * J_inv;
    const Eigen::SelfAdjointEigenSolver<Matrix6d> es(0.5 * (info + info.transpose()));
    out->weakest_eigenvalue = es.eigenvalues()(0);
    out->weakest_direction = es.eigenvectors().col(0);
}

}  // namespace spanbench::localizer
