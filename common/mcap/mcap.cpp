#include "mcap/mcap.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

namespace usv::mcap {

namespace {

constexpr char kMagic[8] = {'\x89', 'M', 'C', 'A', 'P', '0', '\r', '\n'};

enum Opcode : std::uint8_t {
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

// Little-endian primitive encoders of the MCAP specification.
void put_u8(std::string& out, std::uint8_t v) { out.push_back(static_cast<char>(v)); }
template <class T>
void put_le(std::string& out, T v) {
  for (std::size_t i = 0; i < sizeof(T); ++i) {
    out.push_back(static_cast<char>((static_cast<std::uint64_t>(v) >> (8 * i)) & 0xFFu));
  }
}
void put_string(std::string& out, const std::string& s) {
  put_le<std::uint32_t>(out, static_cast<std::uint32_t>(s.size()));
  out += s;
}
void put_string_map(std::string& out, const std::map<std::string, std::string>& map) {
  std::string body;
  for (const auto& [key, value] : map) {
    put_string(body, key);
    put_string(body, value);
  }
  put_le<std::uint32_t>(out, static_cast<std::uint32_t>(body.size()));
  out += body;
}

std::string schema_body(const Schema& schema) {
  std::string body;
  put_le<std::uint16_t>(body, schema.id);
  put_string(body, schema.name);
  put_string(body, schema.encoding);
  put_le<std::uint32_t>(body, static_cast<std::uint32_t>(schema.data.size()));
  body += schema.data;
  return body;
}

std::string channel_body(const Channel& channel) {
  std::string body;
  put_le<std::uint16_t>(body, channel.id);
  put_le<std::uint16_t>(body, channel.schema_id);
  put_string(body, channel.topic);
  put_string(body, channel.message_encoding);
  put_string_map(body, channel.metadata);
  return body;
}

std::string record(std::uint8_t opcode, const std::string& body) {
  std::string out;
  put_u8(out, opcode);
  put_le<std::uint64_t>(out, body.size());
  out += body;
  return out;
}

const std::array<std::uint32_t, 256>& crc_table() {
  static const std::array<std::uint32_t, 256> table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  return table;
}

}  // namespace

std::uint32_t crc32_update(std::uint32_t state, const void* data, std::size_t size) {
  const auto& table = crc_table();
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i) state = table[(state ^ bytes[i]) & 0xFFu] ^ (state >> 8);
  return state;
}

// ---------------------------------------------------------------- writer

Writer::~Writer() {
  if (out_.is_open()) {
    try {
      close();
    } catch (...) {
      // A destructor must not throw; the data already flushed stays readable.
    }
  }
}

void Writer::open(const std::string& path, const WriterOptions& options) {
  if (out_.is_open()) throw std::runtime_error("mcap: writer already open");
  out_.open(path, std::ios::binary | std::ios::trunc);
  if (!out_) throw std::runtime_error("mcap: cannot open " + path + " for writing");
  options_ = options;
  position_ = 0;
  data_crc_state_ = 0xFFFFFFFFu;
  schemas_.clear();
  channels_.clear();
  chunk_records_.clear();
  chunk_index_.clear();
  chunk_indexes_.clear();
  message_count_ = 0;
  first_time_ns_ = 0;
  last_time_ns_ = 0;
  channel_counts_.clear();

  const std::string magic(kMagic, sizeof(kMagic));
  out_.write(magic.data(), static_cast<std::streamsize>(magic.size()));
  data_crc_state_ = crc32_update(data_crc_state_, magic.data(), magic.size());
  position_ += magic.size();
  std::string header;
  put_string(header, options_.profile);
  put_string(header, options_.library);
  write_record(kHeader, header);
  out_.flush();
}

void Writer::write_record(std::uint8_t opcode, const std::string& body) {
  const std::string bytes = record(opcode, body);
  out_.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out_) throw std::runtime_error("mcap: write failed");
  data_crc_state_ = crc32_update(data_crc_state_, bytes.data(), bytes.size());
  position_ += bytes.size();
}

std::uint16_t Writer::add_schema(const std::string& name, const std::string& encoding,
                                 const std::string& data) {
  if (!out_.is_open()) throw std::runtime_error("mcap: writer not open");
  Schema schema;
  schema.id = static_cast<std::uint16_t>(schemas_.size() + 1);
  schema.name = name;
  schema.encoding = encoding;
  schema.data = data;
  write_record(kSchema, schema_body(schema));
  schemas_.push_back(schema);
  return schema.id;
}

std::uint16_t Writer::add_channel(std::uint16_t schema_id, const std::string& topic,
                                  const std::string& message_encoding,
                                  const std::map<std::string, std::string>& metadata) {
  if (!out_.is_open()) throw std::runtime_error("mcap: writer not open");
  if (schema_id == 0 || schema_id > schemas_.size()) {
    throw std::invalid_argument("mcap: unknown schema id for channel " + topic);
  }
  Channel channel;
  channel.id = static_cast<std::uint16_t>(channels_.size() + 1);
  channel.schema_id = schema_id;
  channel.topic = topic;
  channel.message_encoding = message_encoding;
  channel.metadata = metadata;
  write_record(kChannel, channel_body(channel));
  channels_.push_back(channel);
  channel_counts_[channel.id] = 0;
  return channel.id;
}

void Writer::write(const Message& message) {
  if (!out_.is_open()) throw std::runtime_error("mcap: writer not open");
  if (message.channel_id == 0 || message.channel_id > channels_.size()) {
    throw std::invalid_argument("mcap: message on unknown channel");
  }
  if (chunk_records_.empty()) {
    chunk_start_ns_ = message.log_time_ns;
    chunk_end_ns_ = message.log_time_ns;
  }
  chunk_start_ns_ = std::min(chunk_start_ns_, message.log_time_ns);
  chunk_end_ns_ = std::max(chunk_end_ns_, message.log_time_ns);
  chunk_index_[message.channel_id].emplace_back(message.log_time_ns, chunk_records_.size());

  std::string body;
  put_le<std::uint16_t>(body, message.channel_id);
  put_le<std::uint32_t>(body, message.sequence);
  put_le<std::uint64_t>(body, message.log_time_ns);
  put_le<std::uint64_t>(body, message.publish_time_ns);
  body += message.data;
  chunk_records_ += record(kMessage, body);

  if (message_count_ == 0) {
    first_time_ns_ = message.log_time_ns;
    last_time_ns_ = message.log_time_ns;
  }
  first_time_ns_ = std::min(first_time_ns_, message.log_time_ns);
  last_time_ns_ = std::max(last_time_ns_, message.log_time_ns);
  ++message_count_;
  ++channel_counts_[message.channel_id];
  if (chunk_records_.size() >= options_.chunk_size_bytes) write_chunk();
}

void Writer::write_chunk() {
  if (chunk_records_.empty()) return;
  ChunkIndexEntry entry{};
  entry.start_ns = chunk_start_ns_;
  entry.end_ns = chunk_end_ns_;
  entry.chunk_offset = position_;
  entry.uncompressed_size = chunk_records_.size();

  std::string body;
  put_le<std::uint64_t>(body, chunk_start_ns_);
  put_le<std::uint64_t>(body, chunk_end_ns_);
  put_le<std::uint64_t>(body, chunk_records_.size());
  put_le<std::uint32_t>(body, crc32(chunk_records_));
  put_string(body, "");  // no compression: the recorder must stay cheap on the vessel
  put_le<std::uint64_t>(body, chunk_records_.size());
  body += chunk_records_;
  write_record(kChunk, body);
  entry.chunk_length = position_ - entry.chunk_offset;

  const std::uint64_t index_start = position_;
  for (auto& [channel_id, entries] : chunk_index_) {
    std::stable_sort(entries.begin(), entries.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    std::string index;
    put_le<std::uint16_t>(index, channel_id);
    put_le<std::uint32_t>(index, static_cast<std::uint32_t>(entries.size() * 16));
    for (const auto& [log_time, offset] : entries) {
      put_le<std::uint64_t>(index, log_time);
      put_le<std::uint64_t>(index, offset);
    }
    entry.message_index_offsets[channel_id] = position_;
    write_record(kMessageIndex, index);
  }
  entry.message_index_length = position_ - index_start;
  chunk_indexes_.push_back(entry);
  chunk_records_.clear();
  chunk_index_.clear();
}

void Writer::flush() {
  if (!out_.is_open()) return;
  write_chunk();
  out_.flush();
}

void Writer::close() {
  if (!out_.is_open()) return;
  write_chunk();
  std::string data_end;
  put_le<std::uint32_t>(data_end, data_crc_state_ ^ 0xFFFFFFFFu);
  write_record(kDataEnd, data_end);

  // Summary section: schemas, channels, statistics, chunk indexes; then the offsets.
  const std::uint64_t summary_start = position_;
  std::uint32_t summary_crc = 0xFFFFFFFFu;
  auto summary_record = [&](std::uint8_t opcode, const std::string& body) {
    const std::string bytes = record(opcode, body);
    summary_crc = crc32_update(summary_crc, bytes.data(), bytes.size());
    write_record(opcode, body);
  };
  struct Group {
    std::uint8_t opcode;
    std::uint64_t start;
    std::uint64_t length;
  };
  std::vector<Group> groups;
  auto group = [&](std::uint8_t opcode, const std::function<void()>& write_group) {
    const std::uint64_t start = position_;
    write_group();
    if (position_ > start) groups.push_back({opcode, start, position_ - start});
  };
  group(kSchema, [&] {
    for (const auto& schema : schemas_) summary_record(kSchema, schema_body(schema));
  });
  group(kChannel, [&] {
    for (const auto& channel : channels_) summary_record(kChannel, channel_body(channel));
  });
  group(kStatistics, [&] {
    std::string stats;
    put_le<std::uint64_t>(stats, message_count_);
    put_le<std::uint16_t>(stats, static_cast<std::uint16_t>(schemas_.size()));
    put_le<std::uint32_t>(stats, static_cast<std::uint32_t>(channels_.size()));
    put_le<std::uint32_t>(stats, 0);  // attachments
    put_le<std::uint32_t>(stats, 0);  // metadata
    put_le<std::uint32_t>(stats, static_cast<std::uint32_t>(chunk_indexes_.size()));
    put_le<std::uint64_t>(stats, first_time_ns_);
    put_le<std::uint64_t>(stats, last_time_ns_);
    std::string counts;
    for (const auto& [channel_id, count] : channel_counts_) {
      put_le<std::uint16_t>(counts, channel_id);
      put_le<std::uint64_t>(counts, count);
    }
    put_le<std::uint32_t>(stats, static_cast<std::uint32_t>(counts.size()));
    stats += counts;
    summary_record(kStatistics, stats);
  });
  group(kChunkIndex, [&] {
    for (const auto& entry : chunk_indexes_) {
      std::string body;
      put_le<std::uint64_t>(body, entry.start_ns);
      put_le<std::uint64_t>(body, entry.end_ns);
      put_le<std::uint64_t>(body, entry.chunk_offset);
      put_le<std::uint64_t>(body, entry.chunk_length);
      std::string offsets;
      for (const auto& [channel_id, offset] : entry.message_index_offsets) {
        put_le<std::uint16_t>(offsets, channel_id);
        put_le<std::uint64_t>(offsets, offset);
      }
      put_le<std::uint32_t>(body, static_cast<std::uint32_t>(offsets.size()));
      body += offsets;
      put_le<std::uint64_t>(body, entry.message_index_length);
      put_string(body, "");
      put_le<std::uint64_t>(body, entry.uncompressed_size);  // compressed size = raw size
      put_le<std::uint64_t>(body, entry.uncompressed_size);
      summary_record(kChunkIndex, body);
    }
  });
  const std::uint64_t summary_offset_start = position_;
  for (const auto& g : groups) {
    std::string body;
    put_u8(body, g.opcode);
    put_le<std::uint64_t>(body, g.start);
    put_le<std::uint64_t>(body, g.length);
    summary_record(kSummaryOffset, body);
  }
  // Footer: the summary CRC covers the summary through the footer's summary_offset_start.
  std::string footer;
  put_le<std::uint64_t>(footer, summary_start);
  put_le<std::uint64_t>(footer, summary_offset_start);
  std::string footer_prefix;
  put_u8(footer_prefix, kFooter);
  put_le<std::uint64_t>(footer_prefix, 20);
  footer_prefix += footer;
  summary_crc = crc32_update(summary_crc, footer_prefix.data(), footer_prefix.size());
  put_le<std::uint32_t>(footer, summary_crc ^ 0xFFFFFFFFu);
  write_record(kFooter, footer);
  const std::string magic(kMagic, sizeof(kMagic));
  out_.write(magic.data(), static_cast<std::streamsize>(magic.size()));
  position_ += magic.size();
  out_.flush();
  out_.close();
}

// ---------------------------------------------------------------- reader

namespace {

class Cursor {
 public:
  Cursor(const char* data, std::size_t size) : data_(data), size_(size) {}
  bool has(std::size_t n) const { return size_ - pos_ >= n; }
  std::size_t remaining() const { return size_ - pos_; }
  template <class T>
  T le() {
    if (!has(sizeof(T))) throw std::out_of_range("short record");
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i) {
      v |= static_cast<std::uint64_t>(static_cast<unsigned char>(data_[pos_ + i])) << (8 * i);
    }
    pos_ += sizeof(T);
    return static_cast<T>(v);
  }
  std::string bytes(std::size_t n) {
    if (!has(n)) throw std::out_of_range("short record");
    std::string out(data_ + pos_, n);
    pos_ += n;
    return out;
  }
  std::string str() { return bytes(le<std::uint32_t>()); }
  std::string rest() { return bytes(remaining()); }

 private:
  const char* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

void read_records(const std::string& data, ReadSummary& summary, bool inside_chunk,
                  const std::function<void(const Message&)>& on_message, bool& data_ended);

void handle_record(std::uint8_t opcode, const std::string& body, ReadSummary& summary,
                   const std::function<void(const Message&)>& on_message, bool& data_ended) {
  Cursor c(body.data(), body.size());
  switch (opcode) {
    case kHeader:
      summary.profile = c.str();
      summary.library = c.str();
      break;
    case kSchema: {
      Schema schema;
      schema.id = c.le<std::uint16_t>();
      schema.name = c.str();
      schema.encoding = c.str();
      schema.data = c.str();
      if (!data_ended) summary.schemas[schema.id] = schema;
      break;
    }
    case kChannel: {
      Channel channel;
      channel.id = c.le<std::uint16_t>();
      channel.schema_id = c.le<std::uint16_t>();
      channel.topic = c.str();
      channel.message_encoding = c.str();
      const std::string map_bytes = c.str();
      Cursor m(map_bytes.data(), map_bytes.size());
      while (m.remaining() > 0) {
        std::string key = m.str();
        channel.metadata[key] = m.str();
      }
      if (!data_ended) summary.channels[channel.id] = channel;
      break;
    }
    case kMessage: {
      Message message;
      message.channel_id = c.le<std::uint16_t>();
      message.sequence = c.le<std::uint32_t>();
      message.log_time_ns = c.le<std::uint64_t>();
      message.publish_time_ns = c.le<std::uint64_t>();
      message.data = c.rest();
      if (summary.message_count == 0) {
        summary.first_time_ns = message.log_time_ns;
        summary.last_time_ns = message.log_time_ns;
      }
      summary.first_time_ns = std::min(summary.first_time_ns, message.log_time_ns);
      summary.last_time_ns = std::max(summary.last_time_ns, message.log_time_ns);
      ++summary.message_count;
      ++summary.message_counts[message.channel_id];
      if (on_message) on_message(message);
      break;
    }
    case kChunk: {
      c.le<std::uint64_t>();  // start time
      c.le<std::uint64_t>();  // end time
      const auto uncompressed_size = c.le<std::uint64_t>();
      const auto crc = c.le<std::uint32_t>();
      const std::string compression = c.str();
      const auto records_size = c.le<std::uint64_t>();
      const std::string records = c.bytes(records_size);
      if (!compression.empty()) throw std::runtime_error("compressed chunks are not supported");
      if (records.size() != uncompressed_size) throw std::runtime_error("chunk size mismatch");
      if (crc != 0 && crc != crc32(records)) throw std::runtime_error("chunk CRC mismatch");
      read_records(records, summary, true, on_message, data_ended);
      break;
    }
    case kDataEnd:
      data_ended = true;
      break;
    default:
      break;  // indexes, statistics, summary offsets: a linear scan does not need them
  }
}

void read_records(const std::string& data, ReadSummary& summary, bool inside_chunk,
                  const std::function<void(const Message&)>& on_message, bool& data_ended) {
  Cursor c(data.data(), data.size());
  while (c.remaining() > 0) {
    if (!c.has(9)) throw std::out_of_range("short record");
    const auto opcode = c.le<std::uint8_t>();
    const auto length = c.le<std::uint64_t>();
    if (!c.has(length)) throw std::out_of_range("short record");
    handle_record(opcode, c.bytes(length), summary, on_message, data_ended);
    (void)inside_chunk;
  }
}

}  // namespace

ReadSummary read(const std::string& path, const std::function<void(const Message&)>& on_message) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("mcap: cannot open " + path);
  const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (file.size() < sizeof(kMagic) ||
      file.compare(0, sizeof(kMagic), kMagic, sizeof(kMagic)) != 0) {
    throw std::runtime_error("mcap: " + path + " is not an MCAP file");
  }
  ReadSummary summary;
  bool data_ended = false;
  std::size_t pos = sizeof(kMagic);
  while (pos < file.size()) {
    if (file.size() - pos == sizeof(kMagic) &&
        file.compare(pos, sizeof(kMagic), kMagic, sizeof(kMagic)) == 0) {
      summary.complete = true;
      break;
    }
    if (file.size() - pos < 9) {
      summary.truncated = true;
      break;
    }
    Cursor head(file.data() + pos, 9);
    const auto opcode = head.le<std::uint8_t>();
    const auto length = head.le<std::uint64_t>();
    if (length > file.size() - pos - 9) {
      summary.truncated = true;
      break;
    }
    const std::string body = file.substr(pos + 9, length);
    // A damaged chunk is skipped whole, so no half-read chunk reaches the caller.
    ReadSummary trial = summary;
    std::vector<Message> chunk_messages;
    try {
      bool trial_ended = data_ended;
      handle_record(
          opcode, body, trial, [&](const Message& m) { chunk_messages.push_back(m); }, trial_ended);
      summary = std::move(trial);
      data_ended = trial_ended;
      if (on_message) {
        for (const auto& m : chunk_messages) on_message(m);
      }
    } catch (const std::exception& error) {
      if (summary.problem.empty()) summary.problem = error.what();
      break;
    }
    pos += 9 + length;
  }
  return summary;
}

}  // namespace usv::mcap
