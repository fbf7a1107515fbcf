// The experiment's inputs and its world/map cache.
#include "experiment_cache.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <set>

#include "spanbench/common/config_reader.hpp"
#include "spanbench/localizer/config_yaml.hpp"
#include "spanbench/loop/errors.hpp"
#include "spanbench/loop/progress.hpp"
#include "spanbench/sim/flight_sampler.hpp"
#include "spanbench/sim/recorder.hpp"
#include "spanbench/worlds/generator.hpp"
#include "spanbench/worlds/sampler.hpp"
#include "spanbench/worlds/world_io.hpp"

namespace spanbench::loop {

Inputs LoadInputs(const ExperimentConfig& c) {
    Inputs in;
    in.lidar = sim::LoadLidarConfigFile(c.sensor);
    in.imu = sim::LoadImuConfigFile(c.imu);
    in.mapping_flight = sim::LoadFlightConfigFile(c.mapping_flight);
    in.flight = sim::LoadFlightConfigFile(c.flight);
    in.conditions[c.conditions] = sim::LoadConditionsFile(c.conditions);
    for (const GridPoint& p : c.points) {
        const std::string& path = ConditionsPathOf(c, p);
        if (!in.conditions.count(path)) in.conditions[path] = sim::LoadConditionsFile(path);
    }
    config::Reader r = config::Reader::FromFile(c.localizer_configs + "/map.yaml");
    in.map = localizer::LoadMapBuildConfig(r);
    return in;
}

const std::string& ConditionsPathOf(const ExperimentConfig& c, const GridPoint& p) {
    return p.settings.conditions ? *p.settings.conditions : c.conditions;
}

const sim::Conditions& ConditionsOf(const ExperimentConfig& c, const Inputs& in,
                                    const GridPoint& p) {
    return in.conditions.at(ConditionsPathOf(c, p));
}

sim::FlightConfig FlightOf(const ExperimentConfig& c, const Inputs& in, const GridPoint& p,
                           const worlds::World& world) {
    try {
        if (p.settings.flight_pattern) {
            sim::FlightKind kind = sim::FlightKind::kBeside;
            sim::ParseFlightKind(*p.settings.flight_pattern, &kind);
            return sim::SampleFlight(in.flight, world, c.world_sample_seed,
                                     p.settings.world_sample.value_or(0), kind);
        }
        // A flight file written for other worlds is flown clear of a sampled world's ground
        // and trees, as its pilot would.
        return p.settings.world_sample ? sim::ClearFlight(in.flight, world) : in.flight;
    } catch (const std::invalid_argument& e) {
        throw InputError(c.flight + ": " + e.what());
    }
}

std::unique_ptr<sim::SimulatedFlight> Fly(const worlds::World& world, const sim::FlightSetup& s,
                                          const std::string& source) {
    try {
        return std::make_unique<sim::SimulatedFlight>(world, s);
    } catch (const std::invalid_argument& e) {
        throw InputError(source + ": " + e.what());
    }
}

std::function<void(int, int)> Progress(bool on, const std::string& what) {
    if (!on) return {};
    return StderrProgress(what);
}

namespace {

// World keys of sampled worlds: this prefix and the sample's name (never a file path).
constexpr const char* kSamplePrefix = "@sample/";

std::string Stem(const std::string& path) { return std::filesystem::path(path).stem().string(); }

std::string Text(double x) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%g", x);
    return buf;
}

}  // namespace

ExperimentCache::ExperimentCache(const ExperimentConfig& c, const Inputs& in,
                                 std::vector<GridPoint> run, std::string out, RunOptions options)
    : c_(c), in_(in), run_(std::move(run)), out_(std::move(out)), options_(std::move(options)) {
    // Folder names: "world" / "map" when the whole grid has one, else named by what varies.
    std::set<std::string> worlds;
    std::set<MapKey> keys;
    for (const GridPoint& p : c_.points) worlds.insert(WorldOf(p)), keys.insert(MapKeyOf(p));
    for (const std::string& w : worlds) {
        const std::string stem =
            w.rfind(kSamplePrefix, 0) == 0 ? w.substr(std::strlen(kSamplePrefix)) : Stem(w);
        world_dirs_[w] = worlds.size() == 1 ? "world" : "world_" + stem;
    }
    std::set<std::string> distinct[5];
    auto parts = [](const MapKey& k) {
        const auto& seed = std::get<3>(k);
        return std::vector<GridValue>{
            {"world", std::get<0>(k), false},
            {"map_content", localizer::MapContentName(localizer::MapContent(std::get<1>(k))),
             false},
            {"map_missing_fraction", Text(std::get<2>(k)), true},
            {"seed", seed ? std::to_string(*seed) : "default", true},
            {"conditions", std::get<4>(k), false}};
    };
    for (const MapKey& k : keys) {
        const std::vector<GridValue> v = parts(k);
        for (int i = 0; i < 5; ++i) distinct[i].insert(v[i].text);
    }
    for (const MapKey& k : keys) {
        std::vector<GridValue> varying;
        std::vector<GridValue> v = parts(k);
        const std::string& w = std::get<0>(k);
        if (w.rfind(kSamplePrefix, 0) == 0) {  // a sampled world by its sample name
            v[0] = {"world_sample", w.substr(std::strlen(kSamplePrefix)), false};
        }
        for (int i = 0; i < 5; ++i) {
            if (distinct[i].size() > 1) varying.push_back(v[i]);
        }
        map_dirs_[k] = keys.size() == 1 ? "map" : "map_" + PointName(varying);
    }
}

std::string ExperimentCache::WorldOf(const GridPoint& p) const {
    if (p.settings.world_sample) {
        return kSamplePrefix + worlds::SampleName(c_.world_sample_seed, *p.settings.world_sample);
    }
    return p.settings.world.value_or(c_.world);
}

ExperimentCache::MapKey ExperimentCache::MapKeyOf(const GridPoint& p) const {
    const PointSettings& s = p.settings;
    return {WorldOf(p), static_cast<int>(s.map_content.value_or(c_.map_content)),
            s.map_missing_fraction.value_or(in_.mapping_flight.faults.missing_fraction), s.seed,
            ConditionsPathOf(c_, p)};
}

const CachedWorld& ExperimentCache::World(const GridPoint& p) {
    const std::string path = WorldOf(p);
    auto& slot = worlds_[path];
    if (slot) return *slot;
    slot = std::make_unique<CachedWorld>();
    slot->dir = world_dirs_.at(path);
    slot->world = worlds::GenerateWorld(
        p.settings.world_sample
            ? worlds::SampleWorldRecipe(c_.world_sample_seed, *p.settings.world_sample)
            : worlds::LoadWorldRecipeFile(path));
    worlds::SaveWorld(slot->world, out_ + "/" + slot->dir);
    std::cerr << worlds::Summary(slot->world);
    return *slot;
}

const CachedMap& ExperimentCache::Map(const GridPoint& p) {
    const MapKey key = MapKeyOf(p);
    if (const auto it = maps_.find(key); it != maps_.end()) return *it->second;
    const CachedWorld& world = World(p);
    // The other map contents this run still needs from the same mapping pass are built from
    // it too (each equals its own pass's map); not when recording, where every map folder
    // keeps the recording of its own pass.
    std::vector<MapKey> keys{key};
    if (!options_.record) {
        for (const GridPoint& later : run_) {
            MapKey k = MapKeyOf(later);
            MapKey as_this = k;
            std::get<1>(as_this) = std::get<1>(key);
            if (later.index > p.index && as_this == key && !maps_.count(k) &&
                std::find(keys.begin(), keys.end(), k) == keys.end()) {
                keys.push_back(k);
            }
        }
    }
    // Recordings refer to the world where the finished output will be (RunOptions::final_out).
    const std::string final_out = options_.final_out.empty() ? out_ : options_.final_out;
    sim::FlightSetup setup{in_.lidar, in_.imu, in_.mapping_flight, c_.mapping_frames,
                           final_out + "/" + world.dir};
    setup.flight.faults.missing_fraction = std::get<2>(key);
    if (p.settings.world_sample) {
        try {
            setup.flight = SampledWorldSurvey(setup.flight, world.world);
        } catch (const std::invalid_argument& e) {
            throw InputError(c_.mapping_flight + ": " + e.what());
        }
    }
    setup.conditions = ConditionsOf(c_, in_, p).Mapping();
    MapOptions o;
    if (p.settings.seed) setup.flight.seed = o.seed = *p.settings.seed;
    o.build = in_.map;
    o.build.content = localizer::MapContent(std::get<1>(key));
    o.noise = c_.map_noise;
    o.progress = Progress(options_.progress, "mapping flight");
    const auto flight = Fly(world.world, setup, c_.mapping_flight);
    std::vector<MapResult> built;
    if (options_.record) {
        // The recording is an output beside the map; the map is built from the same frames.
        sim::RecordingTee tee(*flight, out_ + "/" + map_dirs_.at(key) + "/mapping_flight");
        built.push_back(BuildMap(tee, &flight->world(), o));
        tee.Finish(world.world, options_.threads);
    } else {
        std::vector<localizer::MapContent> contents;
        for (const MapKey& k : keys) contents.push_back(localizer::MapContent(std::get<1>(k)));
        built = BuildMaps(*flight, &flight->world(), o, contents);
    }
    for (std::size_t i = 0; i < keys.size(); ++i) {
        auto& slot = maps_[keys[i]];
        slot = std::make_unique<CachedMap>();
        CachedMap& m = *slot;
        m.dir = map_dirs_.at(keys[i]);
        m.content = localizer::MapContent(std::get<1>(keys[i]));
        m.map = std::move(built[i]);
        SaveMapResult(m.map, out_ + "/" + m.dir);
        m.summary.wires = static_cast<int>(m.map.stats.wires);
        m.summary.bytes_per_wire_max = m.map.stats.bytes_per_wire_max;
        m.summary.raw_wire_cloud_bytes = static_cast<long long>(m.map.stats.raw_wire_cloud_bytes);
        m.summary.separation_precision = m.map.stats.separation.precision;
        m.summary.separation_recall = m.map.stats.separation.recall;
        std::fprintf(stderr, "[run] %s: %zu wires from %d mapping frames\n", m.dir.c_str(),
                     m.map.stats.wires, m.map.stats.frames);
    }
    return *maps_.at(key);
}

void ExperimentCache::Done(const GridPoint& p) {
    std::set<std::string> worlds;
    std::set<MapKey> maps;
    for (const GridPoint& later : run_) {
        if (later.index > p.index) worlds.insert(WorldOf(later)), maps.insert(MapKeyOf(later));
    }
    for (auto it = maps_.begin(); it != maps_.end();) {
        it = maps.count(it->first) ? std::next(it) : maps_.erase(it);
    }
    for (auto it = worlds_.begin(); it != worlds_.end();) {
        it = worlds.count(it->first) ? std::next(it) : worlds_.erase(it);
    }
}

}  // namespace spanbench::loop
