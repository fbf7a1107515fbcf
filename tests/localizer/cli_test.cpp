// The localizer subcommands on bad input: one clear line and exit code 2, no output left behind.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace {

int RunCli(const std::string& args) {
    const std::string cmd = std::string(SPANBENCH_CLI) + " " + args + " 2>/dev/null >/dev/null";
    const int rc = std::system(cmd.c_str());
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

TEST(LocalizerCli, BadInputExitsTwo) {
    const std::string out = testing::TempDir() + "/spanbench_localizer_cli";
    std::filesystem::remove_all(out);
    EXPECT_EQ(RunCli("map --out " + out), 2);                        // neither --world nor --flight
    EXPECT_EQ(RunCli("map --flight /nonexistent --out " + out), 2);  // not a recording
    EXPECT_EQ(RunCli("localize --map /nonexistent --flight /x --method csm --out " + out), 2);
    EXPECT_EQ(RunCli("localize --map /x --flight /x --method csm --out " + out + " --bogus 1"), 2);
    EXPECT_EQ(RunCli("bench localizer --frames 1"), 2);
    EXPECT_FALSE(std::filesystem::exists(out + "/estimate_csm.tum"));
    EXPECT_EQ(RunCli("localize --help"), 0);
    EXPECT_EQ(RunCli("map --help"), 0);
}

}  // namespace
