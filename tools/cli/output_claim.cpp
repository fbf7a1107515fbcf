#include "output_claim.hpp"

#include <filesystem>
#include <fstream>

#include "spanbench/common/atomic_file.hpp"
#include "spanbench/common/data_error.hpp"
#include "spanbench/common/output_claims.hpp"

namespace spanbench::cli {

namespace fs = std::filesystem;

namespace {

// Whether the file at `path` starts with `magic` ('?' matches any byte).
bool StartsWith(const std::string& path, const std::string& magic) {
    std::ifstream in(path, std::ios::binary);
    std::string head(magic.size(), '\0');
    if (!in.read(&head[0], static_cast<std::streamsize>(head.size()))) return false;
    for (std::size_t i = 0; i < magic.size(); ++i) {
        if (magic[i] != '?' && magic[i] != head[i]) return false;
    }
    return true;
}

}  // namespace

bool IsOutputOf(const std::string& path, const OutputKind& kind) {
    std::error_code ec;
    if (kind.marker) {
        return fs::is_directory(path, ec) && fs::exists(fs::path(path) / kind.marker, ec);
    }
    return fs::is_regular_file(path, ec) && StartsWith(path, kind.magic);
}

void ClaimOutputPath(const std::string& path, const OutputKind& kind, bool may_replace) {
    const bool folder = kind.marker != nullptr;
    const std::string why = io::detail::NotReplaceable(path, folder);
    if (!why.empty()) throw io::WriteError("cannot write " + path + ": " + why);
    // Judged now and again when the output is moved into place (what appeared meanwhile).
    io::OutputClaims::ClaimJudged(
        path, [kind, folder, may_replace](const fs::path& p) -> std::string {
            std::error_code ec;
            if (folder && !fs::is_directory(p, ec)) return "exists and is not a directory";
            if (!IsOutputOf(p.string(), kind)) {
                return std::string("exists and is not ") + kind.what +
                       (folder ? std::string(" (no ") + kind.marker + ")" : "") +
                       "; refusing to replace it";
            }
            return may_replace ? "" : io::kPassForce;
        });
    io::OutputClaims::Check(path);
}

}  // namespace spanbench::cli
