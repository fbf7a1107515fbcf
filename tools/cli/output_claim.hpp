// The --force policy of every writer verb: an --out is moved into place only onto a path that
// does not exist (or an empty file or folder), or onto an earlier output of the same kind when
// --force is given (or a verb's own rule allows it); anything else is refused before any work.
#pragma once

#include <string>

#include "args.hpp"

namespace spanbench::cli {

/// What an output of a verb is: a folder holding `marker`, or a file starting with `magic`
/// ('?' stands for any byte).
struct OutputKind {
    const char* what;    ///< "a flight recording": for the messages
    const char* marker;  ///< folders: the file that makes a folder one; nullptr for files
    const char* magic;   ///< files: their first bytes
};

inline constexpr OutputKind kWorldOutput{"a world", "world.yaml", nullptr};
inline constexpr OutputKind kSamplesOutput{"a folder of sampled worlds", "samples.yaml", nullptr};
inline constexpr OutputKind kFlightOutput{"a flight recording", "meta.yaml", nullptr};
inline constexpr OutputKind kMapOutput{"a prior map", "map.yaml", nullptr};
inline constexpr OutputKind kEstimatesOutput{"a localize output", "timing.csv", nullptr};
inline constexpr OutputKind kReportOutput{"an experiment report", "report.json", nullptr};
inline constexpr OutputKind kKittiOutput{"a KITTI export", "calib.txt", nullptr};
inline constexpr OutputKind kBagOutput{"a ROS bag", nullptr, "#ROSBAG V2.0\n"};
inline constexpr OutputKind kMcapOutput{"an MCAP recording", nullptr, "\x89MCAP0\r\n"};
inline constexpr OutputKind kPngOutput{"a PNG image", nullptr, "\x89PNG\r\n\x1a\n"};
inline constexpr OutputKind kAviOutput{"an AVI video", nullptr, "RIFF????AVI "};
inline constexpr OutputKind kBoundOutput{"a bound CSV", nullptr, "t,along_m,lateral_m,"};

/// The text every writer's --help shows about --force.
inline constexpr const char* kForceHelp =
    "An existing --out is refused (exit 2) unless --force is given and it is an earlier\n"
    "output of the same kind (an empty file or folder counts as none).\n";

/// Claims `path` as an output of this command (io::OutputClaims, checked again when the output
/// is moved into place). A device, FIFO, socket or symbolic link there is an io::WriteError
/// (exit 3); an existing output of another kind, or an existing output of this kind without
/// `may_replace`, an io::DataError (exit 2) naming the path. Nothing there, or an empty file or
/// folder: claimed as new.
void ClaimOutputPath(const std::string& path, const OutputKind& kind, bool may_replace);

/// ClaimOutputPath for the path given to `option`, if any: an earlier output of `kind` may be
/// replaced with --force (or `replace_earlier`, a verb's own leave).
inline void ClaimOutput(const Args& args, const std::string& option, const OutputKind& kind,
                        bool replace_earlier = false) {
    if (!args.Has(option)) return;
    ClaimOutputPath(args.Get(option, ""), kind, replace_earlier || args.Has("force"));
}

/// Whether `path` is an earlier output of `kind`: a folder holding its marker file, or a file
/// starting with its magic.
bool IsOutputOf(const std::string& path, const OutputKind& kind);

}  // namespace spanbench::cli
