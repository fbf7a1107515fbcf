// McapWriter: MCAP's records in the order the format lays them out.
#include "mcap_writer.hpp"

#include <algorithm>
#include <limits>

#include "mcap_bytes.hpp"

namespace spanbench::sim::mcap_io {

McapWriter::McapWriter(std::ostream& out, std::string compression, std::uint64_t chunk_bytes,
                       const std::string& profile)
    : out_(out), compression_(std::move(compression)), chunk_bytes_(chunk_bytes) {
    Put(std::string(kMagic, kMagicSize));
    Bytes header;
    header.Str(profile).Str("spanbench");
    Put(Record(kHeader, header.str()));
}

void McapWriter::Put(const std::string& bytes) {
    out_.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (in_summary_) {
        summary_crc_ = Crc32(bytes.data(), bytes.size(), summary_crc_);
    } else {
        data_crc_ = Crc32(bytes.data(), bytes.size(), data_crc_);
    }
    offset_ += bytes.size();
}

std::uint16_t McapWriter::AddSchema(const std::string& name, const std::string& encoding,
                                    const std::string& data) {
    const auto id = static_cast<std::uint16_t>(schemas_.size() + 1);  // 0: no schema
    Bytes b;
    b.U16(id).Str(name).Str(encoding).Str(data);
    schemas_.push_back(Record(kSchema, b.str()));
    Put(schemas_.back());
    return id;
}

std::uint16_t McapWriter::AddChannel(std::uint16_t schema_id, const std::string& topic,
                                     const std::string& message_encoding,
                                     const std::map<std::string, std::string>& metadata) {
    const auto id = static_cast<std::uint16_t>(channels_.size());
    Bytes map;  // Map<string, string>: its byte length, then key and value, each a Str
    for (const auto& [key, value] : metadata) map.Str(key).Str(value);
    Bytes b;
    b.U16(id).U16(schema_id).Str(topic).Str(message_encoding);
    b.U32(static_cast<std::uint32_t>(map.size())).Raw(map.str().data(), map.size());
    channels_.push_back(Record(kChannel, b.str()));
    sequence_.push_back(0);
    Put(channels_.back());
    return id;
}

void McapWriter::AddMessage(std::uint16_t channel_id, std::uint64_t log_time,
                            const std::string& data) {
    if (chunk_.empty()) chunk_start_ = chunk_end_ = log_time;
    chunk_start_ = std::min(chunk_start_, log_time);
    chunk_end_ = std::max(chunk_end_, log_time);
    start_ = messages_ == 0 ? log_time : std::min(start_, log_time);
    end_ = messages_ == 0 ? log_time : std::max(end_, log_time);
    ++messages_;
    ++channel_counts_[channel_id];
    index_[channel_id].emplace_back(log_time, chunk_.size());
    Bytes b;
    b.U8(kMessage).U64(2 + 4 + 8 + 8 + data.size());
    b.U16(channel_id).U32(sequence_.at(channel_id)++).U64(log_time).U64(log_time);
    chunk_ += b.str();
    chunk_ += data;
    if (chunk_.size() >= chunk_bytes_) FlushChunk();
}

void McapWriter::FlushChunk() {
    if (chunk_.empty()) return;
    const std::string records =
        KnownCompression(compression_) ? Compress(compression_, chunk_) : chunk_;
    Bytes c;
    c.U64(chunk_start_).U64(chunk_end_).U64(chunk_.size());
    c.U32(Crc32(chunk_.data(), chunk_.size())).Str(compression_);
    c.U64(records.size()).Raw(records.data(), records.size());
    const std::uint64_t chunk_at = offset_;
    Put(Record(kChunk, c.str()));
    const std::uint64_t chunk_length = offset_ - chunk_at;
    Bytes offsets;  // Map<uint16, uint64>
    for (auto& [channel, entries] : index_) {
        std::stable_sort(entries.begin(), entries.end(),
                         [](const auto& a, const auto& b) { return a.first < b.first; });
        offsets.U16(channel).U64(offset_);
        Bytes m;
        m.U16(channel).U32(static_cast<std::uint32_t>(entries.size() * 16));
        for (const auto& [time, at] : entries) m.U64(time).U64(at);
        Put(Record(kMessageIndex, m.str()));
    }
    Bytes ci;
    ci.U64(chunk_start_).U64(chunk_end_).U64(chunk_at).U64(chunk_length);
    ci.U32(static_cast<std::uint32_t>(offsets.size())).Raw(offsets.str().data(), offsets.size());
    ci.U64(offset_ - chunk_at - chunk_length).Str(compression_);
    ci.U64(records.size()).U64(chunk_.size());
    chunk_indexes_.push_back(Record(kChunkIndex, ci.str()));
    chunk_.clear();
    index_.clear();
}

void McapWriter::Close() {
    FlushChunk();
    Bytes end;
    end.U32(data_crc_);
    Put(Record(kDataEnd, end.str()));
    in_summary_ = true;
    const std::uint64_t summary_start = offset_;
    Bytes stats;
    stats.U64(messages_).U16(static_cast<std::uint16_t>(schemas_.size()));
    stats.U32(static_cast<std::uint32_t>(channels_.size())).U32(0).U32(0);
    stats.U32(static_cast<std::uint32_t>(chunk_indexes_.size())).U64(start_).U64(end_);
    stats.U32(static_cast<std::uint32_t>(channel_counts_.size() * 10));
    for (const auto& [channel, n] : channel_counts_) stats.U16(channel).U64(n);
    std::vector<std::string> statistics = {Record(kStatistics, stats.str())};
    std::vector<std::string> offsets;
    for (const auto& [op, group] :
         {std::make_pair(kSchema, &schemas_), std::make_pair(kChannel, &channels_),
          std::make_pair(kStatistics, &statistics), std::make_pair(kChunkIndex, &chunk_indexes_)}) {
        if (group->empty()) continue;
        const std::uint64_t at = offset_;
        for (const std::string& r : *group) Put(r);
        Bytes so;
        so.U8(op).U64(at).U64(offset_ - at);
        offsets.push_back(Record(kSummaryOffset, so.str()));
    }
    const std::uint64_t summary_offset_start = offset_;
    for (const std::string& r : offsets) Put(r);
    Bytes footer;
    footer.U8(kFooter).U64(8 + 8 + 4).U64(summary_start).U64(summary_offset_start);
    Put(footer.str());
    Bytes crc;
    crc.U32(summary_crc_);
    in_summary_ = false;  // the CRC and the magic are in neither
    out_.write(crc.str().data(), 4);
    out_.write(kMagic, kMagicSize);
    offset_ += 4 + kMagicSize;
}

}  // namespace spanbench::sim::mcap_io
