// What the MCAP writer and reader share: little-endian appends, a bounded cursor over bytes, the
// CRC-32 the format checks records with, and the chunk codecs. Included only by mcap_*.cpp,
// ros2_*.cpp and the MCAP fuzz target (no ROS header anywhere).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "spanbench/common/data_error.hpp"

namespace spanbench::sim::mcap_io {

inline constexpr char kMagic[] = "\x89MCAP0\r\n";  ///< 8 bytes, at both ends of a file
inline constexpr std::size_t kMagicSize = 8;

enum Op : std::uint8_t {
    kHeader = 0x01,
    kFooter = 0x02,
    kSchema = 0x03,
    kChannel = 0x04,
    kMessage = 0x05,
    kChunk = 0x06,
    kMessageIndex = 0x07,
    kChunkIndex = 0x08,
    kStatistics = 0x0B,
    kSummaryOffset = 0x0E,
    kDataEnd = 0x0F,
};

/// CRC-32 (IEEE, as zlib's crc32) of `size` bytes, continuing from `crc` (0 to start).
std::uint32_t Crc32(const void* data, std::size_t size, std::uint32_t crc = 0);

/// Appends little-endian values and MCAP's length-prefixed strings to a byte string.
class Bytes {
  public:
    std::string& str() { return s_; }
    std::size_t size() const { return s_.size(); }
    Bytes& U8(std::uint8_t v) { return Raw(&v, 1); }
    Bytes& U16(std::uint16_t v) { return Raw(&v, 2); }
    Bytes& U32(std::uint32_t v) { return Raw(&v, 4); }
    Bytes& U64(std::uint64_t v) { return Raw(&v, 8); }
    Bytes& Str(const std::string& v) {
        U32(static_cast<std::uint32_t>(v.size()));
        s_ += v;
        return *this;
    }
    Bytes& Raw(const void* p, std::size_t n) {
        s_.append(static_cast<const char*>(p), n);
        return *this;
    }

  private:
    std::string s_;  // a little-endian host (the build refuses others)
};

/// A record: opcode, uint64 length, content.
inline std::string Record(std::uint8_t op, const std::string& content) {
    Bytes b;
    b.U8(op).U64(content.size()).Raw(content.data(), content.size());
    return std::move(b.str());
}

/// A cursor over bytes that refuses to read past their end: every length is checked against
/// the bytes left before anything is taken or allocated. Failures are io::DataError naming
/// `where` and `what` ("chunk at byte 123").
class Cursor {
  public:
    Cursor(const std::uint8_t* data, std::size_t size, std::string where, std::string what)
        : data_(data), size_(size), where_(std::move(where)), what_(std::move(what)) {}
    std::size_t pos() const { return pos_; }
    std::size_t left() const { return size_ - pos_; }
    const std::uint8_t* here() const { return data_ + pos_; }
    const std::uint8_t* Take(std::size_t n) {
        if (n > left()) {
            Fail("truncated: " + std::to_string(n) + " bytes wanted, " + std::to_string(left()) +
                 " left");
        }
        const std::uint8_t* p = data_ + pos_;
        pos_ += n;
        return p;
    }
    template <class T>
    T Get() {
        T v;
        std::memcpy(&v, Take(sizeof(T)), sizeof(T));
        return v;
    }
    std::uint8_t U8() { return Get<std::uint8_t>(); }
    std::uint16_t U16() { return Get<std::uint16_t>(); }
    std::uint32_t U32() { return Get<std::uint32_t>(); }
    std::uint64_t U64() { return Get<std::uint64_t>(); }
    /// A length read as uint32 or uint64, checked against the bytes left.
    std::size_t Length(std::uint64_t n) {
        if (n > left()) {
            Fail("a length of " + std::to_string(n) + " where " + std::to_string(left()) +
                 " bytes are left");
        }
        return static_cast<std::size_t>(n);
    }
    std::string Str() {
        const std::size_t n = Length(U32());
        const std::uint8_t* p = Take(n);
        return std::string(reinterpret_cast<const char*>(p), n);
    }
    /// A uint32-length-prefixed span (MCAP's maps, arrays, byte strings) as its own cursor.
    Cursor Sub(const std::string& what) {
        const std::size_t n = Length(U32());
        return Cursor(Take(n), n, where_, what_ + ", " + what);
    }
    [[noreturn]] void Fail(const std::string& why) const {
        throw io::DataError(where_, 0, what_ + ": " + why);
    }

  private:
    const std::uint8_t* data_;
    std::size_t size_, pos_ = 0;
    std::string where_, what_;
};

/// The chunk codecs: "" (none), "zstd", "lz4" (the LZ4 frame format).
bool KnownCompression(const std::string& name);
/// `data` compressed with `name` (deterministic: fixed levels, no threads).
std::string Compress(const std::string& name, const std::string& data);
/// `size` bytes decompressed into exactly `expected` bytes; `cursor` names the chunk in the
/// io::DataError when they are not (a corrupt frame, a size the frame does not hold).
std::vector<std::uint8_t> Decompress(const std::string& name, const std::uint8_t* data,
                                     std::size_t size, std::uint64_t expected,
                                     const Cursor& cursor);

}  // namespace spanbench::sim::mcap_io
