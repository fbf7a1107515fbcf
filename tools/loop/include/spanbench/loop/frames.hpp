// A flight seen through the localizer's types: the one place where sim types become LidarFrame,
// ImuSample and LocalizerInit (the localizer library knows nothing of sim).
#pragma once

#include <vector>

#include "spanbench/localizer/types.hpp"
#include "spanbench/sim/flight_record.hpp"

namespace spanbench::loop {

/// The frame without its labels (ground truth stays on this side).
localizer::LidarFrame ToLidarFrame(const sim::RecordedFrame& frame);

/// IMU samples after frame k-1's end up to frame k's end (what a live system has then).
std::vector<localizer::ImuSample> ImuSince(const sim::FlightRecord& record, int k);

/// The known start (Sec. V): first ground-truth pose, its velocity, the IMU extrinsic.
/// Throws loop::InputError when the flight has no frames.
localizer::LocalizerInit LocalizerInitOf(const sim::FlightRecord& record);

}  // namespace spanbench::loop
