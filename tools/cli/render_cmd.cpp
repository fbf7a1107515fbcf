// spanbench render: a headless snapshot of a world, optionally with a flight's scan, its ground
// truth and estimates; --repeat times the render, --video writes a chase sequence.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>

#include "args.hpp"
#include "commands.hpp"
#include "flight_input.hpp"
#include "output_claim.hpp"
#include "render_options.hpp"
#include "spanbench/loop/snapshot.hpp"
#include "spanbench/render/renderer.hpp"
#include "spanbench/render/video.hpp"
#include "spanbench/sim/recording.hpp"
#include "spanbench/worlds/generator.hpp"
#include "spanbench/worlds/world_io.hpp"

namespace spanbench::cli {

using loop::Estimate;
using loop::Snapshots;
using loop::SnapshotSpec;

namespace {

const char* kHelp = R"(usage: spanbench render --world DIR [--flight DIR] [--estimate FILE.tum]...
                        --view chase|top|side [--frame N] [--span N] --out snap.png
  --world DIR          world directory (spanbench world)
  --flight DIR         flight recording (spanbench fly): scan, ground truth, UAV
  --estimate FILE.tum  an estimated trajectory (repeatable); estimate_<method>.tum names it
  --view V             chase (behind the UAV at --frame), top (corridor), side (span --span)
  --frame N            scan to draw [0]
  --span N             span for the side view [0]
  --color C            scan colouring: label, intensity, ring, error (needs --estimate) [label]
  --width W --height H image size [1280 720]
  --supersample K      anti-aliasing: render at K× and average down, 1..4 [3]
  --point-size PX      scan point size [3]
  --extent-m M         top view: a close-up M metres wide around the UAV
  --eye x,y,z --target x,y,z --fov-deg D   override the camera (perspective)
  --title TEXT         caption ["" = automatic; "none" = no caption]
  --backend B          auto (EGL, then OSMesa), egl, osmesa [auto]
  --repeat N           render N times and print the time per snapshot
  --video FILE.avi --frames A:B [--fps F]  chase sequence of frames A..B-1 (MJPEG)
  --out FILE.png       output picture
  --force              replace an earlier PNG at --out (an AVI at --video)
)";

/// A missing or unreadable input file: exit code 2 with its message.
class InputError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

Eigen::Vector3d ParseVector(const std::string& name, const std::string& v) {
    Eigen::Vector3d out;
    char c1 = 0, c2 = 0;
    std::istringstream ss(v);
    if (!(ss >> out.x() >> c1 >> out.y() >> c2 >> out.z()) || c1 != ',' || c2 != ',' || !ss.eof()) {
        throw UsageError("--" + name + " expects x,y,z, got '" + v + "'");
    }
    return out;
}

struct Inputs {
    worlds::World world;
    std::unique_ptr<sim::FlightReader> flight;
    std::vector<Estimate> estimates;
};

Inputs LoadInputs(const Args& args) {
    Inputs in;
    const std::string world_dir = args.Require("world");
    if (!std::filesystem::is_directory(world_dir)) {
        throw InputError(world_dir + ": no such world directory");
    }
    in.world = worlds::LoadWorld(world_dir);
    if (args.Has("flight")) {
        const std::string dir = args.Get("flight", "");
        if (!std::filesystem::is_directory(dir)) throw InputError(dir + ": no such directory");
        try {
            in.flight = std::make_unique<sim::FlightReader>(dir);
        } catch (const std::runtime_error& e) {
            throw InputError(e.what());
        }
        RequireWorldOfFlight(in.world, world_dir, *in.flight);
    }
    for (const std::string& path : args.GetAll("estimate")) {
        if (!std::filesystem::is_regular_file(path)) throw InputError(path + ": no such file");
        try {
            in.estimates.push_back({loop::MethodName(path), io::ReadTum(path)});
        } catch (const std::runtime_error& e) {
            throw InputError(e.what());
        }
        if (in.estimates.back().poses.empty()) throw InputError(path + ": no poses");
    }
    return in;
}

SnapshotSpec SpecFromArgs(const Args& args) {
    SnapshotSpec spec;
    spec.view = args.Get("view", "chase");
    spec.frame = args.GetInt("frame", 0, 0);
    spec.span = args.GetInt("span", 0, 0);
    spec.color = loop::ParseColor(args.Get("color", "label"));
    spec.point_size_px = static_cast<float>(args.GetDouble("point-size", 3.0, 0.1, 100.0));
    spec.extent_m = args.GetDouble("extent-m", 0.0, 1.0, 1e6);
    if (args.Has("extent-m") && !(spec.extent_m > 1.0)) {
        throw UsageError("--extent-m must be > 1");
    }
    if (args.Has("eye")) spec.eye = ParseVector("eye", args.Get("eye", ""));
    if (args.Has("target")) spec.target = ParseVector("target", args.Get("target", ""));
    spec.fov_y_deg = args.GetDouble("fov-deg", 0.0, 1.0, 170.0);
    spec.title = args.Get("title", "");
    return spec;
}

// Frames A..B-1 of the flight, one picture each, into an MJPEG AVI.
int RenderVideo(const Args& args, const Inputs& in, Snapshots& snapshots, SnapshotSpec spec,
                render::Renderer& renderer, const render::RenderOptions& options) {
    if (!in.flight) throw UsageError("--video needs --flight");
    const std::string range = args.Require("frames");
    int a = 0, b = 0;
    char colon = 0;
    std::istringstream ss(range);
    if (!(ss >> a >> colon >> b) || colon != ':' || !ss.eof() || a < 0 || b <= a ||
        b > in.flight->frame_count()) {
        throw UsageError("--frames expects A:B with 0 <= A < B <= " +
                         std::to_string(in.flight->frame_count()) + ", got '" + range + "'");
    }
    const std::string path = args.Get("video", "");
    render::VideoFile video(path,
                            args.GetDouble("fps", 1.0 / in.flight->scan_period_s(), 0.1, 1000.0),
                            options.width_px, options.height_px);
    for (int f = a; f < b; ++f) {
        spec.frame = f;
        const Snapshots::Picture pic = snapshots.Build(spec, options);
        video.Write(renderer.Render(pic.scene, pic.camera, pic.options));
        if (::isatty(2)) std::fprintf(stderr, "\rrendering frame %d of %d", f - a + 1, b - a);
    }
    video.Close();
    if (::isatty(2)) std::fputc('\n', stderr);
    std::fprintf(stderr, "spanbench render: wrote %s (%d frames)\n", path.c_str(), b - a);
    return 0;
}

double Ms(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
}

int Render(const Args& args) {
    const std::string out = args.Has("video") ? args.Get("out", "") : args.Require("out");
    const render::RenderOptions options = RenderOptionsFromArgs(args);
    const render::ContextOptions context = ContextOptionsFromArgs(args);

    const auto t0 = std::chrono::steady_clock::now();
    const SnapshotSpec spec = SpecFromArgs(args);
    const Inputs in = LoadInputs(args);
    Snapshots snapshots(
        in.world, in.flight ? &in.flight->record() : nullptr,
        [&in](int k) { return in.flight->Frame(k); }, in.estimates);
    render::Renderer renderer(context);
    if (!renderer.context().fallback_reason().empty()) {
        std::fprintf(stderr, "spanbench render: fell back to %s (%s)\n",
                     render::BackendName(renderer.context().backend()),
                     renderer.context().fallback_reason().c_str());
    }
    if (args.Has("video")) return RenderVideo(args, in, snapshots, spec, renderer, options);

    const Snapshots::Picture pic = snapshots.Build(spec, options);
    const render::Scene& scene = pic.scene;
    const render::Camera& camera = pic.camera;
    const auto t1 = std::chrono::steady_clock::now();
    render::Image image = renderer.Render(scene, camera, pic.options);
    const auto t2 = std::chrono::steady_clock::now();
    const int repeat = args.GetInt("repeat", 0, 0, 100000);
    if (repeat > 0) {
        double total = 0.0, best = 1e300;
        for (int i = 0; i < repeat; ++i) {
            const auto a = std::chrono::steady_clock::now();
            image = renderer.Render(scene, camera, pic.options);
            const double ms = Ms(a, std::chrono::steady_clock::now());
            total += ms, best = std::min(best, ms);
        }
        std::printf(
            "render %dx%d supersample %d, %zu batches: %.1f ms per snapshot (mean of %d, "
            "min %.1f), first %.1f ms, load + scene %.1f ms, backend %s\n",
            options.width_px, options.height_px, options.supersample, scene.batches.size(),
            total / repeat, repeat, best, Ms(t1, t2), Ms(t0, t1),
            renderer.context().description().c_str());
    }
    render::WritePng(image, out);
    std::fprintf(stderr, "spanbench render: wrote %s (%dx%d, %s, %.0f ms)\n", out.c_str(),
                 image.width, image.height, renderer.context().description().c_str(),
                 Ms(t0, std::chrono::steady_clock::now()));
    return 0;
}

}  // namespace

int RunRender(int argc, char** argv) {
    const Args args(
        argc, argv,
        {"world",   "flight",      "estimate*",  "view",   "frame",  "span",    "color",    "width",
         "height",  "supersample", "point-size", "eye",    "target", "fov-deg", "extent-m", "title",
         "backend", "repeat",      "video",      "frames", "fps",    "out"},
        {"force"});
    if (args.help()) {
        std::fputs(kHelp, stdout);
        return 0;
    }
    for (const char* output : {"out", "video"}) {
        RefuseOutputOverInputs(args, output, {"world", "flight", "estimate"});
    }
    ClaimOutput(args, "out", kPngOutput);
    ClaimOutput(args, "video", kAviOutput);
    try {
        return Render(args);
    } catch (const InputError& e) {
        std::fprintf(stderr, "spanbench render: error: %s\n", e.what());
        return 2;
    } catch (const render::RenderError& e) {  // no headless OpenGL: the output cannot be made
        std::fprintf(stderr, "spanbench render: error: %s\n", e.what());
        return 3;
    }
}

}  // namespace spanbench::cli
