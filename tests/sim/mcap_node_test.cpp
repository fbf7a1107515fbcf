// The export read by an independent reader: @mcap/core (npm) with @foxglove/rosmsg and
// rosmsg2-serialization, run by node (tests/sim/read_mcap.cjs). The packages are installed
// into the build folder on first use; without node or the npm registry the test skips.
#include <gtest/gtest.h>

#include "mcap_fixture.hpp"

namespace spanbench::bag_test {
namespace {

using McapNode = McapFlight;

TEST_F(McapNode, McapCoreReadsSchemasCountsFieldsAndStamps) {
    if (Shell("command -v node").code != 0) {
        GTEST_SKIP() << "no node (Debian's nodejs; tools/run installs it): the independent "
                        "MCAP reader check did not run";
    }
    const std::string prefix = std::string(SPANBENCH_BINARY_DIR) + "/npm_mcap";
    if (!fs::exists(prefix + "/node_modules/@foxglove/rosmsg2-serialization/package.json")) {
        const CliRun npm = Shell("timeout 300 npm install --prefix " + prefix +
                                 " --no-audit --no-fund --no-save @mcap/core@2.2.2 "
                                 "@foxglove/rosmsg@5.0.5 @foxglove/rosmsg2-serialization@3.1.0");
        if (npm.code != 0) {
            GTEST_SKIP() << "npm could not install @mcap/core (registry unreachable?): the "
                            "independent MCAP reader check did not run\n"
                         << npm.output;
        }
    }
    // @mcap/core brings no codec: the uncompressed export.
    const CliRun r = Shell("NODE_PATH=" + prefix + "/node_modules node tests/sim/read_mcap.cjs " +
                           Mcap("none") + " " + Shared("flight"));
    EXPECT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("ok: 20 scans"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace spanbench::bag_test
