// Safe file output. WriteAtomically writes "<path>.tmp-<pid>" beside <path> and renames it into
// place, so a reader never sees a half-written file; every write is checked (a full disk is a
// WriteError naming the path). StagedDir builds an output directory in a hidden sibling and
// swaps it into place only when complete, so a failed or interrupted re-run leaves a finished
// output as it was. Neither ever replaces a device, a FIFO or a symbolic link (nor writes
// through one), and each removes the stages a killed earlier process left beside the output.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "spanbench/common/data_error.hpp"
#include "spanbench/common/output_claims.hpp"

namespace spanbench::io {

/// An output that could not be written (full disk, no permission, a device, FIFO or symbolic
/// link where the output would go): the CLI exits 3 with it. The message names the path.
class WriteError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

namespace detail {
inline std::string Errno() { return errno ? std::strerror(errno) : "write failed"; }

/// Why `path` must not be replaced by an output (empty: it may). Not followed: a symbolic link
/// is refused as such, whatever it points to.
inline std::string NotReplaceable(const std::filesystem::path& path, bool want_directory) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::file_status st = fs::symlink_status(path, ec);
    if (ec || !fs::exists(st)) return "";
    if (fs::is_symlink(st)) return "is a symbolic link; refusing to write through or replace it";
    if (fs::is_character_file(st) || fs::is_block_file(st)) {
        return "is a device; refusing to write to or replace it";
    }
    if (fs::is_fifo(st)) return "is a FIFO; refusing to write to or replace it";
    if (fs::is_socket(st)) return "is a socket; refusing to replace it";
    if (!want_directory && fs::is_directory(st)) return "is a directory";
    return "";
}

/// The process id a stage name "<prefix><pid>[.anything]" carries, or -1.
inline long StagePid(const std::string& name, const std::string& prefix) {
    if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) return -1;
    std::size_t i = prefix.size();
    long pid = 0;
    for (; i < name.size() && name[i] >= '0' && name[i] <= '9'; ++i) {
        if (pid > 1L << 40) return -1;
        pid = pid * 10 + (name[i] - '0');
    }
    if (i == prefix.size() || (i < name.size() && name[i] != '.')) return -1;
    return pid;
}

/// Whether process `pid` still runs (EPERM: it does, as another user's).
inline bool ProcessAlive(long pid) {
    if (pid <= 0) return false;
    if (pid == static_cast<long>(::getpid())) return true;
    return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

/// The stage folders this process is building: nothing but its own files is in them, so the
/// thousands of files a recording writes there need no look for stale stages.
class OwnStages {
  public:
    static void Add(const std::filesystem::path& stage) {
        const std::lock_guard<std::mutex> lock(Mutex());
        Stages().push_back(stage.string());
    }
    static void Remove(const std::filesystem::path& stage) {
        const std::lock_guard<std::mutex> lock(Mutex());
        auto& v = Stages();
        v.erase(std::remove(v.begin(), v.end(), stage.string()), v.end());
    }
    static bool Holds(const std::filesystem::path& dir) {
        const std::string d = dir.string();
        const std::lock_guard<std::mutex> lock(Mutex());
        for (const std::string& s : Stages()) {
            if (d.compare(0, s.size(), s) == 0 && (d.size() == s.size() || d[s.size()] == '/')) {
                return true;
            }
        }
        return false;
    }

  private:
    static std::mutex& Mutex() {
        static std::mutex m;
        return m;
    }
    static std::vector<std::string>& Stages() {
        static std::vector<std::string> v;
        return v;
    }
};

/// Removes the stages "<prefix><pid>..." in `dir` that a process no longer running left (a
/// killed earlier run of the same output); a live process's stage is left alone.
inline void RemoveStaleStages(const std::filesystem::path& dir, const std::string& prefix) {
    namespace fs = std::filesystem;
    if (OwnStages::Holds(dir)) return;
    std::error_code ec;
    fs::directory_iterator it(dir.empty() ? fs::path(".") : dir, ec), end;
    std::vector<fs::path> stale;
    for (; !ec && it != end; it.increment(ec)) {
        const long pid = StagePid(it->path().filename().string(), prefix);
        if (pid > 0 && !ProcessAlive(pid)) stale.push_back(it->path());
    }
    for (const fs::path& p : stale) fs::remove_all(p, ec);
}

/// rename(2) that never replaces anything but what `may_replace` allows: onto a path that does
/// not exist (RENAME_NOREPLACE, so nothing appearing meanwhile is replaced), or onto a regular
/// file or directory that OutputClaims lets it replace. Returns an error text, empty on success;
/// a claimed output without leave to replace it is a DataError.
inline std::string RenameInto(const std::filesystem::path& from, const std::filesystem::path& to,
                              bool want_directory) {
    for (int attempt = 0; attempt < 2; ++attempt) {
        const std::string why = NotReplaceable(to, want_directory);
        if (!why.empty()) return why;
        std::error_code ec;
        if (!std::filesystem::exists(std::filesystem::symlink_status(to, ec))) {
            if (::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), RENAME_NOREPLACE) == 0) {
                return "";
            }
            if (errno == EEXIST) continue;  // appeared meanwhile: check it again
            if (errno != EINVAL && errno != ENOSYS) return Errno();
        }
        OutputClaims::Check(to);  // a claimed output is replaced only with leave (--force)
        if (::rename(from.c_str(), to.c_str()) == 0) return "";
        return Errno();
    }
    return "appeared while it was written";
}
}  // namespace detail

/// Throws WriteError when `path` cannot receive a file output: a directory, a device, a FIFO,
/// a socket or a symbolic link. Nothing there, or a regular file, is fine.
inline void RequireFileOutput(const std::string& path) {
    const std::string why = detail::NotReplaceable(path, false);
    if (!why.empty()) throw WriteError("cannot write " + path + ": " + why);
}

/// Throws DataError when an output at `out` would replace the input `input` of the same
/// command, an existing file inside it, or a folder that holds it (`export --out
/// FLIGHT/groundtruth.tum`, `localize --flight OUT/flight --out OUT`). `option` names the input
/// in the message ("--flight").
inline void RequireNotInput(const std::string& out, const std::string& input,
                            const std::string& option) {
    namespace fs = std::filesystem;
    if (out.empty() || input.empty()) return;
    std::error_code ec;
    const fs::path o = fs::weakly_canonical(fs::absolute(out, ec), ec);
    if (ec) return;
    const fs::path i = fs::weakly_canonical(fs::absolute(input, ec), ec);
    if (ec) return;
    auto inside = [](const fs::path& a, const fs::path& b) {  // a within b (or equal)
        auto ia = a.begin(), ib = b.begin();
        for (; ib != b.end() && !ib->empty(); ++ia, ++ib) {
            if (ia == a.end() || *ia != *ib) return false;
        }
        return true;
    };
    std::string how;
    if (o == i) {
        how = "is";
    } else if (inside(o, i) && fs::is_regular_file(fs::symlink_status(out, ec))) {
        how = "is a file of";
    } else if (inside(i, o)) {
        how = "holds";
    }
    if (how.empty()) return;
    throw DataError(out, 0,
                    how + " the input " + option + " " + input +
                        " of this command; refusing to replace an input");
}

/// The stage of a file output: "<path>.tmp-<pid>" (`suffix` appended, e.g. ".avi" for a writer
/// that picks its format by extension), after RequireFileOutput and with stale stages of the
/// same path removed.
inline std::string FileStage(const std::string& path, const std::string& suffix = "") {
    namespace fs = std::filesystem;
    RequireFileOutput(path);
    OutputClaims::Check(path);
    const fs::path p(path);
    detail::RemoveStaleStages(p.parent_path(), p.filename().string() + ".tmp-");
    return path + ".tmp-" + std::to_string(::getpid()) + suffix;
}

/// Moves a complete stage from FileStage into place (see detail::RenameInto); removes the stage
/// and throws WriteError when it cannot.
inline void CommitFileStage(const std::string& stage, const std::string& path) {
    std::error_code ec;
    std::string why;
    try {
        why = detail::RenameInto(stage, path, false);
    } catch (...) {
        std::filesystem::remove(stage, ec);
        throw;
    }
    if (why.empty()) return;
    std::filesystem::remove(stage, ec);
    throw WriteError("cannot write " + path + ": " + why);
}

/// Calls `write(stream)` on a stage beside `path` and moves it into place when it succeeded.
/// A `path` that is a device, FIFO or symbolic link is refused (WriteError), never written.
inline void WriteAtomically(const std::string& path,
                            const std::function<void(std::ostream&)>& write, bool binary = false) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const std::string tmp = FileStage(path);
    const auto mode = binary ? std::ios::binary | std::ios::out : std::ios::out;
    errno = 0;
    std::ofstream out(tmp, mode);
    if (!out) throw WriteError("cannot write " + path + ": " + detail::Errno());
    std::string failure;
    try {
        write(out);
        out.flush();
        if (!out) failure = detail::Errno();
        out.close();
        if (failure.empty() && out.fail()) failure = detail::Errno();
    } catch (...) {
        out.close();
        fs::remove(tmp, ec);
        throw;
    }
    if (!failure.empty()) {
        fs::remove(tmp, ec);
        throw WriteError("cannot write " + path + ": " + failure);
    }
    CommitFileStage(tmp, path);
}

inline void WriteTextAtomically(const std::string& path, const std::string& text) {
    WriteAtomically(path, [&](std::ostream& out) { out << text; });
}

/// An output directory built in a hidden sibling ".<name>.partial-<pid>" and renamed to its
/// final name by Commit(). Destroyed uncommitted (an error), it removes the sibling and leaves
/// any earlier output untouched. An existing `final_dir` is replaced only when it is empty or
/// holds `marker` (the file that makes it an output of this kind) and, when it is a claimed
/// output (OutputClaims), the claim lets it be replaced; anything else is refused so a mistyped
/// --out never deletes a user's directory, and a device, FIFO or symbolic link is a WriteError.
/// Stages that killed earlier processes left for the same output are removed.
class StagedDir {
  public:
    /// `keep` copies the existing output's files into the stage first (outputs that collect
    /// several runs, e.g. one estimate per method).
    StagedDir(const std::string& final_dir, const std::string& marker, bool keep = false)
        : final_(std::filesystem::path(final_dir).lexically_normal()) {
        namespace fs = std::filesystem;
        if (final_.filename().empty()) final_ = final_.parent_path();
        std::error_code ec;
        const std::string why = detail::NotReplaceable(final_, true);
        if (!why.empty()) throw WriteError("cannot write " + final_.string() + ": " + why);
        if (fs::exists(final_, ec)) {
            if (!fs::is_directory(final_, ec)) {
                throw DataError(final_.string(), 0, "exists and is not a directory");
            }
            if (!fs::is_empty(final_, ec) && !fs::exists(final_ / marker, ec)) {
                throw DataError(final_.string(), 0,
                                "exists and is not a spanbench output (no " + marker +
                                    "); refusing to replace it");
            }
            OutputClaims::Check(final_);
        }
        const fs::path parent = final_.has_parent_path() ? final_.parent_path() : fs::path(".");
        fs::create_directories(parent, ec);
        const std::string prefix = "." + final_.filename().string() + ".partial-";
        detail::RemoveStaleStages(parent, prefix);
        stage_ = parent / (prefix + std::to_string(::getpid()));
        fs::remove_all(stage_, ec);
        if (!fs::create_directories(stage_, ec)) {
            throw WriteError("cannot create " + stage_.string() + ": " + ec.message());
        }
        detail::OwnStages::Add(stage_);
        if (keep && fs::is_directory(final_, ec)) {
            fs::copy(final_, stage_, fs::copy_options::recursive, ec);
            if (ec) throw WriteError("cannot copy " + final_.string() + ": " + ec.message());
        }
    }
    StagedDir(const StagedDir&) = delete;
    StagedDir& operator=(const StagedDir&) = delete;
    ~StagedDir() {
        std::error_code ec;
        detail::OwnStages::Remove(stage_);
        if (!committed_) std::filesystem::remove_all(stage_, ec);
    }

    /// Where to write the output.
    std::string path() const { return stage_.string(); }
    const std::filesystem::path& final_path() const { return final_; }

    /// Swaps the stage into place (atomically when the kernel can), then removes the old one.
    /// What appeared at the final path meanwhile is checked again, never blindly replaced.
    void Commit() {
        namespace fs = std::filesystem;
        std::error_code ec;
        const std::string why = detail::NotReplaceable(final_, true);
        if (!why.empty()) throw WriteError("cannot write " + final_.string() + ": " + why);
        const bool exists = fs::exists(fs::symlink_status(final_, ec));
        if (exists) OutputClaims::Check(final_);  // replaced only with leave (--force)
        if (!exists) {
            const std::string failed = detail::RenameInto(stage_, final_, true);
            if (!failed.empty()) {
                throw WriteError("cannot move " + stage_.string() + " to " + final_.string() +
                                 ": " + failed);
            }
        } else if (::renameat2(AT_FDCWD, stage_.c_str(), AT_FDCWD, final_.c_str(),
                               RENAME_EXCHANGE) == 0) {
            // stage_ now holds the old output.
        } else {
            const fs::path old = stage_.string() + ".old";
            fs::rename(final_, old, ec);
            if (!ec) fs::rename(stage_, final_, ec);
            if (ec) throw WriteError("cannot move " + stage_.string() + " to " + final_.string());
            fs::remove_all(old, ec);
        }
        committed_ = true;
        detail::OwnStages::Remove(stage_);
        fs::remove_all(stage_, ec);  // the old output, swapped out
    }

  private:
    std::filesystem::path final_, stage_;
    bool committed_ = false;
};

}  // namespace spanbench::io
