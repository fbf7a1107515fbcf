// Embeds the installed localizer: makes a method, feeds it an empty frame, expects kLost.
#include <cstdio>

#include "spanbench/localizer/localizer.hpp"

int main() {
    namespace loc = spanbench::localizer;
    loc::PriorMap map;
    auto method = loc::MakeLocalizer("csm", YAML::Node(), "<defaults>", map, {});
    const loc::FrameResult r = method->process(loc::LidarFrame{}, {});
    std::printf("%s: %s\n", method->name().c_str(), loc::StatusName(r.status));
    return r.status == loc::Status::kLost ? 0 : 1;
}
