// The export read by an independent reader: @mcap/core (npm) with @foxglove/rosmsg and
// rosmsg2-serialization, run by node (tests/sim/read_mcap.cjs, view_checks.cjs). The packages
// are installed into the build folder on first use; without node or the npm registry the tests
// skip.
#include <gtest/gtest.h>

#include "mcap_fixture.hpp"

namespace spanbench::bag_test {
namespace {

using McapNode = McapFlight;

// The NODE_PATH of the packages, or "" (and why in `*skip`) when they cannot be had.
std::string NodeModules(std::string* skip) {
    if (Shell("command -v node").code != 0) {
        *skip =
            "no node (Debian's nodejs; tools/run installs it): the independent MCAP reader "
            "check did not run";
        return "";
    }
    const std::string prefix = std::string(SPANBENCH_BINARY_DIR) + "/npm_mcap";
    if (!fs::exists(prefix + "/node_modules/@foxglove/rosmsg2-serialization/package.json")) {
        const CliRun npm = Shell("timeout 300 npm install --prefix " + prefix +
                                 " --no-audit --no-fund --no-save @mcap/core@2.2.2 "
                                 "@foxglove/rosmsg@5.0.5 @foxglove/rosmsg2-serialization@3.1.0");
        if (npm.code != 0) {
            *skip =
                "npm could not install @mcap/core (registry unreachable?): the independent "
                "MCAP reader check did not run\n" +
                npm.output;
            return "";
        }
    }
    return prefix + "/node_modules";
}

TEST_F(McapNode, McapCoreReadsSchemasCountsFieldsAndStamps) {
    std::string skip;
    const std::string modules = NodeModules(&skip);
    if (modules.empty()) GTEST_SKIP() << skip;
    // @mcap/core brings no codec: the uncompressed export.
    const CliRun r = Shell("NODE_PATH=" + modules + " node tests/sim/read_mcap.cjs " +
                           Mcap("none") + " " + Shared("flight"));
    EXPECT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("ok: 20 scans"), std::string::npos) << r.output;
}

// --map and --estimate decoded: a LINE_STRIP per map wire whose points lie on the wire's fitted
// curve within a millimetre (at most 2 m apart, end to end), a CUBE per tower box, and a Path
// per TUM file (and the ground truth's) with its rows and their exact stamps.
TEST_F(McapNode, MarkerArraysAndPathsDecodeToTheMapAndTheTumRows) {
    std::string skip;
    const std::string modules = NodeModules(&skip);
    if (modules.empty()) GTEST_SKIP() << skip;
    Must("localize --flight " + Shared("flight") + " --map " + Shared("map") +
         " --method secant_plus --out " + Path("est"));
    const std::string tum = Path("est/estimate_secant_plus.tum");
    const std::string view = Path("view.mcap");
    Must("export --flight " + Shared("flight") + " --format mcap --compression none --map " +
         Shared("map") + " --estimate " + tum + " --out " + view);
    const CliRun r = Shell("NODE_PATH=" + modules + " node tests/sim/read_mcap.cjs " + view + " " +
                           Shared("flight") + " --map " + Shared("map") + " --estimate " + tum);
    EXPECT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("ok: 20 scans"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("map and 1 estimates"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace spanbench::bag_test
