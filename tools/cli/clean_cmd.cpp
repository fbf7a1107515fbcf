// spanbench clean DIR...: removes the stages killed runs left under DIR (".NAME.partial-PID"
// folders, "NAME.tmp-PID" files) whose process no longer runs. Every writer removes the stages
// of its own output at its next start; this finds them all, on demand.
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "args.hpp"
#include "commands.hpp"
#include "spanbench/common/atomic_file.hpp"
#include "spanbench/common/data_error.hpp"

namespace spanbench::cli {
namespace {

namespace fs = std::filesystem;

// The process id of a stage's name, -1 when `name` is not a stage.
long StageOf(const std::string& name) {
    for (const std::string marker : {".partial-", ".tmp-"}) {
        const std::size_t at = name.rfind(marker);
        if (at == std::string::npos || at == 0) continue;
        if (marker == ".partial-" && name[0] != '.') continue;  // ".NAME.partial-PID"
        const long pid = io::detail::StagePid(name, name.substr(0, at + marker.size()));
        if (pid > 0) return pid;
    }
    return -1;
}

std::uintmax_t Bytes(const fs::path& p) {
    std::error_code ec;
    if (!fs::is_directory(fs::symlink_status(p, ec))) {
        const std::uintmax_t n = fs::file_size(p, ec);
        return ec ? 0 : n;
    }
    std::uintmax_t total = 0;
    for (fs::recursive_directory_iterator it(p, ec), end; !ec && it != end; it.increment(ec)) {
        if (it->is_regular_file(ec)) total += it->file_size(ec);
    }
    return total;
}

}  // namespace

int RunClean(int argc, char** argv) {
    const Args args(argc, argv, {}, {"dry-run"}, SIZE_MAX);
    if (args.help()) {
        std::cout << "usage: spanbench clean DIR... [--dry-run]\n"
                     "Removes, under each DIR, the stages interrupted runs left: hidden\n"
                     ".NAME.partial-PID folders and NAME.tmp-PID files whose process no longer\n"
                     "runs (a running process's stage is kept). --dry-run only lists them.\n";
        return 0;
    }
    if (args.positional().empty()) throw UsageError("clean needs a directory");
    const bool dry = args.Has("dry-run");
    int removed = 0, kept = 0;
    std::uintmax_t bytes = 0;
    for (const std::string& dir : args.positional()) {
        std::error_code ec;
        if (!fs::is_directory(dir, ec)) throw io::DataError(dir, 0, "not a directory");
        std::vector<fs::path> stale;
        fs::recursive_directory_iterator it(dir, fs::directory_options::skip_permission_denied, ec);
        for (const fs::recursive_directory_iterator end; !ec && it != end; it.increment(ec)) {
            const long pid = StageOf(it->path().filename().string());
            if (pid <= 0) continue;
            it.disable_recursion_pending();  // a stage's contents are not looked into
            if (io::detail::ProcessAlive(pid)) {
                ++kept;
            } else {
                stale.push_back(it->path());
            }
        }
        if (ec) throw io::WriteError("cannot read " + dir + ": " + ec.message());
        for (const fs::path& p : stale) {
            const std::uintmax_t n = Bytes(p);
            if (!dry) {
                fs::remove_all(p, ec);
                if (ec) throw io::WriteError("cannot remove " + p.string() + ": " + ec.message());
            }
            std::printf("%s %s (%ju bytes)\n", dry ? "stale" : "removed", p.c_str(), n);
            ++removed;
            bytes += n;
        }
    }
    std::printf("clean: %s %d stale stage(s), %ju bytes; %d of running processes kept\n",
                dry ? "found" : "removed", removed, bytes, kept);
    return 0;
}

}  // namespace spanbench::cli
