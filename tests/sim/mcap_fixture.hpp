// The bag suites' short flight and map, exported once per test process as MCAP (zstd, lz4 and
// uncompressed).
#pragma once

#include <string>

#include "bag_fixture.hpp"
#include "mcap_recordings.hpp"

namespace spanbench::bag_test {

class McapFlight : public BagFlight {
  protected:
    static void SetUpTestSuite() {
        BagFlight::SetUpTestSuite();
        for (const char* c : {"zstd", "lz4", "none"}) {
            Must("export --flight " + Shared("flight") + " --format mcap --compression " + c +
                 " --out " + Path(std::string("flight_") + c + ".mcap"));
        }
    }
    static std::string Mcap(const char* compression = "zstd") {
        return Path(std::string("flight_") + compression + ".mcap");
    }
};

}  // namespace spanbench::bag_test
