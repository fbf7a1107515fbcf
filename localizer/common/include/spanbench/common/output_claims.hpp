// The outputs a command line names (its --out): an existing, non-empty path there is replaced
// only when the command allows it (`--force` onto an earlier output of the same kind, or a verb's
// own rule such as the demo replacing its earlier demo). The CLI claims each output before
// anything is written; every commit of a file or folder output (atomic_file.hpp) checks the claim
// again, so an output that appeared meanwhile is not replaced either. A path nobody claimed (a
// library caller's output, a file inside a stage) keeps the writers' own rules.
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <utility>

#include "spanbench/common/data_error.hpp"

namespace spanbench::io {

/// The refusal of an existing output without --force (exit 2, after the path).
inline const char* const kPassForce = "exists; pass --force to replace it";

class OutputClaims {
  public:
    /// Why an existing, non-empty path may not be replaced by a claimed output ("" when it may).
    using Refusal = std::function<std::string(const std::filesystem::path&)>;

    /// Claims `path` for this process: `refusal` judges what is there when the output is
    /// moved into place (an earlier output of the same kind with --force, or nothing).
    static void ClaimJudged(const std::filesystem::path& path, Refusal refusal) {
        const std::lock_guard<std::mutex> lock(Mutex());
        Claims()[Key(path)] = std::move(refusal);
    }
    /// Claims `path`, replaceable or not (kPassForce) whatever is there.
    static void Claim(const std::filesystem::path& path, bool may_replace) {
        ClaimJudged(path, [may_replace](const std::filesystem::path&) {
            return std::string(may_replace ? "" : kPassForce);
        });
    }

    /// Throws DataError ("PATH: exists; pass --force to replace it", or the claim's own
    /// refusal) when `path` is claimed and holds something its claim does not let it replace;
    /// an empty file or folder loses nothing and may always be replaced.
    static void Check(const std::filesystem::path& path) {
        Refusal refusal;
        {
            const std::lock_guard<std::mutex> lock(Mutex());
            const auto it = Claims().find(Key(path));
            if (it == Claims().end()) return;
            refusal = it->second;
        }
        if (IsEmptyOrAbsent(path)) return;
        const std::string why = refusal(path);
        if (!why.empty()) throw DataError(path.string(), 0, why);
    }

    /// Nothing there, an empty regular file or an empty folder (not followed: a symbolic link
    /// is something).
    static bool IsEmptyOrAbsent(const std::filesystem::path& path) {
        namespace fs = std::filesystem;
        std::error_code ec;
        const fs::file_status st = fs::symlink_status(path, ec);
        if (ec || !fs::exists(st)) return true;
        if (fs::is_regular_file(st)) return fs::file_size(path, ec) == 0 && !ec;
        if (fs::is_directory(st)) return fs::is_empty(path, ec) && !ec;
        return false;
    }

    /// Forgets every claim (tests).
    static void Clear() {
        const std::lock_guard<std::mutex> lock(Mutex());
        Claims().clear();
    }

  private:
    /// One spelling per path: absolute, normalised, without a trailing '/', the folder it is in
    /// resolved (so `out/x`, `./out/x/` and a path through a linked folder are one claim).
    static std::string Key(const std::filesystem::path& path) {
        namespace fs = std::filesystem;
        std::error_code ec;
        fs::path p = fs::absolute(path, ec).lexically_normal();
        if (p.filename().empty()) p = p.parent_path();
        const fs::path parent = fs::weakly_canonical(p.parent_path(), ec);
        return ((ec ? p.parent_path() : parent) / p.filename()).string();
    }
    static std::mutex& Mutex() {
        static std::mutex m;
        return m;
    }
    static std::map<std::string, Refusal>& Claims() {
        static std::map<std::string, Refusal> claims;
        return claims;
    }
};

}  // namespace spanbench::io
