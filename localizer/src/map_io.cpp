// map.yaml + towers.pcd (+ wires.pcd on `full` maps): the prior map on disk (docs/design.md "Data
// on disk"), loaded back exactly.
#include "spanbench/localizer/map_io.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "spanbench/common/atomic_file.hpp"
#include "spanbench/common/config_reader.hpp"
#include "spanbench/common/yaml_number.hpp"
#include "spanbench/localizer/prior_map.hpp"

namespace spanbench::localizer {
namespace {

std::string Num(double v) { return yaml::ExactNumber(v); }
std::string Num(float v) { return yaml::ExactNumber(v); }
template <class Vec>
std::string List(const Vec& v) {
    std::string s = "[";
    for (int i = 0; i < static_cast<int>(v.size()); ++i) s += (i ? ", " : "") + Num(v[i]);
    return s + "]";
}

// Map coordinates [m] (a corridor is at most ~100 km) and a wire's extent along its span (a
// fitted wire covers one span, at most 3 km in a recipe): bounds that keep sampling finite.
constexpr float kMaxCoordinate_m = 1e6f;
constexpr float kMaxWireLength_m = 1e4f;

template <int N>
Eigen::Matrix<float, N, 1> ReadVec(config::Reader& r, const std::string& key) {
    std::vector<float> v;
    r.Required(key, &v);
    r.Check(static_cast<int>(v.size()) == N, key, std::to_string(N) + " numbers");
    for (const float x : v) r.Check(std::abs(x) <= kMaxCoordinate_m, key, "within ±1e6 m");
    Eigen::Matrix<float, N, 1> out;
    for (int i = 0; i < N; ++i) out[i] = v[i];
    return out;
}

TowerBox ReadBox(config::Reader& r) {
    TowerBox b;
    b.min = ReadVec<3>(r, "min");
    b.max = ReadVec<3>(r, "max");
    r.Check((b.max.array() >= b.min.array()).all(), "max", ">= min in x, y and z");
    r.Finish();
    return b;
}

WireModel ReadWire(config::Reader& r) {
    WireModel w;
    r.Required("coefficients", &w.coefficients);
    r.Check(w.coefficients.size() >= 1 && w.coefficients.size() <= 16, "coefficients",
            "1 to 16 numbers");
    w.end_a = ReadVec<3>(r, "end_a");
    w.end_b = ReadVec<3>(r, "end_b");
    w.curve_a = ReadVec<2>(r, "curve_a");
    w.curve_b = ReadVec<2>(r, "curve_b");
    r.Check(w.curve_b.x() > w.curve_a.x(), "curve_b", "after curve_a along the span");
    r.Check(w.curve_b.x() - w.curve_a.x() <= kMaxWireLength_m, "curve_b",
            "at most 10 km after curve_a (one span)");
    r.Required("fit_error_m", &w.fit_error_m);
    double yaw = 0.0;
    int degree = 0, bytes = 0;
    r.Required("yaw", &yaw);
    r.Check(std::abs(yaw - w.yaw()) < 1e-6, "yaw", "the yaw of end_a -> end_b (Eq. (1))");
    r.Required("degree", &degree);
    r.Check(degree == w.degree(), "degree", "the number of coefficients minus one");
    r.Required("bytes", &bytes);
    r.Check(bytes == w.bytes(), "bytes", std::to_string(w.bytes()));
    r.Finish();
    return w;
}

// A PCD named by `key` in the map's directory, its size checked against `count_key`.
std::vector<Eigen::Vector3f> ReadCloud(config::Reader& r, const std::string& dir,
                                       const std::string& key, const std::string& count_key) {
    std::string name;
    r.Required(key, &name);
    r.Check(!name.empty() && name.find('/') == std::string::npos && name != "." && name != "..",
            key, "a file name in the map's directory");
    long long count = 0;
    r.Required(count_key, &count);
    std::vector<Eigen::Vector3f> cloud;
    try {
        cloud = ReadPcdXyz(dir + "/" + name);
    } catch (const std::runtime_error& e) {
        r.Fail(key, e.what());
    }
    r.Check(static_cast<long long>(cloud.size()) == count, count_key,
            "the number of points in " + name);
    return cloud;
}

}  // namespace

void SaveMap(const PriorMap& map, const std::string& dir) {
    std::filesystem::create_directories(dir);
    const bool full = map.content == MapContent::kFull;
    WritePcdXyz(dir + "/towers.pcd", map.towers);
    if (full) WritePcdXyz(dir + "/wires.pcd", map.wire_points);
    std::ostringstream y;
    y << "# spanbench prior map: parametric wires (Sec. III-B) + voxelized non-wire cloud"
      << (full ? " + raw wire points" : "") << "\n"
      << "schema: spanbench.map/2\n"
      << "content: " << MapContentName(map.content) << "\n"
      << "voxel_m: " << Num(map.voxel_m) << "\n"
      << "towers: towers.pcd\n"
      << "tower_points: " << map.towers.size() << "\n";
    if (full) y << "wire_cloud: wires.pcd\nwire_cloud_points: " << map.wire_points.size() << "\n";
    y << "tower_boxes:" << (map.tower_boxes.empty() ? " []" : "") << "\n";
    for (const TowerBox& b : map.tower_boxes) {
        y << "  - {min: " << List(b.min) << ", max: " << List(b.max) << "}\n";
    }
    y << "wires:\n";
    for (const WireModel& w : map.wires) {
        y << "  - coefficients: " << List(w.coefficients) << "\n"
          << "    end_a: " << List(w.end_a) << "\n"
          << "    end_b: " << List(w.end_b) << "\n"
          << "    curve_a: " << List(w.curve_a) << "\n"
          << "    curve_b: " << List(w.curve_b) << "\n"
          << "    yaw: " << Num(w.yaw()) << "\n"
          << "    fit_error_m: " << Num(w.fit_error_m) << "\n"
          << "    degree: " << w.degree() << "\n"
          << "    bytes: " << w.bytes() << "\n";
    }
    if (map.wires.empty()) y.seekp(-1, std::ios::end), y << " []\n";
    io::WriteTextAtomically(dir + "/map.yaml", y.str());
}

PriorMap LoadMap(const std::string& dir) {
    config::Reader r = config::Reader::FromFile(dir + "/map.yaml");
    PriorMap map;
    std::string schema;
    r.Required("schema", &schema);
    r.Check(schema == "spanbench.map/1" || schema == "spanbench.map/2", "schema",
            "spanbench.map/2 (or /1)");
    std::string content;
    r.Required("content", &content);
    r.Check(ParseMapContent(content, &map.content), "content", "paper or full");
    // /1 `full` maps mixed the raw wire points into towers.pcd: no non-wire cloud to recover.
    r.Check(schema != "spanbench.map/1" || map.content == MapContent::kPaper, "schema",
            "spanbench.map/2 for a full map (a /1 full map mixes the wire points into "
            "towers.pcd; rebuild it with spanbench map)");
    r.Required("voxel_m", &map.voxel_m);
    r.Check(map.voxel_m >= 0.0, "voxel_m", ">= 0 (the clouds' voxel size; 0: not thinned)");
    map.towers = ReadCloud(r, dir, "towers", "tower_points");
    if (schema != "spanbench.map/1" && map.content == MapContent::kFull) {
        map.wire_points = ReadCloud(r, dir, "wire_cloud", "wire_cloud_points");
    }
    for (config::Reader& b : r.ChildList("tower_boxes")) map.tower_boxes.push_back(ReadBox(b));
    for (config::Reader& w : r.ChildList("wires")) map.wires.push_back(ReadWire(w));
    r.Finish();
    return map;
}

}  // namespace spanbench::localizer
