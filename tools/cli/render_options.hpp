// The render options of `spanbench render` and `spanbench bench render`, parsed once:
// --width, --height (8..8192, default 1280×720), --supersample (1..4, default 3), --backend.
#pragma once

#include "args.hpp"
#include "spanbench/render/gl_context.hpp"
#include "spanbench/render/renderer.hpp"

namespace spanbench::cli {

render::RenderOptions RenderOptionsFromArgs(const Args& args);
render::ContextOptions ContextOptionsFromArgs(const Args& args);

}  // namespace spanbench::cli
