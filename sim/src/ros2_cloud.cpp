// What the MCAP reader makes of ROS 2 messages: PointCloud2 fields to ScanPoints (by name as the
// drivers write them, any numeric type), poses as their TUM text, stamps, the meta's set-up.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <initializer_list>
#include <optional>

#include "recording_text.hpp"
#include "ros2_msgs.hpp"
#include "spanbench/common/config_reader.hpp"
#include "spanbench/common/data_error.hpp"
#include "spanbench/sim/recording.hpp"

namespace spanbench::sim::ros2 {
namespace {

int TypeSize(std::uint8_t type) {
    static const int sizes[] = {0, 1, 1, 2, 2, 4, 4, 4, 8};
    return type <= 8 ? sizes[type] : 0;
}

double Value(const std::uint8_t* p, std::uint8_t type) {
    auto get = [p](auto v) {
        std::memcpy(&v, p, sizeof(v));
        return static_cast<double>(v);
    };
    switch (type) {
        case PointField::kInt8:
            return get(std::int8_t{});
        case PointField::kUint8:
            return get(std::uint8_t{});
        case PointField::kInt16:
            return get(std::int16_t{});
        case PointField::kUint16:
            return get(std::uint16_t{});
        case PointField::kInt32:
            return get(std::int32_t{});
        case PointField::kUint32:
            return get(std::uint32_t{});
        case PointField::kFloat32:
            return get(float{});
        default:
            return get(double{});
    }
}

std::string FieldList(const PointCloud2& c) {
    std::string s;
    for (const PointField& f : c.fields) s += (s.empty() ? "" : " ") + f.name;
    return s.empty() ? "none" : s;
}

// Index of the first field named one of `names` (-1 if none), checked to lie in the point.
int Find(const PointCloud2& c, std::initializer_list<const char*> names, const std::string& where) {
    for (const char* name : names) {
        for (std::size_t i = 0; i < c.fields.size(); ++i) {
            const PointField& f = c.fields[i];
            if (f.name != name) continue;
            const int size = TypeSize(f.datatype);
            if (size == 0) {
                throw io::DataError(where, 0,
                                    "field '" + f.name + "' has datatype " +
                                        std::to_string(f.datatype) +
                                        ", not a PointField number type (1-8)");
            }
            if (f.count < 1 || std::uint64_t(f.offset) + size > c.point_step) {
                throw io::DataError(where, 0,
                                    "field '" + f.name + "' (offset " + std::to_string(f.offset) +
                                        ") lies outside the " + std::to_string(c.point_step) +
                                        "-byte point");
            }
            return static_cast<int>(i);
        }
    }
    return -1;
}

}  // namespace

CloudLayout ResolveLayout(const PointCloud2& c, const std::string& where) {
    if (c.is_bigendian) throw io::DataError(where, 0, "big-endian clouds are not supported");
    CloudLayout l;
    int* xyz[] = {&l.x, &l.y, &l.z};
    const char* names[] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k) {
        *xyz[k] = Find(c, {names[k]}, where);
        if (*xyz[k] < 0) {
            throw io::DataError(
                where, 0,
                std::string("no field '") + names[k] + "' (fields: " + FieldList(c) + ")");
        }
    }
    l.intensity = Find(c, {"intensity", "i", "reflectivity"}, where);
    l.ring = Find(c, {"ring", "line", "channel"}, where);
    using T = CloudLayout::Time;
    const std::pair<const char*, T> times[] = {
        {"time", T::kSeconds}, {"t", T::kNanoseconds}, {"timestamp", T::kAbsoluteSeconds}};
    for (const auto& [name, kind] : times) {
        l.time = Find(c, {name}, where);
        if (l.time >= 0) {
            l.time_kind = kind;
            break;
        }
    }
    const std::uint64_t n = std::uint64_t(c.width) * c.height;
    const std::uint64_t need =
        n == 0 ? 0
               : std::uint64_t(c.height - 1) * c.row_step + std::uint64_t(c.width) * c.point_step;
    if (std::uint64_t(c.row_step) < std::uint64_t(c.width) * c.point_step || c.data.size() < need) {
        throw io::DataError(where, 0,
                            "data holds " + std::to_string(c.data.size()) + " bytes, the " +
                                std::to_string(c.width) + "x" + std::to_string(c.height) +
                                " cloud (point_step " + std::to_string(c.point_step) +
                                ", row_step " + std::to_string(c.row_step) + ") needs " +
                                std::to_string(need));
    }
    return l;
}

std::vector<ScanPoint> ToScanPoints(const PointCloud2& c, const CloudLayout& l, double stamp,
                                    const std::string& where) {
    auto field = [&](int i) -> const PointField* { return i < 0 ? nullptr : &c.fields[i]; };
    const PointField *fx = field(l.x), *fy = field(l.y), *fz = field(l.z);
    const PointField *fi = field(l.intensity), *fr = field(l.ring), *ft = field(l.time);
    const bool float_xyz = fx->datatype == PointField::kFloat32 &&
                           fy->datatype == PointField::kFloat32 &&
                           fz->datatype == PointField::kFloat32;
    double time_scale = 1.0;  // absolute stamps: seconds, or nanoseconds (Livox)
    std::vector<ScanPoint> out;
    if (c.width == 0 || c.height == 0) return out;
    out.reserve(std::size_t(c.width) * c.height);
    for (std::uint32_t row = 0; row < c.height; ++row) {
        for (std::uint32_t col = 0; col < c.width; ++col) {
            const std::uint8_t* p =
                c.data.data() + std::size_t(row) * c.row_step + std::size_t(col) * c.point_step;
            ScanPoint q{};
            if (float_xyz) {  // bit for bit
                std::memcpy(&q.x, p + fx->offset, 4);
                std::memcpy(&q.y, p + fy->offset, 4);
                std::memcpy(&q.z, p + fz->offset, 4);
            } else {
                q.x = static_cast<float>(Value(p + fx->offset, fx->datatype));
                q.y = static_cast<float>(Value(p + fy->offset, fy->datatype));
                q.z = static_cast<float>(Value(p + fz->offset, fz->datatype));
            }
            if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z)) continue;
            if (fi) q.intensity = static_cast<float>(Value(p + fi->offset, fi->datatype));
            if (fr) {
                const double ring = Value(p + fr->offset, fr->datatype);
                if (!(ring >= 0.0 && ring <= 65535.0)) {
                    throw io::DataError(where, 0,
                                        "point " + std::to_string(out.size()) + ": ring " +
                                            std::to_string(ring) + " is no laser's number");
                }
                q.ring = static_cast<std::uint16_t>(ring);
            }
            if (ft) {
                const double v = Value(p + ft->offset, ft->datatype);
                using T = CloudLayout::Time;
                if (l.time_kind == T::kSeconds) {
                    q.time = static_cast<float>(v);
                } else if (l.time_kind == T::kNanoseconds) {
                    q.time = static_cast<float>(v * 1e-9);
                } else {
                    if (out.empty()) {
                        time_scale = std::abs(v * 1e-9 - stamp) < std::abs(v - stamp) ? 1e-9 : 1.0;
                    }
                    q.time = static_cast<float>(v * time_scale - stamp);
                }
            }
            out.push_back(q);
        }
    }
    return out;
}

void CheckPointTimes(const std::vector<ScanPoint>& points, double scan_period_s,
                     const std::string& file, const std::string& scan) {
    const double limit = 1.5 * scan_period_s;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const double t = points[i].time;
        if (std::isfinite(t) && std::abs(t) <= limit) continue;
        char what[160];
        std::snprintf(what, sizeof(what),
                      "point %zu: time %g s is %s (|time| <= 1.5 scan periods, %g s)", i, t,
                      std::isfinite(t) ? "outside its scan" : "not a finite number", limit);
        throw io::DataError(file, 0, scan + " " + what);
    }
}

std::int64_t TimeNs(double t, const std::string& where) {
    return recording_text::ExactNs(t, 2147483648.0, "ROS 2", where);
}

double FlightTime(std::int64_t ns, std::int64_t epoch_ns) {
    return recording_text::FlightTime(ns, epoch_ns);
}

std::string FormatEpoch(std::int64_t epoch_ns) { return recording_text::FormatEpoch(epoch_ns); }

io::StampedPose PoseSample(double t, const Pose& p, const std::string& where) {
    char line[512];
    std::snprintf(line, sizeof(line), "%.9f %.9f %.9f %.9f %.12f %.12f %.12f %.12f", t,
                  p.position[0], p.position[1], p.position[2], p.orientation[0], p.orientation[1],
                  p.orientation[2], p.orientation[3]);
    std::string why;
    const std::optional<io::StampedPose> pose = io::ParseTumLine(line, &why);
    if (!pose) throw io::DataError(where, 0, "pose: " + why);
    return *pose;
}

FlightRecord MetaSetup(const std::string& text, const std::string& where, std::int64_t* epoch_ns) {
    FlightRecord setup;
    *epoch_ns = 0;
    try {
        config::Reader meta = config::Reader::FromString(text, where);
        ReadFlightSetup(meta.node(), where, setup);
        std::string epoch;
        if (meta.Optional(kEpochKey, &epoch)) {
            const std::size_t dot = epoch.find('.');
            const std::string whole = epoch.substr(0, dot);
            const std::string frac = dot == std::string::npos ? "" : epoch.substr(dot + 1);
            auto digits = [](const std::string& s) {
                return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
            };
            if (!digits(whole) || whole.size() > 10 || frac.size() > 9 ||
                (dot != std::string::npos && !digits(frac)) || std::stoll(whole) >= 2147483648LL) {
                meta.Fail(kEpochKey, "'" + epoch + "' is no epoch (decimal s in [0, 2^31))");
            }
            *epoch_ns = std::stoll(whole) * kNsPerS +
                        (frac.empty() ? 0 : std::stoll(frac + std::string(9 - frac.size(), '0')));
        }
    } catch (const YAML::Exception& e) {
        throw io::DataError(where, 0, e.what());
    }
    return setup;
}

}  // namespace spanbench::sim::ros2
