#include "gl_api.hpp"

namespace spanbench::render {

std::string LoadGlApi(const std::function<void*(const char*)>& lookup, GlApi& api) {
#define SPANBENCH_GL_LOAD(member, name, type)           \
    api.member = reinterpret_cast<type>(lookup(#name)); \
    if (api.member == nullptr) return #name;
    SPANBENCH_GL_FUNCTIONS(SPANBENCH_GL_LOAD)
#undef SPANBENCH_GL_LOAD
    return "";
}

}  // namespace spanbench::render
