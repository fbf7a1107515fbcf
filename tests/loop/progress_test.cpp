// Progress off a terminal: one line per tenth with the elapsed time and the time left at the
// rate so far; on a terminal one bar redrawn in place.
#include "spanbench/loop/progress.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>

namespace spanbench::loop {
namespace {

std::string Drain(std::FILE* f) {
    std::rewind(f);
    std::string s;
    for (int c = std::fgetc(f); c != EOF; c = std::fgetc(f)) s.push_back(char(c));
    return s;
}

TEST(Progress, OneLinePerTenthWithTheTimeLeft) {
    std::FILE* f = std::tmpfile();
    ASSERT_NE(f, nullptr);
    double t = 0.0;
    const auto report = MakeProgress(
        "fly", f, false, [&t] { return t; }, 0.0);
    for (int k = 1; k <= 200; ++k) {
        t = 0.5 * k;  // 0.5 s a step, the first at 0.5 s
        report(k, 200);
    }
    const std::string out = Drain(f);
    std::fclose(f);
    EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 10) << out;
    // At 20 of 200 (the first tenth): 9.5 s elapsed since the first report, 20 -> 200 at that
    // rate leaves 85.5 s.
    EXPECT_NE(out.find("  fly 20/200 (10 %), elapsed 10 s, left 86 s\n"), std::string::npos) << out;
    EXPECT_NE(out.find("  fly 200/200 (100 %), elapsed"), std::string::npos) << out;
    EXPECT_EQ(out.find('\r'), std::string::npos);
}

// A step quicker than quiet_s says nothing off a terminal; a slower one from then on.
TEST(Progress, AQuickStepStaysSilent) {
    std::FILE* f = std::tmpfile();
    ASSERT_NE(f, nullptr);
    double t = 0.0;
    const auto report = MakeProgress(
        "map", f, false, [&t] { return t; }, 5.0);
    for (int k = 1; k <= 10; ++k) {
        t = 0.4 * k;
        report(k, 10);
    }
    EXPECT_EQ(Drain(f), "");
    const auto slow = MakeProgress(
        "fly", f, false, [&t] { return t; }, 5.0);
    for (int k = 1; k <= 10; ++k) {
        t = 1.0 * k;
        slow(k, 10);
    }
    const std::string out = Drain(f);
    std::fclose(f);
    EXPECT_EQ(out.rfind("  fly 6/10 (60 %)", 0), 0u) << out;  // the first after 5 s
    EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 5) << out;
}

TEST(Progress, ABarOnATerminal) {
    std::FILE* f = std::tmpfile();
    ASSERT_NE(f, nullptr);
    const auto report = MakeProgress("map", f, true, [] { return 0.0; });
    for (int k = 1; k <= 4; ++k) report(k, 4);
    const std::string out = Drain(f);
    std::fclose(f);
    EXPECT_EQ(std::count(out.begin(), out.end(), '\r'), 4);
    EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1);  // after the last
    EXPECT_NE(out.find("4/4"), std::string::npos);
}

}  // namespace
}  // namespace spanbench::loop
