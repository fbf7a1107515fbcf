#include "args.hpp"

#include <tbb/info.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace spanbench::cli {

Args::Args(int argc, char** argv, const std::vector<std::string>& options,
           const std::vector<std::string>& flags) {
    auto contains = [](const std::vector<std::string>& v, const std::string& s) {
        return std::find(v.begin(), v.end(), s) != v.end();
    };
    for (int i = 0; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--help" || arg == "-h") {
            help_ = true;
        } else if (arg.rfind("--", 0) == 0) {
            std::string name = arg.substr(2);
            std::string value;
            const auto eq = name.find('=');
            const bool inline_value = eq != std::string::npos;
            if (inline_value) {
                value = name.substr(eq + 1);
                name = name.substr(0, eq);
            }
            if (contains(flags, name) && !inline_value) {
                values_.emplace(name, "1");
            } else if (contains(options, name)) {
                if (!inline_value) {
                    if (i + 1 >= argc) throw UsageError("option --" + name + " needs a value");
                    value = argv[++i];
                }
                values_.emplace(name, value);
            } else {
                throw UsageError("unknown option --" + name);
            }
        } else {
            positional_.push_back(arg);
        }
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

int Args::GetInt(const std::string& name, int fallback) const {
    if (!Has(name)) return fallback;
    const std::string v = Get(name, "");
    try {
        std::size_t used = 0;
        const int x = std::stoi(v, &used);
        if (used == v.size()) return x;
    } catch (const std::exception&) {
    }
    throw UsageError("option --" + name + " expects an integer, got '" + v + "'");
}

double Args::GetDouble(const std::string& name, double fallback) const {
    if (!Has(name)) return fallback;
    const std::string v = Get(name, "");
    try {
        std::size_t used = 0;
        const double x = std::stod(v, &used);
        if (used == v.size()) return x;
    } catch (const std::exception&) {
    }
    throw UsageError("option --" + name + " expects a number, got '" + v + "'");
}

std::vector<std::string> Args::GetAll(const std::string& name) const {
    std::vector<std::string> out;
    auto range = values_.equal_range(name);
    for (auto it = range.first; it != range.second; ++it) out.push_back(it->second);
    return out;
}

namespace {

int ThreadsOf(const Args& args) {
    const int n = args.GetInt("threads", tbb::info::default_concurrency());
    if (n < 1) throw UsageError("--threads must be >= 1");
    return n;
}

}  // namespace

ThreadLimit::ThreadLimit(const Args& args)
    : threads_(ThreadsOf(args)),
      control_(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads_)) {}

std::function<void(int, int)> ProgressBar(const std::string& what) {
    if (!::isatty(STDERR_FILENO)) return {};
    return [what](int done, int total) {
        const int width = 40;
        const int filled = total > 0 ? width * done / total : width;
        std::fprintf(stderr, "\r  %s [%.*s%*s] %d/%d", what.c_str(), filled,
                     "########################################", width - filled, "", done, total);
        if (done == total) std::fprintf(stderr, "\n");
    };
}

}  // namespace spanbench::cli
