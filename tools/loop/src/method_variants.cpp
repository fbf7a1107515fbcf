// Variants of the built-in methods (ablations): a method under another name with some of its
// config's keys set otherwise, validated when the experiment is read, before anything runs.
#include "method_variants.hpp"

#include <algorithm>
#include <filesystem>

#include "spanbench/localizer/config_yaml.hpp"
#include "spanbench/localizer/localizer.hpp"

namespace spanbench::loop {
namespace {

// `over` merged into `base` key by key: mappings recursively, anything else replaced. The
// replacing nodes are the experiment's own, so an error in them names its file's lines.
void Merge(YAML::Node base, const YAML::Node& over) {
    for (const auto& kv : over) {
        const std::string key = kv.first.Scalar();
        const YAML::Node& lookup = base;  // const: operator[] must not insert the key
        const YAML::Node into = lookup[key];
        if (!into) {
            base.force_insert(kv.first, kv.second);  // the experiment's key, with its line
        } else if (kv.second.IsMap() && into.IsMap()) {
            Merge(into, kv.second);
        } else {
            base[key] = kv.second;
        }
    }
}

MethodVariant ReadVariant(config::Reader& v, const std::string& configs) {
    MethodVariant out;
    v.Required("name", &out.name);
    v.Required("method", &out.method);
    const std::vector<std::string> known = localizer::LocalizerNames();
    v.Check(std::find(known.begin(), known.end(), out.method) != known.end(), "method",
            "a built-in method (csm, imu_csm, ndt, gicp, secant, secant_plus, lio)");
    const std::string base_file = configs + "/" + out.method + ".yaml";
    v.Check(std::filesystem::is_regular_file(base_file), "method",
            "a method with a config file (not found: " + base_file + ")");
    config::Reader set = v.Child("set");
    v.Finish();
    YAML::Node merged = config::Reader::FromFile(base_file).node();
    Merge(merged, set.node());
    config::Reader r(merged, v.file(), "");
    out.config = localizer::LoadMethodConfig(out.method, r);
    return out;
}

}  // namespace

void ReadMethods(config::Reader& r, ExperimentConfig* c) {
    YAML::Node list;
    r.Optional("methods", &list);
    r.Check(list.IsSequence() && list.size() > 0, "methods",
            "a non-empty list of method names and {name, method, set} variants");
    c->methods.clear();
    c->variants.clear();
    for (std::size_t i = 0; i < list.size(); ++i) {
        const YAML::Node item = list[i];
        std::string name;
        if (item.IsMap()) {
            config::Reader v(item, r.file(), "methods[" + std::to_string(i) + "]");
            c->variants.push_back(ReadVariant(v, c->localizer_configs));
            name = c->variants.back().name;
        } else {
            r.Check(item.IsScalar() && config::Reader::IsId(item.Scalar()), "methods",
                    "method names (ids) and {name, method, set} variants");
            name = item.Scalar();
        }
        r.Check(std::find(c->methods.begin(), c->methods.end(), name) == c->methods.end(),
                "methods", "distinct names (" + name + " twice)");
        c->methods.push_back(name);
    }
}

}  // namespace spanbench::loop
