#include "spanbench/loop/shard_inputs.hpp"

#include "spanbench/common/config_reader.hpp"
#include "spanbench/common/data_error.hpp"
#include "spanbench/loop/errors.hpp"

namespace spanbench::loop {
namespace {

namespace fs = std::filesystem;

// Exit 2 with one line: what the input quotes (a YAML error, a key, a value) may hold newlines.
[[noreturn]] void Refuse(const std::string& message) { throw InputError(io::OneLine(message)); }

// Typed reads of a parsed JSON document that name the file and the key when one is missing or
// of another type.
class Fields {
  public:
    explicit Fields(const std::string& path) : path_(path) {}

    [[noreturn]] void Fail(const std::string& key, const std::string& what) const {
        Refuse(path_ + ": " + key + ": " + what);
    }
    YAML::Node Map(const YAML::Node& n, const std::string& key) const {
        if (!n || !n.IsMap()) Fail(key, "missing (or not an object)");  // !n: no such key
        return n;
    }
    template <class T>
    T Get(const YAML::Node& parent, const char* name, const std::string& key) const {
        const YAML::Node v = parent[name];
        if (!v || !v.IsScalar()) Fail(key + name, "missing (or not a value)");
        try {
            return v.as<T>();
        } catch (const YAML::Exception&) {
            Fail(key + name, "not a " + std::string(TypeName<T>()) + ": '" + v.Scalar() + "'");
        }
    }
    std::string Id(const YAML::Node& parent, const char* name, const std::string& key) const {
        const std::string s = Get<std::string>(parent, name, key);
        if (!config::Reader::IsId(s)) Fail(key + name, "'" + s + "' is not an id");
        return s;
    }

  private:
    template <class T>
    static const char* TypeName() {
        if constexpr (std::is_same_v<T, std::string>) return "string";
        if constexpr (std::is_integral_v<T>) return "whole number";
        return "number";
    }
    const std::string& path_;
};

// A grid point's name as its folder: one path component ("speed_kmh-20.5_seed-1"), not hidden,
// not "." or "..", no control characters.
bool IsFolderName(const std::string& s) {
    if (s.empty() || s.size() > 255 || s[0] == '.') return false;
    for (const char ch : s) {
        if (ch == '/' || static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f) return false;
    }
    return true;
}

YAML::Node Parse(const std::string& text, const std::string& path, const char* what) {
    try {
        return YAML::Load(text);
    } catch (const YAML::Exception& e) {
        Refuse(path + ": not " + what + " (" + e.what() + ")");
    }
}

}  // namespace

ShardReport ReadShardReport(const std::string& text, const std::string& path) {
    const YAML::Node r = Parse(text, path, "a report");
    const Fields f(path);
    f.Map(r, "report");
    if (!r["schema"] || !r["schema"].IsScalar() || r["schema"].Scalar() != "spanbench.report/1") {
        Refuse(path + ": schema is not spanbench.report/1");
    }
    if (!r["partial"]) {
        Refuse(path + ": not a partial report (spanbench run --shard K/N)");
    }
    ShardReport s;
    s.name = f.Id(r, "name", "");
    const YAML::Node p = f.Map(r["partial"], "partial");
    const int count = f.Get<int>(p, "count", "partial.");
    s.points = f.Get<int>(p, "points", "partial.");
    if (count < 1 || s.points < 1 || count > s.points) {
        f.Fail("partial", "count " + std::to_string(count) + " and points " +
                              std::to_string(s.points) + ": 1 <= count <= points");
    }
    const std::string hash = f.Get<std::string>(p, "config_hash", "partial.");
    const YAML::Node names = p["names"];
    if (!names || !names.IsSequence() || names.size() != static_cast<std::size_t>(s.points)) {
        f.Fail("partial.names", "not a list of the " + std::to_string(s.points) + " points' names");
    }
    s.identity =
        s.name + " " + hash + " /" + std::to_string(count) + " " + std::to_string(s.points);
    for (const YAML::Node& n : names) {
        if (!n.IsScalar() || !IsFolderName(n.Scalar())) {
            f.Fail("partial.names",
                   "'" + (n.IsScalar() ? n.Scalar() : "") + "' is not a run's folder name");
        }
        s.names.push_back(n.Scalar());
        s.identity += " " + n.Scalar();
    }
    s.sensor_firings_per_s = f.Get<double>(p, "sensor_firings_per_s", "partial.");
    s.firings = f.Get<long long>(p, "firings", "partial.");
    s.raycast_s = f.Get<double>(p, "raycast_s", "partial.");
    const YAML::Node sim = f.Map(r["sim"], "sim");
    s.frames = f.Get<long long>(sim, "frames", "sim.");
    s.rays = f.Get<long long>(sim, "rays", "sim.");
    const YAML::Node maps = r["maps"] ? r["maps"] : YAML::Node(YAML::NodeType::Sequence);
    if (!maps.IsSequence()) f.Fail("maps", "not a list");
    for (const YAML::Node& m : maps) {
        f.Map(m, "maps[]");
        ShardReport::Map map;
        map.dir = f.Get<std::string>(m, "dir", "maps[].");
        map.wires = f.Get<int>(m, "wires", "maps[].");
        map.bytes_per_wire_max = f.Get<int>(m, "bytes_per_wire_max", "maps[].");
        map.raw_wire_cloud_bytes = f.Get<long long>(m, "raw_wire_cloud_bytes", "maps[].");
        map.separation_precision = f.Get<double>(m, "separation_precision", "maps[].");
        map.separation_recall = f.Get<double>(m, "separation_recall", "maps[].");
        s.maps.push_back(map);
    }
    if (!r["runs"] || !r["runs"].IsSequence()) f.Fail("runs", "missing (or not a list)");
    for (const YAML::Node& e : r["runs"]) {
        f.Map(e, "runs[]");
        ShardReport::Run run;
        run.name = f.Get<std::string>(e, "name", "runs[].");
        if (!IsFolderName(run.name)) {  // a run's name is its folder: never "../x"
            Refuse(path + ": run name '" + run.name + "' is not a folder name");
        }
        run.point = f.Get<int>(e, "point", "runs[].");
        if (run.point < 1 || run.point > s.points) {
            f.Fail("runs[].point", std::to_string(run.point) + " is not one of the " +
                                       std::to_string(s.points) + " points");
        }
        s.runs.push_back(run);
    }
    if (r["paper"]) s.paper = r["paper"];  // a missing key's node is invalid: not assigned
    return s;
}

RunEntry ReadRunEntry(const std::string& text, const std::string& path) {
    RunEntry e;
    e.json = text;
    if (!e.json.empty() && e.json.back() == '\n') e.json.pop_back();
    e.parsed = Parse(e.json, path, "a run entry of a spanbench.report/1");
    const Fields f(path);
    f.Map(e.parsed, "run");
    e.name = f.Get<std::string>(e.parsed, "name", "");
    if (!IsFolderName(e.name)) f.Fail("name", "'" + e.name + "' is not a folder name");
    e.point = f.Get<int>(e.parsed, "point", "");
    e.world_dir = f.Get<std::string>(e.parsed, "world_dir", "");
    e.map_dir = f.Get<std::string>(e.parsed, "map_dir", "");
    const YAML::Node methods = e.parsed["methods"];
    if (!methods || !methods.IsMap()) f.Fail("methods", "missing (or not an object)");
    for (const auto& kv : methods) {
        const std::string m = kv.first.IsScalar() ? kv.first.Scalar() : "";
        if (!config::Reader::IsId(m)) f.Fail("methods", "'" + m + "' is not a method's id");
        e.methods.push_back(m);
    }
    return e;
}

std::string InsideShard(const fs::path& shard, const std::string& rel, const fs::path& file,
                        const char* key) {
    const fs::path p = fs::path(rel).lexically_normal();
    bool inside = !rel.empty() && p.is_relative() && !p.empty() && *p.begin() != "..";
    if (inside) {
        std::error_code ec;
        const fs::path base = fs::weakly_canonical(fs::absolute(shard), ec);
        const fs::path real = fs::weakly_canonical(fs::absolute(shard / p), ec);
        auto b = base.begin(), r = real.begin();
        for (; b != base.end() && !b->empty(); ++b, ++r) {
            if (r == real.end() || *r != *b) {  // a link to a shorter path ends `real` first
                inside = false;
                break;
            }
        }
        inside = inside && !ec && real != base;
    }
    if (!inside) {
        Refuse(file.string() + ": " + key + " '" + rel + "' is not a folder inside its shard " +
               shard.string());
    }
    return p.string();
}

}  // namespace spanbench::loop
