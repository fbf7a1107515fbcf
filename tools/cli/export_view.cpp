#include "export_view.hpp"

#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include "spanbench/common/data_error.hpp"
#include "spanbench/localizer/map_io.hpp"

namespace spanbench::cli {

namespace fs = std::filesystem;

sim::McapMapView LoadMapView(const std::string& dir) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) {
        throw io::DataError(dir, 0,
                            fs::exists(dir, ec) ? "is not a map folder (spanbench map writes one)"
                                                : "no such map folder");
    }
    const localizer::PriorMap map = localizer::LoadMap(dir);
    sim::McapMapView view;
    for (const localizer::WireModel& w : map.wires) {
        view.wires.push_back(w.Sample(kWireSampleM));
    }
    for (const localizer::TowerBox& b : map.tower_boxes) {
        view.towers.push_back({b.min.cast<double>(), b.max.cast<double>()});
    }
    return view;
}

std::string EstimateName(const std::string& path) {
    std::string name = fs::path(path).filename().string();
    const std::size_t dot = name.rfind('.');
    if (dot != std::string::npos && dot > 0) name.resize(dot);
    const std::string prefix = "estimate_";
    if (name.size() > prefix.size() && name.compare(0, prefix.size(), prefix) == 0) {
        name.erase(0, prefix.size());
    }
    for (char& c : name) {
        const bool ok =
            (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
        if (!ok) c = '_';
    }
    if (name.empty()) throw io::DataError(path, 0, "no name for its topic in the file name");
    if (name[0] >= '0' && name[0] <= '9') name = "_" + name;  // a ROS name starts with no digit
    return name;
}

namespace {

// The line numbers of a TUM text's poses (what io::ParseTum skips, skipped).
std::vector<int> PoseLines(const std::string& text) {
    std::vector<int> lines;
    std::istringstream in(text);
    int n = 0;
    for (std::string line; std::getline(in, line);) {
        ++n;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.find_first_not_of(" \t") == std::string::npos || line[0] == '#') continue;
        lines.push_back(n);
    }
    return lines;
}

}  // namespace

std::vector<sim::McapTrajectory> ReadEstimates(const std::vector<std::string>& files,
                                               const std::vector<io::StampedPose>& groundtruth) {
    const double margin_s = 1.0;
    const double lo = groundtruth.front().t - margin_s, hi = groundtruth.back().t + margin_s;
    std::vector<sim::McapTrajectory> out;
    std::map<std::string, std::string> by_name;
    for (const std::string& file : files) {
        const std::string text = io::ReadFileBytes(file, std::uintmax_t(1) << 30);
        sim::McapTrajectory t{EstimateName(file), file, io::ParseTum(text, file)};
        const auto [it, fresh] = by_name.emplace(t.name, file);
        if (!fresh) {
            throw io::DataError(file, 0,
                                "its topic /estimate/" + t.name + " is " + it->second +
                                    "'s too; rename one of them");
        }
        const std::vector<int> lines = PoseLines(text);
        for (std::size_t i = 0; i < t.poses.size(); ++i) {
            const double s = t.poses[i].t;
            if (s >= lo && s <= hi) continue;
            char why[320];
            std::snprintf(why, sizeof(why),
                          "time %.9f s is outside the flight (%.3f to %.3f s, 1 s either side): "
                          "an estimate is in the flight's time, as spanbench localize writes it "
                          "(one stamped from an export's epoch: subtract it)",
                          s, groundtruth.front().t, groundtruth.back().t);
            throw io::DataError(file, i < lines.size() ? lines[i] : 0, why);
        }
        out.push_back(std::move(t));
    }
    return out;
}

}  // namespace spanbench::cli
