#include "spanbench/loop/localize.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>

#include "spanbench/common/data_path.hpp"
#include "spanbench/loop/errors.hpp"
#include "spanbench/loop/frames.hpp"
#include "spanbench/sim/recording.hpp"

namespace spanbench::loop {
namespace {

std::unique_ptr<localizer::Localizer> Make(const MethodSpec& spec, const localizer::PriorMap& map,
                                           const sim::FlightRecord& flight) {
    if (spec.factory) {
        std::unique_ptr<localizer::Localizer> made = spec.factory(map, LocalizerInitOf(flight));
        if (!made) throw InputError("method '" + spec.name + "': its factory made no localizer");
        return made;
    }
    if (spec.config) return localizer::MakeLocalizer(*spec.config, map, LocalizerInitOf(flight));
    const std::string file = config::DataPath(spec.config_file);
    if (!std::filesystem::is_regular_file(file)) {
        throw InputError(spec.config_file + ": no such method config for '" + spec.name + "'");
    }
    return localizer::MakeLocalizerFromFile(spec.name, file, map, LocalizerInitOf(flight));
}

}  // namespace

MethodRunner::MethodRunner(const MethodSpec& spec, const localizer::PriorMap& map,
                           const sim::FlightRecord& flight)
    : flight_(flight), localizer_(Make(spec, map, flight)) {
    run_.name = spec.name;
}

void MethodRunner::Process(const sim::RecordedFrame& frame) {
    const localizer::FrameResult r =
        localizer_->process(ToLidarFrame(frame), ImuSince(flight_, frame.index));
    run_.estimate.push_back({frame.t_start, r.T_map_lidar});
    run_.log.push_back({frame.index, frame.t_start, r.wall_ms, r.status, r.score, r.iterations,
                        r.has_covariance, r.covariance.topLeftCorner<3, 3>()});
    run_.lost_frames += r.status == localizer::Status::kLost;
    run_.degraded_frames += r.status == localizer::Status::kDegraded;
}

std::vector<MethodRun> Localize(sim::FrameSource& flight, const std::vector<MethodSpec>& methods,
                                const localizer::PriorMap& map, int max_frames,
                                const std::function<void(int, int)>& progress) {
    std::vector<std::unique_ptr<MethodRunner>> runners;
    for (const MethodSpec& m : methods) {
        runners.push_back(std::make_unique<MethodRunner>(m, map, flight.record()));
    }
    int frames = flight.frame_count() - flight.next_index();
    if (max_frames >= 0) frames = std::min(frames, max_frames);
    for (int k = 0; k < frames; ++k) {
        const sim::RecordedFrame frame = flight.Next();
        for (auto& r : runners) r->Process(frame);
        if (progress) progress(k + 1, frames);
    }
    std::vector<MethodRun> out;
    for (auto& r : runners) out.push_back(r->run());
    return out;
}

std::vector<io::StampedPose> StoredEstimate(const MethodRun& run) {
    std::vector<io::StampedPose> out;
    for (const io::StampedPose& p : run.estimate) out.push_back(sim::StoredPose(p));
    return out;
}

FrameTiming TimingOf(std::vector<double> ms) {
    FrameTiming t;
    if (ms.empty()) return t;
    for (double x : ms) t.mean += x;
    t.mean /= ms.size();
    std::sort(ms.begin(), ms.end());
    const auto rank = static_cast<std::size_t>(std::ceil(0.95 * ms.size()));
    t.p95 = ms[std::max<std::size_t>(rank, 1) - 1];
    t.max = ms.back();
    return t;
}

std::string TimingCsv(const std::vector<MethodRun>& runs, const std::string& previous_csv) {
    std::set<std::string> names;
    for (const MethodRun& r : runs) names.insert(r.name);
    std::ostringstream out;
    out << "method,frame,t,wall_ms,status,score,iterations,sigma_x_m,sigma_y_m,sigma_z_m\n";
    std::istringstream old(previous_csv);
    std::string row;
    std::getline(old, row);  // header
    while (std::getline(old, row)) {
        if (row.empty() || names.count(row.substr(0, row.find(',')))) continue;
        // Rows of an older file (7 columns) get empty sigma columns.
        const auto commas = std::count(row.begin(), row.end(), ',');
        out << row << std::string(std::size_t(std::max<long>(0, 9 - commas)), ',') << "\n";
    }
    for (const MethodRun& r : runs) {
        for (const FrameLog& f : r.log) {
            char line[200];
            std::snprintf(line, sizeof(line), "%s,%d,%.6f,%.3f,%s,%.4f,%d", r.name.c_str(), f.frame,
                          f.t, f.wall_ms, localizer::StatusName(f.status), f.score, f.iterations);
            out << line;
            // The reported position sigmas (map frame), empty for a method without covariance.
            for (int a = 0; a < 3; ++a) {
                std::snprintf(line, sizeof(line), ",%.4g",
                              std::sqrt(std::max(0.0, f.position_covariance(a, a))));
                out << (f.has_covariance ? line : ",");
            }
            out << "\n";
        }
    }
    return out.str();
}

}  // namespace spanbench::loop
