// Minimal binary PCD (x y z float) writer and reader for towers.pcd; no PCL needed here.
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "spanbench/common/atomic_file.hpp"
#include "spanbench/localizer/map_io.hpp"
#include "spanbench/localizer/prior_map.hpp"

namespace spanbench::localizer {

void WritePcdXyz(const std::string& path, const std::vector<Eigen::Vector3f>& points) {
    io::WriteAtomically(
        path,
        [&](std::ostream& out) {
            out << "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z\n"
                << "SIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH " << points.size()
                << "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " << points.size()
                << "\nDATA binary\n";
            for (const Eigen::Vector3f& p : points) {
                const float xyz[3] = {p.x(), p.y(), p.z()};
                out.write(reinterpret_cast<const char*>(xyz), sizeof(xyz));
            }
        },
        /*binary=*/true);
}

std::vector<Eigen::Vector3f> ReadPcdXyz(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error(path + ": cannot open");
    std::string line, fields, data;
    long long count = -1;
    int line_no = 0;
    while (std::getline(in, line)) {
        ++line_no;
        if (line.empty() || line[0] == '#') continue;
        std::istringstream ss(line);
        std::string key;
        ss >> key;
        if (key == "FIELDS") fields = line.substr(7);
        if (key == "POINTS") ss >> count;
        if (key == "DATA") {
            ss >> data;
            break;
        }
    }
    const std::string where = path + ":" + std::to_string(line_no) + ": ";
    if (fields.rfind("x y z", 0) != 0 || fields.size() != 5) {
        throw std::runtime_error(where + "expected FIELDS x y z");
    }
    if (data != "binary" || count < 0) throw std::runtime_error(where + "expected DATA binary");
    std::vector<Eigen::Vector3f> out(static_cast<std::size_t>(count));
    for (Eigen::Vector3f& p : out) {
        float xyz[3];
        if (!in.read(reinterpret_cast<char*>(xyz), sizeof(xyz))) {
            throw std::runtime_error(path + ": truncated point data");
        }
        p = Eigen::Vector3f(xyz[0], xyz[1], xyz[2]);
    }
    return out;
}

}  // namespace spanbench::localizer
