// sensor_msgs/PointCloud2 into spanbench scans: the fields the common drivers name (Velodyne,
// Ouster, Hesai, Livox), checked against the message's layout. Included only by rosbag_*.cpp.
#pragma once

#include <sensor_msgs/PointCloud2.h>

#include <string>
#include <vector>

#include "spanbench/sim/flight_record.hpp"

namespace spanbench::sim::rosbag_io {

/// The fields of a cloud a scan is made from (-1 = absent). Throws io::DataError naming
/// `where` ("bag: topic '/x' message N") and the field when x, y or z is missing, a field lies
/// outside the point or has a type that is not a number, or the data is shorter than the cloud.
struct CloudLayout {
    int x = -1, y = -1, z = -1, intensity = -1, ring = -1, time = -1;
    enum class Time { kNone, kSeconds, kNanoseconds, kAbsoluteSeconds } time_kind = Time::kNone;
};
CloudLayout ResolveLayout(const sensor_msgs::PointCloud2& cloud, const std::string& where);

/// The cloud's points with finite x y z, in row order; intensity, ring and time 0 when absent;
/// label kNone. `stamp` is the header stamp in seconds (for absolute point times). Throws
/// io::DataError naming `where` for a ring that is no laser's number (0-65535).
std::vector<ScanPoint> ToScanPoints(const sensor_msgs::PointCloud2& cloud,
                                    const CloudLayout& layout, double stamp,
                                    const std::string& where);

}  // namespace spanbench::sim::rosbag_io
