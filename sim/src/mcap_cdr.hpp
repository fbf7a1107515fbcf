// CDR (little-endian, the encoding ROS 2 records messages in): a writer and a bounded reader.
// Every primitive is aligned to its size, counted from after the 4-byte encapsulation header;
// strings carry their terminating NUL in their uint32 length; sequences a uint32 count; fixed
// arrays nothing. Included only by ros2_*.cpp.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>

#include "mcap_bytes.hpp"

namespace spanbench::sim::mcap_io {

class CdrWriter {
  public:
    CdrWriter() { s_.assign("\x00\x01\x00\x00", 4); }  // CDR_LE, no options
    std::string& str() { return s_; }
    template <class T>
    CdrWriter& Put(T v) {
        Align(sizeof(T));
        s_.append(reinterpret_cast<const char*>(&v), sizeof(T));
        return *this;
    }
    CdrWriter& F64(const double* v, int n) {
        for (int i = 0; i < n; ++i) Put(v[i]);
        return *this;
    }
    CdrWriter& Str(const std::string& v) {
        Put(static_cast<std::uint32_t>(v.size() + 1));
        s_ += v;
        s_ += '\0';
        return *this;
    }
    CdrWriter& Raw(const void* p, std::size_t n) {
        s_.append(static_cast<const char*>(p), n);
        return *this;
    }

  private:
    void Align(std::size_t n) {
        while ((s_.size() - 4) % n != 0) s_ += '\0';
    }
    std::string s_;
};

/// Reads what CdrWriter writes; a length or count is checked against the bytes left (at
/// `min_bytes` an element) before anything is allocated. Failures name `where` and the type.
class CdrReader {
  public:
    CdrReader(const std::uint8_t* data, std::size_t size, const std::string& where,
              const std::string& type)
        : c_(data, size, where, "not a " + type) {
        const std::uint8_t* h = c_.Take(4);
        if (h[0] != 0 || h[1] != 1) {
            c_.Fail(h[1] == 0 ? "big-endian CDR is not supported"
                              : "no little-endian CDR encapsulation header");
        }
    }
    template <class T>
    T Get() {
        Align(sizeof(T));
        return c_.Get<T>();
    }
    void F64(double* v, int n) {
        for (int i = 0; i < n; ++i) v[i] = Get<double>();
    }
    std::uint32_t Count(std::size_t min_bytes) {
        const std::uint32_t n = Get<std::uint32_t>();
        if (min_bytes > 0 && n > c_.left() / min_bytes) {
            c_.Fail("a count of " + std::to_string(n) + " where " + std::to_string(c_.left()) +
                    " bytes are left");
        }
        return n;
    }
    std::string Str() {
        const std::size_t n = c_.Length(Get<std::uint32_t>());
        const char* p = reinterpret_cast<const char*>(c_.Take(n));
        if (n > 0 && p[n - 1] != '\0') c_.Fail("a string without its terminating NUL");
        return std::string(p, n > 0 ? n - 1 : 0);
    }
    const std::uint8_t* Take(std::size_t n) { return c_.Take(c_.Length(n)); }
    /// The message used whole: at most the 3 bytes of padding a DDS payload may end with.
    void End() const {
        if (c_.left() > 3) c_.Fail(std::to_string(c_.left()) + " bytes after the message");
    }
    [[noreturn]] void Fail(const std::string& why) const { c_.Fail(why); }

  private:
    void Align(std::size_t n) {
        const std::size_t pad = (n - (c_.pos() - 4) % n) % n;
        c_.Take(pad);
    }
    Cursor c_;
};

}  // namespace spanbench::sim::mcap_io
