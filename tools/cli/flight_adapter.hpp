// A recorded flight (sim::FlightReader) seen through the localizer's types: the one place where
// sim types become LidarFrame / ImuSample.
#pragma once

#include <string>
#include <vector>

#include "spanbench/localizer/types.hpp"
#include "spanbench/sim/recording.hpp"

namespace spanbench::cli {

class FlightAdapter {
  public:
    /// Throws cli::UsageError (exit 2) when `dir` is not a complete recording.
    explicit FlightAdapter(const std::string& dir);

    int frames() const { return reader_.frame_count(); }
    /// Frame k without its labels.
    localizer::LidarFrame Frame(int k) const;
    /// IMU samples after frame k-1's end up to frame k's end (what a live system has then).
    std::vector<localizer::ImuSample> ImuSince(int k) const;
    /// The known start: first ground-truth pose, its velocity, the IMU extrinsic.
    localizer::LocalizerInit Init() const;
    const sim::FlightReader& reader() const { return reader_; }

  private:
    sim::FlightReader reader_;
};

}  // namespace spanbench::cli
