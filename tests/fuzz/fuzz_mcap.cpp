// libFuzzer target: the MCAP reader, all of it spanbench's own (record walk, chunk codecs, CRCs,
// CDR decoding, the messages' meaning). The input is an MCAP file; it is read as a recording
// with the default topics (/velodyne_points, /imu, /ground_truth) and then frame by frame.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_check.hpp"
#include "fuzz_scratch.hpp"
#include "spanbench/sim/mcap.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string path =
        spanbench::fuzz::PutFile("fuzz.mcap", reinterpret_cast<const char*>(data), size);
    spanbench::fuzz::ExpectCleanRead(path, [&] {
        spanbench::sim::McapReader reader(path);
        const spanbench::sim::FlightRecord& rec = reader.record();
        if (rec.frames < 1 || rec.imu.empty() ||
            rec.groundtruth.size() != std::size_t(rec.frames)) {
            spanbench::fuzz::Finding("a recording without scans, IMU or truth accepted");
        }
        for (int k = 0; k < rec.frames; ++k) {
            const spanbench::sim::RecordedFrame f = reader.Next();
            for (const spanbench::sim::ScanPoint& p : f.points) {
                if (!std::isfinite(p.x) || !std::isfinite(p.time)) {
                    spanbench::fuzz::Finding("a non-finite point accepted");
                }
            }
        }
    });
    return 0;
}
