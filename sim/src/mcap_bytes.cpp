// CRC-32 and the chunk codecs of MCAP files (libzstd, liblz4's frame format).
#include "mcap_bytes.hpp"

#include <lz4frame.h>
#include <zstd.h>

#include <array>

#include "spanbench/common/atomic_file.hpp"

namespace spanbench::sim::mcap_io {
namespace {

std::array<std::uint32_t, 256> CrcTable() {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
        std::uint32_t c = i;
        for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
        t[i] = c;
    }
    return t;
}

// The most a chunk may expand to: 1 GiB, and 1024 times its compressed bytes (neither codec
// reaches that on sensor data), so a corrupt size cannot make the reader allocate much.
constexpr std::uint64_t kMaxChunkBytes = std::uint64_t(1) << 30;
constexpr std::uint64_t kMaxRatio = 1024;

}  // namespace

std::uint32_t Crc32(const void* data, std::size_t size, std::uint32_t crc) {
    static const std::array<std::uint32_t, 256> table = CrcTable();
    const auto* p = static_cast<const std::uint8_t*>(data);
    crc = ~crc;
    for (std::size_t i = 0; i < size; ++i) crc = table[(crc ^ p[i]) & 0xFF] ^ (crc >> 8);
    return ~crc;
}

bool KnownCompression(const std::string& name) {
    return name.empty() || name == "zstd" || name == "lz4";
}

std::string Compress(const std::string& name, const std::string& data) {
    if (name.empty()) return data;
    std::string out;
    if (name == "zstd") {
        out.resize(ZSTD_compressBound(data.size()));
        const std::size_t n = ZSTD_compress(&out[0], out.size(), data.data(), data.size(), 3);
        if (ZSTD_isError(n)) throw io::WriteError(std::string("zstd: ") + ZSTD_getErrorName(n));
        out.resize(n);
        return out;
    }
    LZ4F_preferences_t prefs{};
    prefs.frameInfo.contentSize = data.size();
    out.resize(LZ4F_compressFrameBound(data.size(), &prefs));
    const std::size_t n = LZ4F_compressFrame(&out[0], out.size(), data.data(), data.size(), &prefs);
    if (LZ4F_isError(n)) throw io::WriteError(std::string("lz4: ") + LZ4F_getErrorName(n));
    out.resize(n);
    return out;
}

std::vector<std::uint8_t> Decompress(const std::string& name, const std::uint8_t* data,
                                     std::size_t size, std::uint64_t expected,
                                     const Cursor& cursor) {
    if (name.empty()) {
        if (expected != size) {
            cursor.Fail("uncompressed_size " + std::to_string(expected) + " but " +
                        std::to_string(size) + " bytes of records");
        }
        return std::vector<std::uint8_t>(data, data + size);
    }
    if (expected > kMaxChunkBytes || expected > kMaxRatio * size + 65536) {
        cursor.Fail("uncompressed_size " + std::to_string(expected) + " for " +
                    std::to_string(size) + " compressed bytes (more than a chunk may expand to)");
    }
    std::vector<std::uint8_t> out(static_cast<std::size_t>(expected));
    if (name == "zstd") {
        const unsigned long long framed = ZSTD_getFrameContentSize(data, size);
        if (framed != ZSTD_CONTENTSIZE_UNKNOWN && framed != expected) {
            cursor.Fail("zstd frame of " + std::to_string(framed) + " bytes, uncompressed_size " +
                        std::to_string(expected));
        }
        const std::size_t n = ZSTD_decompress(out.data(), out.size(), data, size);
        if (ZSTD_isError(n)) cursor.Fail(std::string("zstd: ") + ZSTD_getErrorName(n));
        if (n != expected) {
            cursor.Fail("zstd gave " + std::to_string(n) + " bytes, uncompressed_size " +
                        std::to_string(expected));
        }
        return out;
    }
    LZ4F_dctx* ctx = nullptr;
    if (LZ4F_isError(LZ4F_createDecompressionContext(&ctx, LZ4F_VERSION))) {
        cursor.Fail("lz4: no decompression context");
    }
    std::size_t in_pos = 0, out_pos = 0, hint = 1;
    std::string error;
    while (hint != 0 && error.empty()) {
        std::size_t in_n = size - in_pos, out_n = out.size() - out_pos;
        hint = LZ4F_decompress(ctx, out.data() + out_pos, &out_n, data + in_pos, &in_n, nullptr);
        if (LZ4F_isError(hint)) {
            error = std::string("lz4: ") + LZ4F_getErrorName(hint);
        } else if (hint != 0 && in_n == 0 && out_n == 0) {
            error = "lz4: the frame ends early or holds more than uncompressed_size";
        }
        in_pos += in_n;
        out_pos += out_n;
    }
    LZ4F_freeDecompressionContext(ctx);
    if (!error.empty()) cursor.Fail(error);
    if (out_pos != expected) {
        cursor.Fail("lz4 gave " + std::to_string(out_pos) + " bytes, uncompressed_size " +
                    std::to_string(expected));
    }
    return out;
}

}  // namespace spanbench::sim::mcap_io
