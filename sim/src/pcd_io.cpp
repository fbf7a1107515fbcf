// PCD files of scans: our own binary writer (fixed layout), reading through PCL so any PCD that
// PCL reads (binary, binary_compressed, ascii) with the expected fields loads. The only
// translation unit of sim/ that includes PCL headers.
#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>

#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "spanbench/common/atomic_file.hpp"
#include "spanbench/sim/recording.hpp"

namespace spanbench::sim {

namespace {

#pragma pack(push, 1)
struct PackedPoint {
    float x, y, z, intensity;
    std::uint16_t ring;
    float time;
    std::uint16_t label;
};
#pragma pack(pop)
static_assert(sizeof(PackedPoint) == 24, "PCD record layout");

// Reads field `name` of point i as double, whatever its stored type.
class FieldReader {
  public:
    FieldReader(const pcl::PCLPointCloud2& cloud, const std::string& name, const std::string& path)
        : cloud_(cloud) {
        for (const auto& f : cloud.fields) {
            if (f.name == name) field_ = &f;
        }
        if (!field_) throw std::runtime_error(path + ": PCD has no field '" + name + "'");
    }
    double Get(std::size_t i) const {
        const std::uint8_t* p = &cloud_.data[i * cloud_.point_step + field_->offset];
        switch (field_->datatype) {
            case pcl::PCLPointField::FLOAT32:
                return Load<float>(p);
            case pcl::PCLPointField::FLOAT64:
                return Load<double>(p);
            case pcl::PCLPointField::UINT8:
                return Load<std::uint8_t>(p);
            case pcl::PCLPointField::UINT16:
                return Load<std::uint16_t>(p);
            case pcl::PCLPointField::UINT32:
                return Load<std::uint32_t>(p);
            case pcl::PCLPointField::INT8:
                return Load<std::int8_t>(p);
            case pcl::PCLPointField::INT16:
                return Load<std::int16_t>(p);
            case pcl::PCLPointField::INT32:
                return Load<std::int32_t>(p);
            default:
                throw std::runtime_error("PCD field '" + field_->name + "': unsupported type");
        }
    }

  private:
    template <class T>
    static double Load(const std::uint8_t* p) {
        T v;
        std::memcpy(&v, p, sizeof(T));
        return static_cast<double>(v);
    }
    const pcl::PCLPointCloud2& cloud_;
    const pcl::PCLPointField* field_ = nullptr;
};

}  // namespace

void WritePcd(const std::string& path, const std::vector<ScanPoint>& points) {
    std::ostringstream header;
    header << "# .PCD v0.7 - Point Cloud Data file format\n"
           << "VERSION 0.7\n"
           << "FIELDS x y z intensity ring time label\n"
           << "SIZE 4 4 4 4 2 4 2\n"
           << "TYPE F F F F U F U\n"
           << "COUNT 1 1 1 1 1 1 1\n"
           << "WIDTH " << points.size() << "\n"
           << "HEIGHT 1\n"
           << "VIEWPOINT 0 0 0 1 0 0 0\n"
           << "POINTS " << points.size() << "\n"
           << "DATA binary\n";
    std::vector<PackedPoint> packed(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
        const ScanPoint& p = points[i];
        packed[i] = {p.x, p.y, p.z, p.intensity, p.ring, p.time, p.label};
    }
    io::WriteAtomically(
        path,
        [&](std::ostream& out) {
            out << header.str();
            out.write(reinterpret_cast<const char*>(packed.data()),
                      static_cast<std::streamsize>(packed.size() * sizeof(PackedPoint)));
        },
        true);
}

namespace {
// True when the header declares no points (PCL would warn on stderr for every empty scan).
bool DeclaresNoPoints(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind("POINTS ", 0) == 0) return std::stoll(line.substr(7)) == 0;
        if (line.rfind("DATA", 0) == 0) break;
    }
    return false;
}
}  // namespace

std::vector<ScanPoint> ReadPcd(const std::string& path) {
    if (DeclaresNoPoints(path)) return {};
    pcl::PCLPointCloud2 cloud;
    if (pcl::io::loadPCDFile(path, cloud) < 0) throw std::runtime_error(path + ": cannot read PCD");
    const std::size_t n = static_cast<std::size_t>(cloud.width) * cloud.height;
    std::vector<ScanPoint> points(n);
    if (n == 0) return points;
    const FieldReader x(cloud, "x", path), y(cloud, "y", path), z(cloud, "z", path);
    const FieldReader intensity(cloud, "intensity", path), ring(cloud, "ring", path);
    const FieldReader time(cloud, "time", path), label(cloud, "label", path);
    for (std::size_t i = 0; i < n; ++i) {
        points[i] = {static_cast<float>(x.Get(i)),
                     static_cast<float>(y.Get(i)),
                     static_cast<float>(z.Get(i)),
                     static_cast<float>(intensity.Get(i)),
                     static_cast<std::uint16_t>(ring.Get(i)),
                     static_cast<float>(time.Get(i)),
                     static_cast<std::uint16_t>(label.Get(i))};
    }
    return points;
}

}  // namespace spanbench::sim
