// ExportKitti: a recorded flight in the KITTI odometry devkit's layout.
#include <cstdio>
#include <filesystem>
#include <vector>

#include "spanbench/common/atomic_file.hpp"
#include "spanbench/sim/kitti.hpp"

namespace spanbench::sim {
namespace {

// The 12 numbers of a 3x4 row-major [R|t], as the devkit prints them.
std::string Row12(const Eigen::Isometry3d& T) {
    std::string line;
    char num[32];
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 4; ++c) {
            std::snprintf(num, sizeof(num), "%.9e", T.matrix()(r, c));
            line += (line.empty() ? "" : " ") + std::string(num);
        }
    }
    return line + "\n";
}

}  // namespace

Eigen::Isometry3d KittiTrVeloToCam() {
    Eigen::Isometry3d Tr = Eigen::Isometry3d::Identity();
    Tr.linear() << 0, -1, 0,  // cam x = -velo y
        0, 0, -1,             // cam y = -velo z
        1, 0, 0;              // cam z = velo x
    return Tr;
}

void ExportKitti(const FlightReader& flight, const std::string& out_dir) {
    namespace fs = std::filesystem;
    io::StagedDir stage(out_dir, "calib.txt");
    const fs::path dir(stage.path());
    fs::create_directories(dir / "velodyne");
    const FlightRecord& rec = flight.record();
    const Eigen::Isometry3d Tr = KittiTrVeloToCam();
    const Eigen::Isometry3d T_lidar0_world = rec.groundtruth.front().T.inverse();
    std::string poses, times;
    char name[32];
    for (int k = 0; k < rec.frames; ++k) {
        const RecordedFrame f = flight.Frame(k);
        std::vector<float> xyzr;
        xyzr.reserve(4 * f.points.size());
        for (const ScanPoint& p : f.points) {
            xyzr.insert(xyzr.end(), {p.x, p.y, p.z, p.intensity / 100.0f});
        }
        std::snprintf(name, sizeof(name), "%06d.bin", k);
        io::WriteAtomically((dir / "velodyne" / name).string(),
                            [&](std::ostream& out) {
                                out.write(
                                    reinterpret_cast<const char*>(xyzr.data()),
                                    static_cast<std::streamsize>(xyzr.size() * sizeof(float)));
                            },
                            /*binary=*/true);
        poses += Row12(Tr * T_lidar0_world * rec.groundtruth[k].T * Tr.inverse());
        std::snprintf(name, sizeof(name), "%.6e\n", rec.groundtruth[k].t - rec.groundtruth[0].t);
        times += name;
    }
    std::string calib;
    const Eigen::Isometry3d P = Eigen::Isometry3d::Identity();  // [I|0]: no camera
    for (int i = 0; i < 4; ++i) calib += "P" + std::to_string(i) + ": " + Row12(P);
    calib += "Tr: " + Row12(Tr);
    io::WriteTextAtomically((dir / "poses.txt").string(), poses);
    io::WriteTextAtomically((dir / "times.txt").string(), times);
    io::WriteTextAtomically((dir / "calib.txt").string(), calib);
    stage.Commit();
}

}  // namespace spanbench::sim
