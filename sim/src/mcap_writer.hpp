// The record layer of an MCAP writer: Header, Schema and Channel records, messages gathered into
// chunks (each followed by its MessageIndex records), DataEnd, and a summary section (Schema,
// Channel, Statistics and ChunkIndex groups, a SummaryOffset per group) closed by the Footer and
// the magic. Streams to an ostream, keeping only the indexes. Included by mcap_write.cpp and the
// MCAP tests (which make malformed files with it).
#pragma once

#include <cstdint>
#include <map>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace spanbench::sim::mcap_io {

class McapWriter {
  public:
    /// `compression`: "", "zstd" or "lz4"; any other name stores a chunk's records as they are
    /// under that name (what a reader must refuse). A chunk closes at `chunk_bytes`.
    McapWriter(std::ostream& out, std::string compression, std::uint64_t chunk_bytes,
               const std::string& profile = "ros2");
    std::uint16_t AddSchema(const std::string& name, const std::string& encoding,
                            const std::string& data);
    /// `metadata`: the channel's user data (a Map<string, string>; the ros2 profile's
    /// offered_qos_profiles).
    std::uint16_t AddChannel(std::uint16_t schema_id, const std::string& topic,
                             const std::string& message_encoding,
                             const std::map<std::string, std::string>& metadata = {});
    void AddMessage(std::uint16_t channel_id, std::uint64_t log_time, const std::string& data);
    /// The last chunk, DataEnd, the summary, the Footer and the closing magic.
    void Close();

  private:
    void Put(const std::string& bytes);
    void FlushChunk();

    std::ostream& out_;
    std::string compression_;
    std::uint64_t chunk_bytes_;
    std::uint64_t offset_ = 0;
    std::uint32_t data_crc_ = 0, summary_crc_ = 0;
    bool in_summary_ = false;
    std::vector<std::string> schemas_, channels_;  // their records, for the summary
    std::vector<std::uint32_t> sequence_;          // per channel
    std::map<std::uint16_t, std::uint64_t> channel_counts_;
    std::uint64_t messages_ = 0, start_ = 0, end_ = 0;
    // The open chunk.
    std::string chunk_;
    std::uint64_t chunk_start_ = 0, chunk_end_ = 0;
    std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> index_;
    std::vector<std::string> chunk_indexes_;  // ChunkIndex records
};

}  // namespace spanbench::sim::mcap_io
