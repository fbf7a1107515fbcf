// The record layer of the MCAP reader: a file checked at both ends (magic, Footer, the summary's
// CRC), its data section walked record by record (the Header first; Schema and Channel records
// as they come; chunks decompressed and their CRCs checked; DataEnd's CRC of the whole data
// section), and a message's bytes read again by where it lies. Every length is checked against
// the bytes that hold it before anything is allocated. Failures are io::DataError naming the
// file and the record. Included only by mcap_read.cpp and the MCAP fuzz target.
#pragma once

#include <cstdint>
#include <fstream>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace spanbench::sim::mcap_io {

struct ChannelInfo {
    std::string topic, message_encoding;
    std::uint16_t schema_id = 0;
};
struct SchemaInfo {
    std::string name, encoding;
};
/// Where a message's bytes lie: in the chunk whose record starts at `record_at` (at `offset`
/// of its records, decompressed), or loose in the data section (`offset` in the file).
struct MessageRef {
    bool in_chunk = false;
    std::uint64_t record_at = 0, offset = 0, size = 0;
};
struct Message {
    std::uint16_t channel = 0;
    std::uint64_t log_time = 0;
    const std::uint8_t* data = nullptr;
    std::size_t size = 0;
};

class McapFile {
  public:
    /// Opens `path` and checks its ends: the magic at both, the Footer, the summary's CRC.
    explicit McapFile(const std::string& path);
    /// Walks the data section, calling `on_message` with every message in file order.
    void ReadAll(const std::function<void(const Message&, const MessageRef&)>& on_message);
    const std::map<std::uint16_t, ChannelInfo>& channels() const { return channels_; }
    const std::map<std::uint16_t, SchemaInfo>& schemas() const { return schemas_; }
    /// The bytes of the message at `ref` (its chunk decompressed once and kept).
    std::vector<std::uint8_t> Data(const MessageRef& ref);
    const std::string& path() const { return path_; }
    [[noreturn]] void Fail(const std::string& what) const;

  private:
    std::vector<std::uint8_t> ReadAt(std::uint64_t at, std::uint64_t n, const std::string& what);
    /// A chunk record's content (at file offset `at`) decompressed and checked.
    std::vector<std::uint8_t> ChunkRecords(const std::vector<std::uint8_t>& content,
                                           std::uint64_t at);
    void TakeRecord(std::uint8_t op, const std::uint8_t* data, std::size_t size,
                    const std::string& what);

    std::string path_;
    std::ifstream in_;
    std::uint64_t size_ = 0, data_end_ = 0;  // data_end_: where the data section must end
    std::map<std::uint16_t, ChannelInfo> channels_;
    std::map<std::uint16_t, SchemaInfo> schemas_;
    std::uint64_t cached_at_ = ~std::uint64_t(0);
    std::vector<std::uint8_t> cached_;
};

}  // namespace spanbench::sim::mcap_io
