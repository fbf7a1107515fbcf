#include "spanbench/loop/progress.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <memory>

namespace spanbench::loop {
namespace {

double SteadySeconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

// "95 s", "12 min", "1.5 h".
std::string Duration(double s) {
    char buf[32];
    if (s < 100.0) {
        std::snprintf(buf, sizeof(buf), "%.0f s", s);
    } else if (s < 6000.0) {
        std::snprintf(buf, sizeof(buf), "%.0f min", s / 60.0);
    } else {
        std::snprintf(buf, sizeof(buf), "%.1f h", s / 3600.0);
    }
    return buf;
}

}  // namespace

std::function<void(int, int)> MakeProgress(const std::string& what, std::FILE* out, bool terminal,
                                           Clock now, double quiet_s) {
    if (!now) now = SteadySeconds;
    struct State {
        double t0 = -1.0;
        int tenth = 0;  // lines written (line mode)
    };
    auto state = std::make_shared<State>();
    return [=](int done, int total) {
        const double t = now();
        if (state->t0 < 0.0) state->t0 = t;
        const double elapsed = t - state->t0;
        const double left = done > 0 ? elapsed * (total - done) / done : 0.0;
        const std::string times =
            "elapsed " + Duration(elapsed) + (done < total ? ", left " + Duration(left) : "");
        if (terminal) {
            const int width = 30;
            const int filled = total > 0 ? width * done / total : width;
            std::fprintf(out, "\r  %s [%.*s%*s] %d/%d  %s   ", what.c_str(), filled,
                         "##############################", width - filled, "", done, total,
                         times.c_str());
            if (done >= total) std::fputc('\n', out);
        } else {
            const int tenth = total > 0 ? 10 * done / total : 10;
            if (tenth <= state->tenth || elapsed < quiet_s) return;
            state->tenth = tenth;
            std::fprintf(out, "  %s %d/%d (%d %%), %s\n", what.c_str(), done, total, 10 * tenth,
                         times.c_str());
        }
        std::fflush(out);
    };
}

std::function<void(int, int)> StderrProgress(const std::string& what) {
    return MakeProgress(what, stderr, ::isatty(STDERR_FILENO) != 0);
}

}  // namespace spanbench::loop
