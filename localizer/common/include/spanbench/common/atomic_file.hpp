// Atomic file output: write to "<path>.tmp-<pid>", then rename over <path>, so a reader never
// sees a half-written file under the final name.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <string>

namespace spanbench::io {

/// Calls `write(stream)` on a temporary file and renames it to `path` when it succeeded.
inline void WriteAtomically(const std::string& path,
                            const std::function<void(std::ostream&)>& write, bool binary = false) {
    const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
    {
        std::ofstream out(tmp, binary ? std::ios::binary | std::ios::out : std::ios::out);
        if (!out) throw std::runtime_error("cannot write " + tmp);
        try {
            write(out);
        } catch (...) {
            out.close();
            std::filesystem::remove(tmp);
            throw;
        }
        out.flush();
        if (!out) {
            out.close();
            std::filesystem::remove(tmp);
            throw std::runtime_error("write failed: " + path);
        }
    }
    std::filesystem::rename(tmp, path);
}

inline void WriteTextAtomically(const std::string& path, const std::string& text) {
    WriteAtomically(path, [&](std::ostream& out) { out << text; });
}

}  // namespace spanbench::io
