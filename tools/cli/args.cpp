#include "args.hpp"

#include <tbb/info.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "spanbench/common/atomic_file.hpp"
#include "spanbench/loop/progress.hpp"

namespace spanbench::cli {

Args::Args(int argc, char** argv, const std::vector<std::string>& options,
           const std::vector<std::string>& flags, std::size_t max_positional) {
    auto contains = [](const std::vector<std::string>& v, const std::string& s) {
        return std::find(v.begin(), v.end(), s) != v.end();
    };
    for (int i = 0; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--help" || arg == "-h") {
            help_ = true;
            continue;
        }
        if (arg.rfind("--", 0) != 0 && positional_.size() < max_positional) {
            positional_.push_back(arg);
            continue;
        }
        if (arg.rfind("--", 0) != 0 || arg.size() == 2) {
            throw UsageError("unexpected argument '" + arg + "' (options are --name value)");
        }
        std::string name = arg.substr(2);
        std::string value;
        const auto eq = name.find('=');
        const bool inline_value = eq != std::string::npos;
        if (inline_value) {
            value = name.substr(eq + 1);
            name = name.substr(0, eq);
        }
        const bool repeatable = contains(options, name + "*");
        if (contains(flags, name) && !inline_value) {
            value = "1";
        } else if (contains(options, name) || repeatable) {
            if (!inline_value) {
                if (i + 1 >= argc) throw UsageError("option --" + name + " needs a value");
                value = argv[++i];
            }
        } else {
            throw UsageError("unknown option --" + name);
        }
        if (values_.count(name) && !repeatable) {
            throw UsageError("option --" + name + " given more than once");
        }
        values_.emplace(name, value);
    }
}

std::string Args::Get(const std::string& name, const std::string& fallback) const {
    auto it = values_.find(name);
    return it == values_.end() ? fallback : it->second;
}

std::string Args::Require(const std::string& name) const {
    auto it = values_.find(name);
    if (it == values_.end()) throw UsageError("missing required option --" + name);
    return it->second;
}

int Args::GetInt(const std::string& name, int fallback, int lo, int hi) const {
    if (!Has(name)) return fallback;
    const std::string v = Get(name, "");
    long long x = 0;
    try {
        std::size_t used = 0;
        x = std::stoll(v, &used);
        if (used != v.size()) throw std::invalid_argument(v);
    } catch (const std::exception&) {
        throw UsageError("option --" + name + " expects an integer, got '" + v + "'");
    }
    if (x < lo || x > hi) {
        throw UsageError("option --" + name + " must be in [" + std::to_string(lo) + ", " +
                         std::to_string(hi) + "], got " + v);
    }
    return static_cast<int>(x);
}

double Args::GetDouble(const std::string& name, double fallback, double lo, double hi) const {
    if (!Has(name)) return fallback;
    const std::string v = Get(name, "");
    double x = 0.0;
    try {
        std::size_t used = 0;
        x = std::stod(v, &used);
        if (used != v.size()) throw std::invalid_argument(v);
    } catch (const std::exception&) {
        throw UsageError("option --" + name + " expects a number, got '" + v + "'");
    }
    if (!std::isfinite(x)) throw UsageError("option --" + name + " must be finite, got " + v);
    if (x < lo || x > hi) {
        std::ostringstream range;
        range << "[" << lo << ", " << hi << "]";
        throw UsageError("option --" + name + " must be in " + range.str() + ", got " + v);
    }
    return x;
}

std::uint64_t Args::GetSeed(const std::string& name, std::uint64_t fallback) const {
    if (!Has(name)) return fallback;
    const std::string v = Get(name, "");
    try {
        std::size_t used = 0;
        if (!v.empty() && std::isdigit(static_cast<unsigned char>(v[0]))) {
            const unsigned long long x = std::stoull(v, &used);
            if (used == v.size()) return x;
        }
    } catch (const std::exception&) {
    }
    throw UsageError("option --" + name + " expects a non-negative integer seed, got '" + v + "'");
}

std::vector<std::string> Args::GetAll(const std::string& name) const {
    std::vector<std::string> out;
    auto range = values_.equal_range(name);
    for (auto it = range.first; it != range.second; ++it) out.push_back(it->second);
    return out;
}

namespace {

int ThreadsOf(const Args& args) {
    return args.GetInt("threads", tbb::info::default_concurrency(), 1, 256);
}

}  // namespace

void RefuseOutputOverInputs(const Args& args, const std::string& output,
                            const std::vector<std::string>& inputs) {
    if (!args.Has(output)) return;
    const std::string out = args.Get(output, "");
    for (const std::string& option : inputs) {
        const std::vector<std::string> paths =
            option.empty() ? args.positional() : args.GetAll(option);
        for (const std::string& in : paths) {
            io::RequireNotInput(out, in, option.empty() ? "argument" : "--" + option);
        }
    }
}

ThreadLimit::ThreadLimit(const Args& args)
    : threads_(ThreadsOf(args)),
      control_(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads_)) {}

std::function<void(int, int)> ProgressBar(const std::string& what) {
    return loop::StderrProgress(what);
}

}  // namespace spanbench::cli
