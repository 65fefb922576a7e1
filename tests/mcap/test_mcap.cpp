#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "mcap/mcap.hpp"

namespace {
std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          (name + "_" + std::to_string(::getpid()) + ".mcap"))
      .string();
}

std::uint16_t setup_channel(usv::mcap::Writer& writer, const std::string& topic) {
  const auto schema =
      writer.add_schema("usv::msg::NavState", "omgidl",
                        "module usv { module msg { struct NavState { double x; }; }; };");
  return writer.add_channel(schema, topic, "cdr", {{"qos", "control"}});
}

usv::mcap::Message message(std::uint16_t channel, std::uint64_t t_ns, const std::string& data) {
  usv::mcap::Message m;
  m.channel_id = channel;
  m.sequence = static_cast<std::uint32_t>(t_ns / 1000);
  m.log_time_ns = t_ns;
  m.publish_time_ns = t_ns - 5;
  m.data = data;
  return m;
}
}  // namespace

TEST(Crc32, MatchesTheStandardCheckValue) {
  // The CRC-32/ISO-HDLC check value of "123456789".
  EXPECT_EQ(usv::mcap::crc32("123456789"), 0xCBF43926u);
}

TEST(McapWriter, CleanCloseRoundTripsEveryMessageAndCount) {
  const std::string path = temp_path("roundtrip");
  usv::mcap::Writer writer;
  usv::mcap::WriterOptions options;
  options.chunk_size_bytes = 512;  // several chunks
  writer.open(path, options);
  const auto nav = setup_channel(writer, "nav/state");
  const auto demand = writer.add_channel(1, "control/thrust_demand", "cdr");
  for (int i = 0; i < 300; ++i) {
    writer.write(message(i % 3 == 0 ? demand : nav, 1000 + static_cast<std::uint64_t>(i) * 100,
                         std::string(static_cast<std::size_t>(i % 17), static_cast<char>(i))));
  }
  writer.close();

  std::vector<usv::mcap::Message> seen;
  const auto summary =
      usv::mcap::read(path, [&](const usv::mcap::Message& m) { seen.push_back(m); });
  EXPECT_TRUE(summary.complete);
  EXPECT_FALSE(summary.truncated);
  EXPECT_TRUE(summary.problem.empty()) << summary.problem;
  ASSERT_EQ(seen.size(), 300u);
  EXPECT_EQ(summary.message_counts.at(demand), 100u);
  EXPECT_EQ(summary.message_counts.at(nav), 200u);
  EXPECT_EQ(summary.channels.at(nav).topic, "nav/state");
  EXPECT_EQ(summary.channels.at(nav).metadata.at("qos"), "control");
  EXPECT_EQ(summary.schemas.at(1).encoding, "omgidl");
  EXPECT_EQ(seen[5].data, std::string(5, static_cast<char>(5)));
  EXPECT_EQ(seen[5].publish_time_ns, seen[5].log_time_ns - 5);
  EXPECT_EQ(summary.first_time_ns, 1000u);
  EXPECT_EQ(summary.last_time_ns, 1000u + 299u * 100u);
  std::filesystem::remove(path);
}

TEST(McapWriter, FileCutAnywhereReadsEveryFlushedMessage) {
  const std::string path = temp_path("cut");
  usv::mcap::Writer writer;
  writer.open(path);
  const auto nav = setup_channel(writer, "nav/state");
  for (int i = 0; i < 50; ++i)
    writer.write(message(nav, 100 + static_cast<std::uint64_t>(i), "abc"));
  writer.flush();
  const auto flushed_size = std::filesystem::file_size(path);
  for (int i = 50; i < 80; ++i)
    writer.write(message(nav, 100 + static_cast<std::uint64_t>(i), "abc"));
  writer.close();

  std::ifstream in(path, std::ios::binary);
  const std::string full((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // Every cut after the first flush keeps at least the 50 flushed messages and never yields a
  // partial chunk's messages.
  for (std::size_t cut = flushed_size; cut < full.size(); cut += 7) {
    const std::string cut_path = temp_path("cut_piece");
    std::ofstream(cut_path, std::ios::binary).write(full.data(), static_cast<std::streamsize>(cut));
    const auto summary = usv::mcap::read(cut_path, {});
    EXPECT_FALSE(summary.complete);
    EXPECT_TRUE(summary.message_count == 50u || summary.message_count == 80u)
        << "cut at " << cut << " gave " << summary.message_count;
    std::filesystem::remove(cut_path);
  }
  std::filesystem::remove(path);
}

TEST(McapReader, RejectsAFileThatIsNotMcap) {
  const std::string path = temp_path("notmcap");
  std::ofstream(path) << "t,x,y\n0,1,2\n";
  EXPECT_THROW(usv::mcap::read(path, {}), std::runtime_error);
  std::filesystem::remove(path);
}

TEST(McapReader, StopsAtACorruptChunkAndSaysWhy) {
  const std::string path = temp_path("corrupt");
  usv::mcap::Writer writer;
  writer.open(path);
  const auto nav = setup_channel(writer, "nav/state");
  for (int i = 0; i < 10; ++i)
    writer.write(message(nav, 10 + static_cast<std::uint64_t>(i), "payload"));
  writer.close();
  std::fstream file(path, std::ios::in | std::ios::out | std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  const auto at = bytes.find("payload");
  ASSERT_NE(at, std::string::npos);
  file.seekp(static_cast<std::streamoff>(at));
  file.write("PAYLOAD", 7);
  file.close();
  const auto summary = usv::mcap::read(path, {});
  EXPECT_EQ(summary.message_count, 0u);
  EXPECT_EQ(summary.problem, "chunk CRC mismatch");
  std::filesystem::remove(path);
}

namespace {
std::string run_reference_reader(const std::string& path, bool stream) {
#ifdef USV_NODE_EXE
  const std::string command = std::string("NODE_PATH='") + USV_NODE_PATH + "' '" + USV_NODE_EXE +
                              "' '" + USV_REFERENCE_READER + "' '" + path + "'" +
                              (stream ? " --stream" : "") + " 2>&1";
  std::string output;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return "popen failed";
  char buffer[512];
  while (std::fgets(buffer, sizeof(buffer), pipe) != nullptr) output += buffer;
  ::pclose(pipe);
  return output;
#else
  (void)path;
  (void)stream;
  return "node was not found when the project was configured (deploy/setup.sh installs it)";
#endif
}
}  // namespace

TEST(McapWriter, ReferenceReaderAgreesOnEveryCount) {
  const std::string path = temp_path("reference");
  usv::mcap::Writer writer;
  usv::mcap::WriterOptions options;
  options.chunk_size_bytes = 700;
  writer.open(path, options);
  const auto nav = setup_channel(writer, "nav/state");
  const auto status = writer.add_channel(1, "jet/status", "cdr");
  for (int i = 0; i < 400; ++i) {
    writer.write(message(i % 4 == 0 ? status : nav, 5000 + static_cast<std::uint64_t>(i) * 10,
                         std::string(24, 'q')));
  }
  writer.flush();
  const std::string flushed = run_reference_reader(path, true);
  EXPECT_NE(flushed.find("\"messages\":400,"), std::string::npos) << flushed;
  writer.close();
  const std::string indexed = run_reference_reader(path, false);
  EXPECT_NE(indexed.find("\"indexed\":true,\"messages\":400,\"statistics_messages\":400,"
                         "\"per_topic\":{\"jet/status\":100,\"nav/state\":300}"),
            std::string::npos)
      << indexed;
  std::filesystem::remove(path);
}
