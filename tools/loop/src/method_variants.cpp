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

// `python:module.Class`: a dotted path of Python identifiers after the prefix.
bool IsExternalTarget(const std::string& s) {
    const std::string prefix = kPythonMethodPrefix;
    if (s.rfind(prefix, 0) != 0 || s.size() == prefix.size() || s.size() > 200) return false;
    bool start = true;
    for (std::size_t i = prefix.size(); i < s.size(); ++i) {
        const char ch = s[i];
        const bool alpha = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || ch == '_';
        if (ch == '.') {
            if (start) return false;
            start = true;
        } else if (alpha || (!start && ch >= '0' && ch <= '9')) {
            start = false;
        } else {
            return false;
        }
    }
    return !start;
}

// An external method: its name is the class's unless the entry gives one.
ExternalMethod ReadExternal(const YAML::Node& item, config::Reader& r, const std::string& key) {
    ExternalMethod out;
    out.file = r.file();
    out.line = item.Mark().line + 1;
    auto check = [&out, &key](bool ok, const std::string& what) {
        if (!ok) throw config::ConfigError(out.file, out.line, key, what);
    };
    if (item.IsMap()) {
        config::Reader v(item, r.file(), key);
        v.Required("name", &out.name);
        v.Required("method", &out.target);
        v.Check(!v.Has("set"), "set", "absent for a Python method (it reads its own settings)");
        v.Finish();
    } else {
        out.target = item.Scalar();
        const std::size_t dot = out.target.rfind('.');
        out.name = out.target.substr(dot == std::string::npos ? 0 : dot + 1);
    }
    check(IsExternalTarget(out.target),
          "expected python:module.Class, a dotted Python path (" + out.target + ")");
    check(config::Reader::IsId(out.name),
          "a Python class name of at most 64 letters, digits and '_', or give {name, method} (" +
              out.name + ")");
    return out;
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
    c->external.clear();
    for (std::size_t i = 0; i < list.size(); ++i) {
        const YAML::Node item = list[i];
        std::string name;
        const std::string key = "methods[" + std::to_string(i) + "]";
        const YAML::Node method = item.IsMap() ? item["method"] : item;
        if (method && method.IsScalar() && method.Scalar().rfind(kPythonMethodPrefix, 0) == 0) {
            c->external.push_back(ReadExternal(item, r, key));
            name = c->external.back().name;
        } else if (item.IsMap()) {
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
