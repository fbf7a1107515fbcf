// Names of the types in types.hpp.
#include "spanbench/localizer/types.hpp"

namespace spanbench::localizer {

const char* StatusName(Status status) {
    switch (status) {
        case Status::kOk:
            return "ok";
        case Status::kDegraded:
            return "degraded";
        case Status::kLost:
            return "lost";
    }
    return "?";
}

}  // namespace spanbench::localizer
