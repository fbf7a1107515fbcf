#include "convert.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace spanbench::python {
namespace {

// The scan a localizer is given: the PCD's fields without the label.
struct LidarRow {
    float x, y, z, intensity;
    std::uint16_t ring;
    float time;
};

using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

// `array` as a C-contiguous float64 array of `cols` columns (any rows), else a ValueError.
DoubleArray Rows(const py::handle& array, std::size_t cols, const std::string& key,
                 const std::string& what) {
    DoubleArray a;
    try {
        a = py::cast<DoubleArray>(array);
    } catch (const py::cast_error&) {
        Fail(key, "expected " + what);
    }
    if (a.ndim() == 1 && a.shape(0) == 0)
        return DoubleArray(std::vector<py::ssize_t>{0, static_cast<py::ssize_t>(cols)});
    Require(a.ndim() == 2 && static_cast<std::size_t>(a.shape(1)) == cols, key, "expected " + what);
    return a;
}

}  // namespace

void Fail(const std::string& key, const std::string& what) {
    throw py::value_error(key + ": " + what);
}

void ClaimOut(const std::string& out, bool force, const std::string& key) {
    namespace fs = std::filesystem;
    std::error_code ec;
    Require(!out.empty(), key, "an empty path");
    if (force || !fs::exists(out, ec)) return;
    Require(fs::is_directory(out, ec) && fs::is_empty(out, ec), key,
            out + " exists; pass force=True to replace it");
}

void RegisterDtypes() {
    PYBIND11_NUMPY_DTYPE(sim::ScanPoint, x, y, z, intensity, ring, time, label);
    PYBIND11_NUMPY_DTYPE(LidarRow, x, y, z, intensity, ring, time);
}

py::array_t<double> PoseArray(const Eigen::Isometry3d& T) {
    py::array_t<double> out({4, 4});
    auto m = out.mutable_unchecked<2>();
    for (int r = 0; r < 4; ++r) {
        for (int c = 0; c < 4; ++c) m(r, c) = T.matrix()(r, c);
    }
    return out;
}

Eigen::Isometry3d ArrayPose(const py::handle& array, const std::string& key) {
    const DoubleArray a = Rows(array, 4, key, "a 4x4 pose matrix");
    Require(a.shape(0) == 4, key, "expected a 4x4 pose matrix");
    const auto m = a.unchecked<2>();
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    for (int r = 0; r < 4; ++r) {
        for (int c = 0; c < 4; ++c) {
            Require(std::isfinite(m(r, c)), key, "not finite");
            if (r < 3) T.matrix()(r, c) = m(r, c);
        }
    }
    Require(m(3, 0) == 0 && m(3, 1) == 0 && m(3, 2) == 0 && m(3, 3) == 1, key,
            "the last row of a pose must be 0 0 0 1");
    const Eigen::Matrix3d R = T.linear();
    Require((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-6 && R.determinant() > 0,
            key, "the rotation block is not a rotation");
    return T;
}

py::array_t<double> TrajectoryArray(const std::vector<io::StampedPose>& poses) {
    py::array_t<double> out({poses.size(), std::size_t(8)});
    auto m = out.mutable_unchecked<2>();
    for (std::size_t i = 0; i < poses.size(); ++i) {
        // The numbers of the TUM line, as a reader of the file parses them.
        const std::string line = io::FormatTumLine(poses[i]);
        const char* s = line.c_str();
        for (int c = 0; c < 8; ++c) {
            char* end = nullptr;
            m(i, c) = std::strtod(s, &end);
            s = end;
        }
    }
    return out;
}

std::vector<io::StampedPose> ArrayTrajectory(const py::handle& array, const std::string& key) {
    const DoubleArray a =
        Rows(array, 8, key, "an N x 8 array of TUM rows (t tx ty tz qx qy qz qw)");
    const auto m = a.unchecked<2>();
    std::vector<io::StampedPose> out;
    for (py::ssize_t i = 0; i < a.shape(0); ++i) {
        // Printed exactly (17 digits) and parsed as a TUM line: the file's semantics and checks.
        std::string line;
        char buf[40];
        for (int c = 0; c < 8; ++c) {
            std::snprintf(buf, sizeof(buf), "%s%.17g", c ? " " : "", m(i, c));
            line += buf;
        }
        std::string why;
        const std::optional<io::StampedPose> p = io::ParseTumLine(line, &why);
        Require(p.has_value(), key, "row " + std::to_string(i) + ": " + why);
        Require(out.empty() || p->t > out.back().t, key,
                "row " + std::to_string(i) + ": time stamps must increase");
        out.push_back(*p);
    }
    Require(!out.empty(), key, "no poses");
    return out;
}

py::array_t<double> ImuArray(const std::vector<localizer::ImuSample>& samples) {
    py::array_t<double> out({samples.size(), std::size_t(7)});
    auto m = out.mutable_unchecked<2>();
    for (std::size_t i = 0; i < samples.size(); ++i) {
        m(i, 0) = samples[i].t;
        for (int a = 0; a < 3; ++a) {
            m(i, 1 + a) = samples[i].gyro[a];
            m(i, 4 + a) = samples[i].accel[a];
        }
    }
    return out;
}

py::array_t<double> ImuRecordArray(const std::vector<sim::ImuRecord>& samples) {
    std::vector<localizer::ImuSample> s;
    s.reserve(samples.size());
    for (const sim::ImuRecord& r : samples) s.push_back({r.t, r.gyro, r.accel});
    return ImuArray(s);
}

std::vector<localizer::ImuSample> ArrayImu(const py::handle& array, const std::string& key) {
    std::vector<localizer::ImuSample> out;
    if (array.is_none()) return out;
    const DoubleArray a = Rows(array, 7, key, "an N x 7 array (t gx gy gz ax ay az)");
    const auto m = a.unchecked<2>();
    for (py::ssize_t i = 0; i < a.shape(0); ++i) {
        localizer::ImuSample s;
        s.t = m(i, 0);
        for (int c = 0; c < 3; ++c) {
            s.gyro[c] = m(i, 1 + c);
            s.accel[c] = m(i, 4 + c);
        }
        for (int c = 0; c < 7; ++c) Require(std::isfinite(m(i, c)), key, "not finite");
        Require(out.empty() || s.t >= out.back().t, key, "time stamps must not decrease");
        out.push_back(s);
    }
    return out;
}

py::array ScanArray(const std::vector<sim::ScanPoint>& points) {
    py::array_t<sim::ScanPoint> out(static_cast<py::ssize_t>(points.size()));
    if (!points.empty()) {
        std::memcpy(out.mutable_data(), points.data(), points.size() * sizeof(sim::ScanPoint));
    }
    return std::move(out);
}

py::array LidarArray(const localizer::LidarFrame& frame) {
    py::array_t<LidarRow> out(static_cast<py::ssize_t>(frame.points.size()));
    LidarRow* rows = out.mutable_data();
    for (std::size_t i = 0; i < frame.points.size(); ++i) {
        const localizer::LidarPoint& p = frame.points[i];
        rows[i] = {p.p.x(), p.p.y(), p.p.z(), p.intensity, p.ring, p.time_s};
    }
    return std::move(out);
}

localizer::LidarFrame ArrayLidarFrame(const py::handle& scan, double t_start,
                                      const std::string& key) {
    using FloatArray = py::array_t<float, py::array::c_style | py::array::forcecast>;
    localizer::LidarFrame frame;
    frame.t_start = t_start;
    Require(std::isfinite(t_start), "t_start", "not finite");
    const py::array any = py::array::ensure(scan);
    Require(static_cast<bool>(any), key, "expected a numpy array");
    std::vector<float> col[5];
    std::vector<std::uint16_t> ring;
    const char* names[5] = {"x", "y", "z", "intensity", "time"};
    const py::object fields = any.dtype().attr("fields");
    if (!fields.is_none()) {  // structured: by field name
        for (int f = 0; f < 5; ++f) {
            if (!fields.contains(names[f])) {
                Require(f >= 3, key, std::string("a scan needs the field '") + names[f] + "'");
                continue;
            }
            const FloatArray a = py::cast<FloatArray>(any[py::str(names[f])]);
            col[f].assign(a.data(), a.data() + a.size());
        }
        if (fields.contains("ring")) {
            const auto r =
                py::cast<py::array_t<std::uint16_t, py::array::forcecast>>(any[py::str("ring")]);
            ring.assign(r.data(), r.data() + r.size());
        }
    } else {  // N x 3: x y z
        const FloatArray a = py::cast<FloatArray>(any);
        Require(a.ndim() == 2 && a.shape(1) == 3, key,
                "expected a structured scan array or an N x 3 array of x y z");
        for (py::ssize_t i = 0; i < a.shape(0); ++i) {
            for (int c = 0; c < 3; ++c) col[c].push_back(a.at(i, c));
        }
    }
    const std::size_t n = col[0].size();
    for (int f = 1; f < 5; ++f) {
        Require(col[f].empty() || col[f].size() == n, key, "fields of different lengths");
    }
    Require(ring.empty() || ring.size() == n, key, "fields of different lengths");
    frame.points.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        localizer::LidarPoint& p = frame.points[i];
        p.p = Eigen::Vector3f(col[0][i], col[1][i], col[2][i]);
        if (!col[3].empty()) p.intensity = col[3][i];
        if (!col[4].empty()) p.time_s = col[4][i];
        if (!ring.empty()) p.ring = ring[i];
    }
    return frame;
}

}  // namespace spanbench::python
