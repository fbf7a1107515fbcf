// Snapshots of a world and a flight: the sim → renderer glue behind `spanbench render` and the
// experiment reports.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "spanbench/loop/render_scan.hpp"
#include "spanbench/render/renderer.hpp"
#include "spanbench/sim/flight_record.hpp"
#include "spanbench/worlds/world.hpp"

namespace spanbench::loop {

struct SnapshotSpec {
    std::string view = "chase";  ///< chase (needs a flight), top or side
    int frame = 0;               ///< scan to draw, when there is a flight
    int span = 0;                ///< side view: span between towers span and span+1
    ColorMode color = ColorMode::kLabel;
    float point_size_px = 3.0f;
    double extent_m = 0.0;  ///< top view: a close-up this wide around the UAV (0 = corridor)
    std::optional<Eigen::Vector3d> eye, target;  ///< perspective camera override
    double fov_y_deg = 0.0;                      ///< 0 = the view's own
    std::string title;                           ///< "" = automatic, "none" = no caption
};

class Snapshots {
  public:
    /// Reads frame k of the flight (a recording's FlightReader::Frame, or a frame kept while
    /// streaming).
    using FrameGetter = std::function<sim::RecordedFrame(int k)>;
    /// World only when `flight` is null; world and flight must outlive this object.
    Snapshots(const worlds::World& world, const sim::FlightRecord* flight, FrameGetter frame,
              std::vector<Estimate> estimates);

    struct Picture {
        render::Scene scene;
        render::Camera camera;
        render::RenderOptions options;  ///< the given ones, with the view's fog
    };
    /// Throws loop::InputError for a view, frame or span that does not exist.
    Picture Build(const SnapshotSpec& spec, const render::RenderOptions& options);

  private:
    render::Camera MakeCamera(const SnapshotSpec& spec, const WorldScan* scan, double aspect) const;

    const worlds::World& world_;
    const sim::FlightRecord* flight_;
    FrameGetter frame_;
    std::vector<Estimate> estimates_;
    render::Scene world_scene_;  ///< AddWorld once per terrain stride
    int world_stride_ = 0;
};

/// 1280×720, 3× supersampling: the snapshots of reports and `spanbench render`'s defaults.
render::RenderOptions DefaultRenderOptions();

/// Build, render, write the PNG atomically.
void WriteSnapshot(Snapshots& snapshots, const SnapshotSpec& spec,
                   const render::RenderOptions& options, render::Renderer& renderer,
                   const std::string& png_path);

}  // namespace spanbench::loop
