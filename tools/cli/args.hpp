// Strict command-line parsing for the spanbench subcommands: "--key value" options, "--flag"
// switches, options marked repeatable ("estimate*"). Unknown options, stray positional
// arguments, a non-repeatable option given twice and out-of-range values throw UsageError
// naming the option (exit code 2).
#pragma once

#include <tbb/global_control.h>

#include <cfloat>
#include <climits>
#include <cstdint>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace spanbench::cli {

class UsageError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

class Args {
  public:
    /// `options` take a value (a trailing '*' makes one repeatable), `flags` do not; up to
    /// `max_positional` plain arguments are kept in positional(); anything else is a usage error.
    Args(int argc, char** argv, const std::vector<std::string>& options,
         const std::vector<std::string>& flags, std::size_t max_positional = 0);

    bool Has(const std::string& name) const { return values_.count(name) > 0; }
    std::string Get(const std::string& name, const std::string& fallback) const;
    std::string Require(const std::string& name) const;
    /// The value as an integer in [lo, hi]; `fallback` when absent.
    int GetInt(const std::string& name, int fallback, int lo = INT_MIN, int hi = INT_MAX) const;
    /// A finite number in [lo, hi]; `fallback` when absent.
    double GetDouble(const std::string& name, double fallback, double lo = -DBL_MAX,
                     double hi = DBL_MAX) const;
    /// A seed: a non-negative integer (not wrapped into 2^64 - 1 as "-1" would be).
    std::uint64_t GetSeed(const std::string& name, std::uint64_t fallback) const;
    /// All values of a repeatable option, in order.
    std::vector<std::string> GetAll(const std::string& name) const;
    const std::vector<std::string>& positional() const { return positional_; }
    bool help() const { return help_; }

  private:
    std::multimap<std::string, std::string> values_;
    std::vector<std::string> positional_;
    bool help_ = false;
};

/// Refuses an output that would replace an input of the same command: the path given to
/// option `output` must not be, hold, or be a file inside a path given to one of `inputs`
/// (options; "" stands for the positional arguments). An io::DataError (exit 2) naming both.
void RefuseOutputOverInputs(const Args& args, const std::string& output,
                            const std::vector<std::string>& inputs);

/// --threads N (default: every core), in [1, 256], and the TBB limit it sets while this object
/// lives.
class ThreadLimit {
  public:
    explicit ThreadLimit(const Args& args);
    int threads() const { return threads_; }

  private:
    int threads_;
    tbb::global_control control_;
};

/// Progress on stderr: a bar with the time left on a terminal, a line per tenth otherwise.
std::function<void(int done, int total)> ProgressBar(const std::string& what);

}  // namespace spanbench::cli
