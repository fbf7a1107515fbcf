// PointCloud2 fields to ScanPoints: by name as the drivers write them, any numeric type.
#include "rosbag_cloud.hpp"

#include <sensor_msgs/PointField.h>

#include <cmath>
#include <cstring>
#include <initializer_list>

#include "spanbench/common/data_error.hpp"

namespace spanbench::sim::rosbag_io {
namespace {

using sensor_msgs::PointField;

int TypeSize(std::uint8_t type) {
    switch (type) {
        case PointField::INT8:
        case PointField::UINT8:
            return 1;
        case PointField::INT16:
        case PointField::UINT16:
            return 2;
        case PointField::INT32:
        case PointField::UINT32:
        case PointField::FLOAT32:
            return 4;
        case PointField::FLOAT64:
            return 8;
        default:
            return 0;
    }
}

// One value of `type` at p (little-endian, as the cloud was checked to be).
double Value(const std::uint8_t* p, std::uint8_t type) {
    switch (type) {
        case PointField::INT8:
            return static_cast<std::int8_t>(*p);
        case PointField::UINT8:
            return *p;
        case PointField::INT16: {
            std::int16_t v;
            std::memcpy(&v, p, 2);
            return v;
        }
        case PointField::UINT16: {
            std::uint16_t v;
            std::memcpy(&v, p, 2);
            return v;
        }
        case PointField::INT32: {
            std::int32_t v;
            std::memcpy(&v, p, 4);
            return v;
        }
        case PointField::UINT32: {
            std::uint32_t v;
            std::memcpy(&v, p, 4);
            return v;
        }
        case PointField::FLOAT32: {
            float v;
            std::memcpy(&v, p, 4);
            return v;
        }
        default: {
            double v;
            std::memcpy(&v, p, 8);
            return v;
        }
    }
}

std::string FieldList(const sensor_msgs::PointCloud2& c) {
    std::string s;
    for (const PointField& f : c.fields) s += (s.empty() ? "" : " ") + f.name;
    return s.empty() ? "none" : s;
}

// Index of the first field named one of `names` (-1 if none), checked to lie in the point.
int Find(const sensor_msgs::PointCloud2& c, std::initializer_list<const char*> names,
         const std::string& where) {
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

CloudLayout ResolveLayout(const sensor_msgs::PointCloud2& c, const std::string& where) {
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

std::vector<ScanPoint> ToScanPoints(const sensor_msgs::PointCloud2& c, const CloudLayout& l,
                                    double stamp, const std::string& where) {
    auto field = [&](int i) -> const PointField* { return i < 0 ? nullptr : &c.fields[i]; };
    const PointField *fx = field(l.x), *fy = field(l.y), *fz = field(l.z);
    const PointField *fi = field(l.intensity), *fr = field(l.ring), *ft = field(l.time);
    const bool float_xyz = fx->datatype == PointField::FLOAT32 &&
                           fy->datatype == PointField::FLOAT32 &&
                           fz->datatype == PointField::FLOAT32;
    double time_scale = 1.0;  // absolute stamps: seconds, or nanoseconds (Livox)
    std::vector<ScanPoint> out;
    // An empty cloud: no rows to walk (4·10⁹ rows of width 0 took seconds).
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
            if (fr) {  // a float64 or int32 ring beyond 16 bits: no conversion defines it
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

}  // namespace spanbench::sim::rosbag_io
