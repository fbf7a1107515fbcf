// Embree 3 scene built from a world: triangles for the mesh (terrain, towers, insulators, trees),
// round linear curves with the true conductor radius for the wires. Hits map back to labels.
// Swaying wires (conductor_sway.hpp) are one instance each, turned about their chord per scan.
#pragma once

#include <embree3/rtcore.h>

#include <Eigen/Core>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "spanbench/worlds/world.hpp"

namespace spanbench::sim {

/// A removed section of one wire, in horizontal position s along its span [m].
using WireGap = worlds::WireSection;

/// Move-only owner of an RTCDevice. Embree reports errors through a callback; the callback
/// records the first message and Check() turns it into std::runtime_error.
class EmbreeDevice {
  public:
    EmbreeDevice();  ///< no "threads=" config: thread count stays with the caller's TBB control
    ~EmbreeDevice();
    EmbreeDevice(EmbreeDevice&& other) noexcept;
    EmbreeDevice& operator=(EmbreeDevice&& other) noexcept;
    EmbreeDevice(const EmbreeDevice&) = delete;
    EmbreeDevice& operator=(const EmbreeDevice&) = delete;

    RTCDevice get() const { return device_; }
    /// Throws std::runtime_error("embree: <what>: <message>") if an error was reported.
    void Check(const std::string& what) const;

  private:
    struct ErrorState {
        std::mutex mutex;
        std::string message;
    };
    static void OnError(void* user, RTCError code, const char* message);
    RTCDevice device_ = nullptr;
    std::unique_ptr<ErrorState> errors_;
};

/// Move-only owner of an RTCScene.
class EmbreeScene {
  public:
    explicit EmbreeScene(const EmbreeDevice& device);
    ~EmbreeScene();
    EmbreeScene(EmbreeScene&& other) noexcept;
    EmbreeScene& operator=(EmbreeScene&& other) noexcept;
    EmbreeScene(const EmbreeScene&) = delete;
    EmbreeScene& operator=(const EmbreeScene&) = delete;

    RTCScene get() const { return scene_; }

  private:
    RTCScene scene_ = nullptr;
};

/// Sampling of a catenary by straight segments whose chord error stays under `max_error_m`.
struct CurveSamplingConfig {
    double max_chord_error_m = 0.5e-3;  ///< sagitta bound; the brief asks < 1 mm
    double max_segment_m = 5.0;
};

/// Horizontal positions s of the polyline vertices over [s_begin, s_end] of one catenary: the
/// segment length h satisfies h²·κ_max/8 ≤ max error with κ_max = 1/a (curvature at the vertex).
std::vector<double> SampleCatenary(const worlds::Catenary& curve, double s_begin, double s_end,
                                   const CurveSamplingConfig& config = {});

/// Lambertian albedo near 905 nm per label (docs/physical-defaults.md, reflectivity table).
double AlbedoOf(worlds::Label label);

/// What a ray hit, in world terms.
struct SurfaceHit {
    worlds::Label label = worlds::Label::kNone;
    int wire = -1;      ///< index into World::wires for conductors and shield wires
    int instance = -1;  ///< mesh instance (tower id, tree id) or -1
    double albedo = 0.0;
};

class WorldScene {
  public:
    /// Builds and commits the scene; `gaps` are wire sections left out (missing-segment faults).
    /// A non-empty `swing_envelope_rad` (per wire) puts every wire in an instance of its own
    /// that SwingWires turns about its chord by up to that angle (0: it stays).
    explicit WorldScene(const worlds::World& world, const std::vector<WireGap>& gaps = {},
                        const CurveSamplingConfig& sampling = {},
                        const std::vector<double>& swing_envelope_rad = {});
    /// Turns wire i by delta_rad[i] about its chord p0→p1 from the world's position and commits
    /// the scene (not while rays are cast). Throws std::logic_error beyond the envelope.
    void SwingWires(const std::vector<double>& delta_rad);

    RTCScene scene() const { return scene_.get(); }
    /// Semantic meaning of an Embree hit (geomID, primID).
    SurfaceHit Resolve(unsigned geom_id, unsigned prim_id) const;
    /// A hit on a swaying wire (instID[0] = `instance`): `prim` becomes its index among
    /// curve_segments(), `ng` (object space) turns to the world's.
    SurfaceHit ResolveInstanced(unsigned instance, unsigned* prim, Eigen::Vector3d* ng) const;
    std::size_t triangle_count() const { return triangle_labels_.size(); }
    std::size_t curve_segment_count() const { return segment_wire_.size(); }
    const EmbreeDevice& device() const { return device_; }
    /// Registers an intersection filter on the triangle mesh (porous crowns, canopy.hpp) with
    /// `user` as its geometry user pointer, and commits the scene again; null removes it.
    void SetMeshFilter(RTCFilterFunctionN filter, void* user);
    /// The geometry exactly as Embree got it: triangle vertices (x y z) and vertex triples,
    /// curve vertices (x y z r) and each segment's first vertex (in primID order).
    const std::vector<float>& mesh_vertices() const { return mesh_vertices_; }
    const std::vector<unsigned>& mesh_indices() const { return mesh_indices_; }
    const std::vector<float>& curve_vertices() const { return curve_vertices_; }
    const std::vector<unsigned>& curve_segments() const { return curve_segments_; }
    /// Swaying wires: how far each curve vertex can move from curve_vertices() [m] (empty
    /// when nothing sways); the footprint bound grows its capsules by it.
    const std::vector<float>& curve_motion() const { return curve_motion_; }

  private:
    void AddMesh(const worlds::Mesh& mesh, bool instanced);
    void AddWires(const worlds::World& world, const std::vector<WireGap>& gaps,
                  const CurveSamplingConfig& sampling, const std::vector<double>& envelope);
    struct SwayingWire {
        unsigned instance = RTC_INVALID_GEOMETRY_ID;
        unsigned first_segment = 0;
        Eigen::Vector3d origin, axis;  ///< p0 and the unit chord
        double envelope = 0.0;
        Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    };

    EmbreeDevice device_;
    EmbreeScene scene_;
    unsigned mesh_geom_ = RTC_INVALID_GEOMETRY_ID;      ///< in scene_, or in mesh_scene_
    unsigned mesh_instance_ = RTC_INVALID_GEOMETRY_ID;  ///< swaying: the mesh's instance
    std::unique_ptr<EmbreeScene> mesh_scene_;
    unsigned curve_geom_ = RTC_INVALID_GEOMETRY_ID;
    std::vector<worlds::Label> triangle_labels_;
    std::vector<int> triangle_instances_;
    std::vector<int> segment_wire_;  ///< primID of a curve segment → wire index
    std::vector<worlds::Label> wire_labels_;
    std::vector<float> mesh_vertices_, curve_vertices_;
    std::vector<unsigned> mesh_indices_, curve_segments_;
    std::vector<float> curve_motion_;
    std::vector<EmbreeScene> wire_scenes_;  ///< one per swaying wire
    std::vector<SwayingWire> swaying_;      ///< per wire (empty: one static curve geometry)
    std::vector<int> instance_wire_;        ///< instance geomID → wire
};

}  // namespace spanbench::sim
