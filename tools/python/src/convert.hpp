// Conversions between the project's types and numpy arrays, and the checks every binding makes
// on its arguments (a bad one is a ValueError naming the argument).
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "spanbench/localizer/types.hpp"
#include "spanbench/sim/flight_record.hpp"
#include "spanbench/sim/tum.hpp"

namespace spanbench::python {

namespace py = pybind11;

/// A bad argument: raised in Python as ValueError("key: what").
[[noreturn]] void Fail(const std::string& key, const std::string& what);
inline void Require(bool ok, const std::string& key, const std::string& what) {
    if (!ok) Fail(key, what);
}

/// An output folder `out` (argument `key`) may be written: absent or empty, or replaced when
/// `force` (then only an earlier output of the same kind: io::StagedDir checks its marker).
void ClaimOut(const std::string& out, bool force, const std::string& key = "out");

/// A 4x4 homogeneous matrix and back (rigid: the rotation block is checked).
py::array_t<double> PoseArray(const Eigen::Isometry3d& T);
Eigen::Isometry3d ArrayPose(const py::handle& array, const std::string& key);

/// Trajectories as N x 8 arrays of TUM rows (t tx ty tz qx qy qz qw). Rows are the numbers a
/// TUM file of these poses holds, and read back as a TUM line is (io::ParseTumLine), so a
/// trajectory passed through Python scores exactly as its file does.
py::array_t<double> TrajectoryArray(const std::vector<io::StampedPose>& poses);
std::vector<io::StampedPose> ArrayTrajectory(const py::handle& array, const std::string& key);

/// IMU samples as N x 7 arrays (t gx gy gz ax ay az: s, rad/s, m/s^2, IMU frame), as imu.csv.
py::array_t<double> ImuArray(const std::vector<localizer::ImuSample>& samples);
py::array_t<double> ImuRecordArray(const std::vector<sim::ImuRecord>& samples);
std::vector<localizer::ImuSample> ArrayImu(const py::handle& array, const std::string& key);

/// A scan as a structured array (x y z intensity ring time label, the PCD's fields).
py::array ScanArray(const std::vector<sim::ScanPoint>& points);
/// The same without the labels: what a localizer is given.
py::array LidarArray(const localizer::LidarFrame& frame);
/// A frame from any array with fields x, y, z (float32 values are kept exactly) and optionally
/// intensity, ring and time; or from an N x 3 float array (the other fields zero).
localizer::LidarFrame ArrayLidarFrame(const py::handle& scan, double t_start,
                                      const std::string& key);

/// Registers the numpy dtypes of the scans (call once, when the module loads).
void RegisterDtypes();

}  // namespace spanbench::python
