// The shipped data (configs/..., worlds/...) found from any working folder.
//
// Every default and every experiment names its configs as the repository lays them out
// ("configs/sensors/vlp16.yaml"). Such a path is read from the working folder when it is there
// (a user's own copy wins), else from the data root: the installed share folder
// (<prefix>/share/spanbench) or, for a binary in its build tree, the source tree. Only paths
// whose first component is `configs` or `worlds` are looked up there, so a run folder or a
// flight named on the command line is never silently read from somewhere else.
#pragma once

#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

namespace spanbench::config {

/// The folders searched, in order, for a shipped data path not found in the working folder.
inline std::vector<std::string>& DataRoots() {
    static std::vector<std::string> roots;
    return roots;
}

/// True for a relative path into the shipped data: `configs/...` or `worlds/...`.
inline bool IsShippedDataPath(const std::string& path) {
    const std::filesystem::path p(path);
    if (p.empty() || p.is_absolute()) return false;
    const std::string first = p.begin()->string();
    return first == "configs" || first == "worlds";
}

/// `path` as given when it exists or is not shipped data; else the first data root holding it;
/// else as given (the reader then reports it missing, under the name the user wrote).
inline std::string DataPath(const std::string& path) {
    std::error_code ec;
    if (!IsShippedDataPath(path) || std::filesystem::exists(path, ec)) return path;
    for (const std::string& root : DataRoots()) {
        const std::filesystem::path candidate = std::filesystem::path(root) / path;
        if (std::filesystem::exists(candidate, ec)) return candidate.string();
    }
    return path;
}

}  // namespace spanbench::config
