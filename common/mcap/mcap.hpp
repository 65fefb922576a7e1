#pragma once
// MCAP, the open robotics log format (mcap.dev specification, version 0): a writer that
// chunks messages with per-chunk message indexes and writes a summary section (schemas,
// channels, statistics, chunk indexes, summary offsets) on a clean close, and a reader that
// scans the data section linearly, so a file cut short by a crash is read up to its last
// complete chunk.
//
// No DDS here: the recorder service hands in CDR bytes exactly as they came off the wire.
#include <cstdint>
#include <fstream>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace usv::mcap {

struct Schema {
  std::uint16_t id = 0;
  std::string name;      // e.g. "usv::msg::NavState"
  std::string encoding;  // "omgidl" for IDL text
  std::string data;      // the schema text
};

struct Channel {
  std::uint16_t id = 0;
  std::uint16_t schema_id = 0;
  std::string topic;
  std::string message_encoding;  // "cdr"
  std::map<std::string, std::string> metadata;
};

struct Message {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time_ns = 0;
  std::uint64_t publish_time_ns = 0;
  std::string data;
};

struct WriterOptions {
  std::string profile;  // header profile ("" is allowed by the specification)
  std::string library = "usv-recovery mcap writer";
  std::size_t chunk_size_bytes = 256 * 1024;  // a chunk is closed when it grows past this
};

/// Writes an MCAP file. Not thread-safe: the recorder owns one writer on one thread.
class Writer {
 public:
  Writer() = default;
  ~Writer();
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  /// Opens (truncates) `path` and writes the magic and header; throws std::runtime_error.
  void open(const std::string& path, const WriterOptions& options = {});
  bool is_open() const { return out_.is_open(); }

  /// Schemas and channels are written to the data section at once (so a truncated file is
  /// self-describing) and repeated in the summary. Ids start at 1.
  std::uint16_t add_schema(const std::string& name, const std::string& encoding,
                           const std::string& data);
  std::uint16_t add_channel(std::uint16_t schema_id, const std::string& topic,
                            const std::string& message_encoding,
                            const std::map<std::string, std::string>& metadata = {});

  void write(const Message& message);

  /// Closes the open chunk, writes it with its message indexes and flushes the file. After a
  /// flush every message written so far survives a kill.
  void flush();
  /// Flushes, writes the data end, summary, summary offsets and footer, closes the file.
  void close();

  std::uint64_t message_count() const { return message_count_; }
  std::uint64_t bytes_written() const { return position_; }

 private:
  void write_record(std::uint8_t opcode, const std::string& body);
  void write_chunk();

  std::ofstream out_;
  WriterOptions options_;
  std::uint64_t position_ = 0;
  std::uint32_t data_crc_state_ = 0xFFFFFFFFu;

  std::vector<Schema> schemas_;
  std::vector<Channel> channels_;

  // The open chunk.
  std::string chunk_records_;
  std::uint64_t chunk_start_ns_ = 0;
  std::uint64_t chunk_end_ns_ = 0;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_index_;

  struct ChunkIndexEntry {
    std::uint64_t start_ns, end_ns, chunk_offset, chunk_length;
    std::map<std::uint16_t, std::uint64_t> message_index_offsets;
    std::uint64_t message_index_length;
    std::uint64_t uncompressed_size;
  };
  std::vector<ChunkIndexEntry> chunk_indexes_;

  std::uint64_t message_count_ = 0;
  std::uint64_t first_time_ns_ = 0;
  std::uint64_t last_time_ns_ = 0;
  std::map<std::uint16_t, std::uint64_t> channel_counts_;
};

/// What a linear scan found.
struct ReadSummary {
  std::string profile;
  std::string library;
  std::map<std::uint16_t, Schema> schemas;
  std::map<std::uint16_t, Channel> channels;
  std::map<std::uint16_t, std::uint64_t> message_counts;
  std::uint64_t message_count = 0;
  std::uint64_t first_time_ns = 0;
  std::uint64_t last_time_ns = 0;
  bool complete = false;   // footer and closing magic present
  bool truncated = false;  // the file ended inside a record (e.g. the writer was killed)
  std::string problem;     // first structural problem found, if any
};

/// Reads `path` record by record, calling `on_message` for each message in file order (may
/// be empty). Never throws for a damaged file: it stops at the damage and says so in the
/// summary. Throws std::runtime_error when the file cannot be opened or is not MCAP.
ReadSummary read(const std::string& path, const std::function<void(const Message&)>& on_message);

/// CRC-32 (ISO-HDLC, the zlib polynomial) as MCAP specifies; `state` chains calls.
std::uint32_t crc32_update(std::uint32_t state, const void* data, std::size_t size);
inline std::uint32_t crc32(const std::string& bytes) {
  return crc32_update(0xFFFFFFFFu, bytes.data(), bytes.size()) ^ 0xFFFFFFFFu;
}

}  // namespace usv::mcap
