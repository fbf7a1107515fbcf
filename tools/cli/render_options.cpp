#include "render_options.hpp"

#include <stdexcept>

#include "spanbench/loop/snapshot.hpp"

namespace spanbench::cli {

render::RenderOptions RenderOptionsFromArgs(const Args& args) {
    render::RenderOptions options = loop::DefaultRenderOptions();
    options.width_px = args.GetInt("width", options.width_px);
    options.height_px = args.GetInt("height", options.height_px);
    options.supersample = args.GetInt("supersample", options.supersample);
    if (options.width_px < 8 || options.height_px < 8 || options.width_px > 8192 ||
        options.height_px > 8192) {
        throw UsageError("--width and --height must be within 8..8192");
    }
    if (options.supersample < 1 || options.supersample > 4) {
        throw UsageError("--supersample must be 1..4");
    }
    return options;
}

render::ContextOptions ContextOptionsFromArgs(const Args& args) {
    render::ContextOptions context;
    try {
        context.backend = render::ParseBackend(args.Get("backend", "auto"));
    } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
    }
    return context;
}

}  // namespace spanbench::cli
