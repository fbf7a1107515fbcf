// McapFile: the MCAP reader's walk over records, bounded and CRC-checked.
#include "mcap_file.hpp"

#include <cstdio>
#include <cstring>
#include <filesystem>

#include "mcap_bytes.hpp"

namespace spanbench::sim::mcap_io {
namespace {

constexpr std::uint64_t kFooterBytes = 1 + 8 + 8 + 8 + 4;  // opcode, length, three fields

std::string Hex(std::uint32_t v) {
    char s[16];
    std::snprintf(s, sizeof(s), "0x%08x", v);
    return s;
}

std::string At(const char* what, std::uint64_t at) {
    return std::string(what) + " at byte " + std::to_string(at);
}

}  // namespace

void McapFile::Fail(const std::string& what) const { throw io::DataError(path_, 0, what); }

McapFile::McapFile(const std::string& path) : path_(path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) Fail("no such MCAP file");
    in_.open(path, std::ios::binary);
    if (!in_) Fail("cannot be opened");
    size_ = std::filesystem::file_size(path, ec);
    if (ec) Fail("cannot be read (" + ec.message() + ")");
    const std::uint64_t ends = 2 * kMagicSize + kFooterBytes;
    if (size_ < kMagicSize || std::memcmp(ReadAt(0, kMagicSize, "magic").data(), kMagic, 8) != 0) {
        Fail("not an MCAP file (no MCAP magic at its start)");
    }
    if (size_ < ends ||
        std::memcmp(ReadAt(size_ - kMagicSize, kMagicSize, "magic").data(), kMagic, 8) != 0) {
        Fail("truncated: no closing MCAP magic (" + std::to_string(size_) +
             " bytes; a recording cut short or still being written)");
    }
    const std::uint64_t footer_at = size_ - kMagicSize - kFooterBytes;
    const std::vector<std::uint8_t> footer = ReadAt(footer_at, kFooterBytes, "footer");
    Cursor c(footer.data(), footer.size(), path_, At("footer", footer_at));
    if (c.U8() != kFooter || c.U64() != 20) c.Fail("no Footer record before the closing magic");
    const std::uint64_t summary_start = c.U64(), summary_offset_start = c.U64();
    const std::uint32_t summary_crc = c.U32();
    if (summary_start != 0 && (summary_start < kMagicSize || summary_start > footer_at)) {
        c.Fail("summary_start " + std::to_string(summary_start) + " lies outside the file");
    }
    if (summary_offset_start != 0 &&
        (summary_offset_start < summary_start || summary_offset_start > footer_at)) {
        c.Fail("summary_offset_start " + std::to_string(summary_offset_start) +
               " lies outside the summary");
    }
    if (summary_start != 0 && summary_crc != 0) {
        const std::vector<std::uint8_t> summary =
            ReadAt(summary_start, footer_at + kFooterBytes - 4 - summary_start, "summary");
        const std::uint32_t crc = Crc32(summary.data(), summary.size());
        if (crc != summary_crc) {
            c.Fail("bad summary CRC (" + Hex(crc) + ", the footer says " + Hex(summary_crc) + ")");
        }
    }
    data_end_ = summary_start != 0 ? summary_start : footer_at;
}

std::vector<std::uint8_t> McapFile::ReadAt(std::uint64_t at, std::uint64_t n,
                                           const std::string& what) {
    if (at > size_ || n > size_ - at) {
        Fail("truncated: " + what + " at byte " + std::to_string(at) + " needs " +
             std::to_string(n) + " bytes of the " + std::to_string(size_));
    }
    std::vector<std::uint8_t> out(static_cast<std::size_t>(n));
    in_.clear();
    in_.seekg(static_cast<std::streamoff>(at));
    if (n > 0 && !in_.read(reinterpret_cast<char*>(out.data()), static_cast<std::streamsize>(n))) {
        Fail("cannot read " + what + " at byte " + std::to_string(at));
    }
    return out;
}

std::vector<std::uint8_t> McapFile::ChunkRecords(const std::vector<std::uint8_t>& content,
                                                 std::uint64_t at) {
    Cursor c(content.data(), content.size(), path_, At("chunk", at));
    c.U64();  // message_start_time
    c.U64();  // message_end_time
    const std::uint64_t uncompressed_size = c.U64();
    const std::uint32_t crc = c.U32();
    const std::string compression = c.Str();
    const std::size_t n = c.Length(c.U64());
    const std::uint8_t* records = c.Take(n);
    if (!KnownCompression(compression)) {
        c.Fail("compression '" + compression + "' is not supported (none, zstd, lz4)");
    }
    std::vector<std::uint8_t> out = Decompress(compression, records, n, uncompressed_size, c);
    if (crc != 0) {
        const std::uint32_t actual = Crc32(out.data(), out.size());
        if (actual != crc) {
            c.Fail("bad CRC of its records (" + Hex(actual) + ", the chunk says " + Hex(crc) + ")");
        }
    }
    return out;
}

void McapFile::TakeRecord(std::uint8_t op, const std::uint8_t* data, std::size_t size,
                          const std::string& what) {
    Cursor c(data, size, path_, what);
    if (op == kSchema) {
        const std::uint16_t id = c.U16();
        SchemaInfo s;
        s.name = c.Str();
        s.encoding = c.Str();
        c.Sub("schema data");
        if (id == 0) c.Fail("schema id 0 (reserved for no schema)");
        schemas_[id] = s;
    } else if (op == kChannel) {
        const std::uint16_t id = c.U16();
        ChannelInfo ch;
        ch.schema_id = c.U16();
        ch.topic = c.Str();
        ch.message_encoding = c.Str();
        c.Sub("metadata");
        if (ch.schema_id != 0 && !schemas_.count(ch.schema_id)) {
            c.Fail("channel '" + ch.topic + "' names schema " + std::to_string(ch.schema_id) +
                   ", which no Schema record precedes");
        }
        channels_[id] = ch;
    }
}

void McapFile::ReadAll(const std::function<void(const Message&, const MessageRef&)>& on_message) {
    std::uint32_t crc = Crc32(kMagic, kMagicSize);
    bool first = true, data_end = false;
    // One message record (at byte `at` of the file or of a chunk's records).
    auto message = [&](const std::uint8_t* data, std::size_t size, const std::string& what,
                       MessageRef ref) {
        Cursor c(data, size, path_, what);
        Message m;
        m.channel = c.U16();
        c.U32();  // sequence
        m.log_time = c.U64();
        c.U64();  // publish_time
        m.data = c.here();
        m.size = c.left();
        if (!channels_.count(m.channel)) {
            c.Fail("a message on channel " + std::to_string(m.channel) +
                   ", which no Channel record precedes");
        }
        ref.offset += c.pos();
        ref.size = m.size;
        on_message(m, ref);
    };
    for (std::uint64_t pos = kMagicSize; pos < data_end_ && !data_end;) {
        if (data_end_ - pos < 9) Fail("truncated: a record at byte " + std::to_string(pos));
        const std::vector<std::uint8_t> head = ReadAt(pos, 9, "a record");
        const std::uint8_t op = head[0];
        std::uint64_t length;
        std::memcpy(&length, head.data() + 1, 8);
        if (length > data_end_ - pos - 9) {
            Fail(At("record", pos) + " (opcode " + std::to_string(op) + "): its length " +
                 std::to_string(length) + " runs past the data section (truncated or corrupt)");
        }
        const std::vector<std::uint8_t> content = ReadAt(pos + 9, length, "a record");
        if (first && op != kHeader) Fail("the first record is not an MCAP Header");
        first = false;
        if (op == kDataEnd) {
            Cursor c(content.data(), content.size(), path_, At("DataEnd", pos));
            const std::uint32_t want = c.U32();
            if (want != 0 && want != crc) {
                c.Fail("bad data section CRC (" + Hex(crc) + ", DataEnd says " + Hex(want) + ")");
            }
            data_end = true;
            break;
        }
        crc = Crc32(head.data(), head.size(), crc);
        crc = Crc32(content.data(), content.size(), crc);
        if (op == kFooter) Fail(At("Footer", pos) + " inside the data section");
        if (op == kChunk) {
            const std::vector<std::uint8_t> records = ChunkRecords(content, pos);
            Cursor c(records.data(), records.size(), path_, At("chunk", pos));
            while (c.left() > 0) {
                const std::size_t at = c.pos();
                const std::uint8_t inner = c.U8();
                const std::size_t n = c.Length(c.U64());
                const std::uint8_t* data = c.Take(n);
                const std::string what = At("chunk", pos) + ", record at " + std::to_string(at);
                if (inner == kMessage) {
                    message(data, n, what, {true, pos, at + 9, 0});
                } else {
                    TakeRecord(inner, data, n, what);
                }
            }
        } else if (op == kMessage) {
            message(content.data(), content.size(), At("message", pos), {false, pos, pos + 9, 0});
        } else {
            TakeRecord(op, content.data(), content.size(), At("record", pos));
        }
        pos += 9 + length;
    }
    if (!data_end) Fail("no DataEnd record: truncated or corrupt");
}

std::vector<std::uint8_t> McapFile::Data(const MessageRef& ref) {
    if (!ref.in_chunk) return ReadAt(ref.offset, ref.size, "a message");
    if (cached_at_ != ref.record_at) {
        const std::vector<std::uint8_t> head = ReadAt(ref.record_at, 9, "a chunk");
        std::uint64_t length;
        std::memcpy(&length, head.data() + 1, 8);
        cached_ = ChunkRecords(ReadAt(ref.record_at + 9, length, "a chunk"), ref.record_at);
        cached_at_ = ref.record_at;
    }
    if (ref.offset > cached_.size() || ref.size > cached_.size() - ref.offset) {
        Fail(At("chunk", ref.record_at) + " changed while it was read");
    }
    const auto begin = cached_.begin() + static_cast<std::ptrdiff_t>(ref.offset);
    return std::vector<std::uint8_t>(begin, begin + static_cast<std::ptrdiff_t>(ref.size));
}

}  // namespace spanbench::sim::mcap_io
