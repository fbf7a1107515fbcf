// Running the built spanbench binary on a corpus of bad inputs: the helpers every case uses.
#pragma once

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>

namespace spanbench::bad_input {

namespace fs = std::filesystem;

struct CliRun {
    int code = -1;  ///< exit code; -1 after a signal
    std::string output;
};

/// Runs a shell command, stdout and stderr together.
inline CliRun Shell(const std::string& command) {
    const std::string cmd = command + " 2>&1";
    CliRun r;
    FILE* p = popen(cmd.c_str(), "r");
    char buf[512];
    while (p && fgets(buf, sizeof(buf), p)) r.output += buf;
    const int status = p ? pclose(p) : -1;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

/// The built spanbench binary with `args`.
inline CliRun Cli(const std::string& args) {
    return Shell(std::string(SPANBENCH_CLI) + " " + args);
}

inline void Write(const fs::path& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

inline std::string Read(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

/// Exit 2 with exactly one line that holds every one of `needles` (file, line, key, option).
inline void ExpectRefused(const CliRun& r, std::initializer_list<std::string> needles) {
    EXPECT_EQ(r.code, 2) << r.output;
    const std::string text = r.output.substr(0, r.output.find_last_not_of('\n') + 1);
    EXPECT_EQ(text.find('\n'), std::string::npos) << "more than one line:\n" << r.output;
    for (const std::string& n : needles) {
        EXPECT_NE(r.output.find(n), std::string::npos) << "no '" << n << "' in: " << r.output;
    }
}

/// No output that looks complete at `out`, and no staging directory left beside it.
inline void ExpectNothingLeft(const fs::path& out) {
    EXPECT_FALSE(fs::exists(out / "meta.yaml")) << out;
    EXPECT_FALSE(fs::exists(out / "map.yaml")) << out;
    EXPECT_FALSE(fs::exists(out / "report.json")) << out;
    EXPECT_FALSE(fs::exists(out / "world.yaml")) << out;
    if (!fs::exists(out.parent_path())) return;
    for (const auto& e : fs::directory_iterator(out.parent_path())) {
        EXPECT_EQ(e.path().filename().string().find(".partial-"), std::string::npos) << e.path();
    }
}

/// Every regular file under `dir` by relative path, with its bytes.
inline std::map<std::string, std::string> Files(const fs::path& dir) {
    std::map<std::string, std::string> out;
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
        if (e.is_regular_file()) out[fs::relative(e.path(), dir).string()] = Read(e.path());
    }
    return out;
}

inline bool HasPartialSibling(const fs::path& dir) {
    for (const auto& e : fs::directory_iterator(dir.parent_path())) {
        if (e.path().filename().string().find(".partial-") != std::string::npos) return true;
    }
    return false;
}

/// Starts `spanbench ARGS` in the background; SIGKILLs it once a stage beside `out` exists.
/// Fails (without waiting further) when the command ends before it staged anything.
inline void KillWhileStaged(const fs::path& out, const std::string& args) {
    const std::string cmd = std::string(SPANBENCH_CLI) + " " + args;
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
        ::execl("/bin/sh", "sh", "-c", ("exec " + cmd + " >/dev/null 2>&1").c_str(), nullptr);
        ::_exit(127);
    }
    const auto t0 = std::chrono::steady_clock::now();
    int status = 0;
    bool ended = false;
    while (!HasPartialSibling(out) &&
           std::chrono::steady_clock::now() - t0 < std::chrono::seconds(120)) {
        if (::waitpid(pid, &status, WNOHANG) == pid) {
            ended = true;
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    EXPECT_TRUE(HasPartialSibling(out)) << args << (ended ? ": ended before staging" : "");
    if (ended) return;
    ::kill(pid, SIGKILL);
    ::waitpid(pid, &status, 0);
}

/// A per-process scratch directory, and a 3-tower world with a 3-frame recorded flight that
/// every test process shares (made once per build of the binary, under build/).
class Corpus : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        dir_ = fs::temp_directory_path() / ("spanbench_bad_input_" + std::to_string(::getpid()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
        const auto stamp = fs::last_write_time(SPANBENCH_CLI).time_since_epoch().count();
        shared_ = fs::path(SPANBENCH_CLI).parent_path().parent_path() / "bad_input_corpus" /
                  std::to_string(stamp);
        if (!fs::exists(shared_ / "flight" / "meta.yaml")) MakeShared();
        Write(dir_ / "tiny.yaml", Read(shared_ / "tiny.yaml"));
        fs::create_directory_symlink(shared_ / "world", dir_ / "world");
        fs::create_directory_symlink(shared_ / "flight", dir_ / "flight");
    }
    static void MakeShared() {
        const fs::path stage = shared_.string() + ".tmp-" + std::to_string(::getpid());
        fs::remove_all(stage);
        fs::create_directories(stage);
        Write(stage / "tiny.yaml",
              "name: tiny\ntowers: 3\nspan_m: 150\nspan_variation_m: 0\n"
              "terrain: {cell_m: 8, margin_m: 40}\ntrees: {count: 0}\n");
        // Recordings name their world by absolute path: fly against the final name. Test
        // processes started together make the same world there: --force lets one replace
        // another's.
        const CliRun w = Cli("world --config " + (stage / "tiny.yaml").string() +
                             " --force --out " + (shared_ / "world").string());
        ASSERT_EQ(w.code, 0) << w.output;
        const CliRun f = Cli("fly --world " + (shared_ / "world").string() +
                             " --flight configs/flights/inspect.yaml --frames 3 --out " +
                             (stage / "flight").string());
        ASSERT_EQ(f.code, 0) << f.output;
        std::error_code ec;
        fs::copy_file(stage / "tiny.yaml", shared_ / "tiny.yaml",
                      fs::copy_options::overwrite_existing, ec);
        fs::rename(stage / "flight", shared_ / "flight", ec);  // another process may have won
        fs::remove_all(stage);
    }
    static void TearDownTestSuite() { fs::remove_all(dir_); }  // leaves the shared corpus
    static std::string Path(const std::string& name) { return (dir_ / name).string(); }
    static std::string Fly(const std::string& out, const std::string& extra) {
        return "fly --world " + Path("world") + " --flight configs/flights/inspect.yaml --out " +
               out + " " + extra;
    }
    /// A copy of the recorded flight to corrupt.
    static std::string CopyFlight(const std::string& name) {
        fs::remove_all(dir_ / name);
        fs::copy(shared_ / "flight", dir_ / name, fs::copy_options::recursive);
        return Path(name);
    }
    static fs::path dir_, shared_;
};
inline fs::path Corpus::dir_;
inline fs::path Corpus::shared_;

}  // namespace spanbench::bad_input
