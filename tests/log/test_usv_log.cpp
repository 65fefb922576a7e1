// usv-log's commands on a recording written here with the MCAP writer exactly as the
// recorder writes it (IDL schemas, CDR messages), so that every count, rate and value is
// known: info, export of a topic, errors and exit codes, and play onto DDS.
#include <gtest/gtest.h>

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <sstream>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "dds/participant.hpp"
#include "dds/subscriber.hpp"
#include "dds/topics.hpp"
#include "stack_support.hpp"

namespace usv::test {
namespace {

std::string temp_path(const std::string& name) {
  return std::string(USV_BINARY_DIR) + "/tests/usv-log-" + name + "-" + std::to_string(::getpid());
}

template <class T>
std::string serialize(T message) {
  typename idl::TypeSupport<T>::PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&message)());
  type.serialize(&message, &payload);
  return std::string(reinterpret_cast<const char*>(payload.data), payload.length);
}

constexpr std::uint64_t kStartNs = 1'700'000'000'000'000'000ull;

/// A recording: nav/state at 10 Hz for `nav_count` samples, stinger/state at 1 Hz, three
/// health reports, one plan with 20 waypoints. `close` false leaves it as a kill would.
void write_recording(const std::string& path, int nav_count, bool close = true,
                     double nav_period_s = 0.1) {
  mcap::Writer w;
  w.open(path, mcap::WriterOptions{"usv-recovery", "test", 4096});
  std::map<std::string, std::uint16_t> channel;
  for (const dds::TopicInfo& t : dds::all_topics()) {
    const auto schema = w.add_schema(t.type_name, "omgidl", idl::idl_text_for_type(t.type_name));
    channel[t.name] = w.add_channel(schema, t.name, "cdr");
  }
  std::uint32_t sequence = 0;
  auto put = [&](const std::string& topic, std::uint64_t log_ns, std::int64_t stamp,
                 const std::string& bytes) {
    mcap::Message m;
    m.channel_id = channel.at(topic);
    m.sequence = ++sequence;
    m.log_time_ns = log_ns;
    m.publish_time_ns = static_cast<std::uint64_t>(stamp);
    m.data = bytes;
    w.write(m);
  };
  const auto period_ns = static_cast<std::uint64_t>(nav_period_s * 1e9);
  for (int k = 0; k < nav_count; ++k) {
    const std::int64_t stamp = k * 100'000'000;
    msg::NavState n;
    n.stamp_ns(stamp);
    n.seq(static_cast<std::uint64_t>(k + 1));
    n.x_m(0.5 * k);
    n.y_m(-2.0);
    n.u_mps(1.25);
    n.position_valid(true);
    n.heading_valid(true);
    n.velocity_valid(true);
    n.origin_latitude_deg(59.43);
    n.origin_longitude_deg(10.5);
    put("nav/state", kStartNs + static_cast<std::uint64_t>(k) * period_ns, stamp, serialize(n));
    if (k % 10 == 0) {
      msg::StingerState s;
      s.stamp_ns(stamp);
      s.seq(static_cast<std::uint64_t>(k / 10 + 1));
      s.position(msg::RAISED);
      put("stinger/state", kStartNs + static_cast<std::uint64_t>(k) * period_ns + 1000, stamp,
          serialize(s));
    }
    if (k % 20 == 0 && k < 60) {
      msg::Health h;
      h.stamp_ns(stamp);
      h.seq(static_cast<std::uint64_t>(k / 20 + 1));
      h.service("tester");
      h.level(msg::HEALTH_OK);
      h.text("ok, fine");
      put("health", kStartNs + static_cast<std::uint64_t>(k) * period_ns + 2000, stamp,
          serialize(h));
    }
    if (k == 3) {
      msg::PlannedPath p;
      p.stamp_ns(stamp);
      p.seq(1);
      p.plan_id(7);
      for (int i = 0; i < 20; ++i) {
        msg::Waypoint wp;
        wp.x_m(i);
        p.waypoints().push_back(wp);
      }
      put("plan/path", kStartNs + 3 * period_ns + 3000, stamp, serialize(p));
    }
  }
  if (close) {
    w.close();
  } else {
    w.flush();
  }
}

struct ToolRun {
  int code;
  std::string output;
};
/// Runs usv-log to completion. Its output goes through a file: the exit status is known
/// before the pipe reader of Process has necessarily seen the last bytes.
ToolRun usv_log(const std::vector<std::string>& args) {
  const std::string output_file = temp_path("output.txt");
  std::string command = "exec '" + kBin + "usv-log'";
  for (const std::string& a : args) command += " '" + a + "'";
  command += " > '" + output_file + "' 2>&1";
  Process p({"/bin/sh", "-c", command});
  const int code = p.wait(60s);
  std::ifstream in(output_file);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::remove(output_file.c_str());
  return {code, text};
}

std::vector<std::vector<std::string>> read_csv(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    rows.push_back(cells);
  }
  return rows;
}

std::size_t column(const std::vector<std::string>& header, const std::string& name) {
  const auto it = std::find(header.begin(), header.end(), name);
  EXPECT_NE(it, header.end()) << name;
  return static_cast<std::size_t>(it - header.begin());
}

TEST(UsvLogInfo, ListsEveryChannelWithItsCountRateAndTheTimeSpan) {
  const std::string rec = temp_path("info.mcap");
  write_recording(rec, 50);
  const ToolRun r = usv_log({"info", rec});
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("complete"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("messages    59"), std::string::npos) << r.output;  // 50 + 5 + 3 + 1
  EXPECT_NE(r.output.find("4.900 s span"), std::string::npos) << r.output;
  // topic, schema, count, rate: nav/state 50 at 10 Hz, stinger/state 5 at 1 Hz.
  EXPECT_NE(
      r.output.find("nav/state                usv::msg::NavState                 50     10.00"),
      std::string::npos)
      << r.output;
  EXPECT_NE(
      r.output.find("stinger/state            usv::msg::StingerState              5      1.00"),
      std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("sim/truth"), std::string::npos) << "channels without messages listed";
  std::remove(rec.c_str());
}

TEST(UsvLogInfo, AFileCutShortIsReadAndReportedAsTruncated) {
  const std::string rec = temp_path("cut.mcap");
  write_recording(rec, 50, /*close=*/false);
  // Cut it in the middle of the last chunk, as a kill during a write would.
  std::ifstream in(rec, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  std::ofstream(rec, std::ios::binary | std::ios::trunc)
      .write(bytes.data(), static_cast<long>(bytes.size() - 50));
  const ToolRun r = usv_log({"info", rec});
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("truncated"), std::string::npos) << r.output;
  const Recording recording = read_recording(rec);
  EXPECT_GT(recording.messages.at("nav/state").size(), 20u);
  std::remove(rec.c_str());
}

TEST(UsvLogExport, ATopicBecomesOneCsvRowPerMessageWithItsFieldsFlattened) {
  const std::string rec = temp_path("export.mcap");
  const std::string csv = temp_path("export.csv");
  write_recording(rec, 50);
  const ToolRun r = usv_log({"export", rec, "--topic", "nav/state", "--out", csv});
  ASSERT_EQ(r.code, 0) << r.output;
  const auto rows = read_csv(csv);
  ASSERT_EQ(rows.size(), 51u);
  const auto& header = rows[0];
  EXPECT_EQ(header[0], "log_time_s");
  const std::size_t x = column(header, "x_m"), seq = column(header, "seq"),
                    valid = column(header, "position_valid"), t = column(header, "log_time_s");
  for (std::size_t k = 1; k < rows.size(); ++k) {
    ASSERT_EQ(rows[k].size(), header.size());
    EXPECT_DOUBLE_EQ(std::stod(rows[k][x]), 0.5 * static_cast<double>(k - 1));
    EXPECT_EQ(rows[k][seq], std::to_string(k));
    EXPECT_EQ(rows[k][valid], "1");
    EXPECT_NEAR(std::stod(rows[k][t]), 0.1 * static_cast<double>(k - 1), 1e-9);
  }
  std::remove(rec.c_str());
  std::remove(csv.c_str());
}

TEST(UsvLogExport, SequencesAreIndexedUpToTheLimitAndTheRestIsCountedWithANote) {
  const std::string rec = temp_path("seq.mcap");
  const std::string csv = temp_path("seq.csv");
  write_recording(rec, 10);
  const ToolRun r =
      usv_log({"export", rec, "--topic", "plan/path", "--out", csv, "--max-elements", "3"});
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("waypoints has up to 20 elements; the first 3"), std::string::npos)
      << r.output;
  const auto rows = read_csv(csv);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1][column(rows[0], "waypoints.size")], "20");
  EXPECT_EQ(rows[1][column(rows[0], "waypoints[2].x_m")], "2");
  EXPECT_EQ(std::count(rows[0].begin(), rows[0].end(), "waypoints[3].x_m"), 0);
  // Strings with commas are quoted; enums by name.
  const ToolRun h = usv_log({"export", rec, "--topic", "health", "--out", csv});
  ASSERT_EQ(h.code, 0) << h.output;
  std::ifstream in(csv);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find(",HEALTH_OK,"), std::string::npos) << text;
  EXPECT_NE(text.find("\"ok, fine\""), std::string::npos) << text;
  std::remove(rec.c_str());
  std::remove(csv.c_str());
}

TEST(UsvLogErrors, BadInputExitsOneWithTheReasonAndBadUsageExitsTwo) {
  const std::string rec = temp_path("errors.mcap");
  const std::string csv = temp_path("errors.csv");
  write_recording(rec, 5);
  const ToolRun missing = usv_log({"export", rec, "--topic", "no/such", "--out", csv});
  EXPECT_EQ(missing.code, 1);
  EXPECT_NE(missing.output.find("no topic 'no/such'"), std::string::npos) << missing.output;
  EXPECT_NE(missing.output.find("nav/state"), std::string::npos) << "lists the topics it has";
  const std::string text = temp_path("not.mcap");
  std::ofstream(text) << "t,x,y\n0,1,2\n";
  const ToolRun not_mcap = usv_log({"info", text});
  EXPECT_EQ(not_mcap.code, 1);
  EXPECT_NE(not_mcap.output.find("not an MCAP recording"), std::string::npos) << not_mcap.output;
  EXPECT_EQ(usv_log({"info", temp_path("absent.mcap")}).code, 1);
  EXPECT_EQ(usv_log({}).code, 2);
  EXPECT_EQ(usv_log({"frobnicate", rec}).code, 2);
  EXPECT_EQ(usv_log({"info"}).code, 2);
  EXPECT_EQ(usv_log({"export", rec, "--out", csv}).code, 2);  // neither --topic nor --simgap
  EXPECT_EQ(usv_log({"export", rec, "--topic", "nav/state", "--simgap", "--out", csv}).code, 2);
  EXPECT_EQ(usv_log({"play", rec, "--rate", "0"}).code, 2);
  EXPECT_EQ(usv_log({"info", rec, "--bogus"}).code, 2);
  for (const char* command : {"info", "export", "play"}) {
    const ToolRun help = usv_log({command, "--help"});
    EXPECT_EQ(help.code, 0) << command;
    EXPECT_NE(help.output.find("Usage"), std::string::npos) << help.output;
  }
  // A recording without the sim-gap topics says which one is missing.
  const ToolRun simgap = usv_log({"export", rec, "--simgap", "--out", csv});
  EXPECT_EQ(simgap.code, 1);
  EXPECT_NE(simgap.output.find("sim/nav_raw"), std::string::npos) << simgap.output;
  std::remove(rec.c_str());
  std::remove(text.c_str());
}

/// Receives what play sends, with the arrival times.
struct Listener {
  explicit Listener(int domain) : participant({domain, "", "usv_participant", "test_listener"}) {
    dds::Subscriber<msg::NavState>::Options o;
    o.profile = dds::recorder_reader_profile(dds::QosClass::kControl);
    o.validate = [](const msg::NavState&) { return std::string(); };
    o.on_sample = [this](const msg::NavState& n) {
      std::lock_guard<std::mutex> lock(mutex);
      nav_seqs.push_back(n.seq());
      arrivals.push_back(std::chrono::steady_clock::now());
    };
    nav = std::make_unique<dds::Subscriber<msg::NavState>>(participant, "nav/state", o.profile, o);
    dds::Subscriber<msg::StingerState>::Options so;
    so.profile = dds::recorder_reader_profile(dds::QosClass::kEvent);
    so.validate = [](const msg::StingerState&) { return std::string(); };
    so.on_sample = [this](const msg::StingerState&) { ++stinger; };
    stinger_reader = std::make_unique<dds::Subscriber<msg::StingerState>>(
        participant, "stinger/state", so.profile, so);
    dds::Subscriber<msg::Health>::Options ho;
    ho.profile = dds::recorder_reader_profile(dds::QosClass::kHealth);
    ho.validate = [](const msg::Health&) { return std::string(); };
    ho.on_sample = [this](const msg::Health& h) {
      if (h.service().to_string() == "tester") ++health;
    };
    health_reader =
        std::make_unique<dds::Subscriber<msg::Health>>(participant, "health", ho.profile, ho);
  }
  ~Listener() {
    nav.reset();
    stinger_reader.reset();
    health_reader.reset();
  }
  dds::Participant participant;
  std::unique_ptr<dds::Subscriber<msg::NavState>> nav;
  std::unique_ptr<dds::Subscriber<msg::StingerState>> stinger_reader;
  std::unique_ptr<dds::Subscriber<msg::Health>> health_reader;
  std::mutex mutex;
  std::vector<std::uint64_t> nav_seqs;
  std::vector<std::chrono::steady_clock::time_point> arrivals;
  std::atomic<int> stinger{0};
  std::atomic<int> health{0};
};

TEST(UsvLogPlay, SubscribersReceiveEveryRecordedSampleAtTheGivenRate) {
  const std::string rec = temp_path("play.mcap");
  write_recording(rec, 50);  // 4.9 s of log time
  const int domain = dds::domain_id_for_this_process();
  Listener listener(domain);
  // --settle: discovery under a loaded machine can take a while; a volatile keep-last reader
  // that matches late misses the first samples.
  const ToolRun r = usv_log({"play", rec, "--rate", "5", "--settle", "3", "--domain",
                             std::to_string(domain), "--qos", kConfig + "qos/usv_qos.xml"});
  ASSERT_EQ(r.code, 0) << r.output;
  std::this_thread::sleep_for(300ms);
  std::lock_guard<std::mutex> lock(listener.mutex);
  std::string seqs;
  for (const std::uint64_t q : listener.nav_seqs) seqs += " " + std::to_string(q);
  ASSERT_EQ(listener.nav_seqs.size(), 50u) << r.output << "\nreceived:" << seqs;
  for (std::size_t k = 0; k < 50; ++k) EXPECT_EQ(listener.nav_seqs[k], k + 1);
  EXPECT_EQ(listener.stinger.load(), 5);
  EXPECT_EQ(listener.health.load(), 3);
  // 4.9 s of recording at 5x: about 0.98 s from the first to the last sample (1x would be
  // 4.9 s, unpaced a few ms). A loaded machine delays single samples either way.
  const double span =
      std::chrono::duration<double>(listener.arrivals.back() - listener.arrivals.front()).count();
  EXPECT_GT(span, 0.6);
  EXPECT_LT(span, 2.0);
  std::remove(rec.c_str());
}

TEST(UsvLogPlay, OnlyTheChosenTopicsArePlayedAndSigintStopsCleanly) {
  const std::string rec = temp_path("play-stop.mcap");
  write_recording(rec, 60, true, 1.0);  // nav/state once a second for a minute
  const int domain = dds::domain_id_for_this_process();
  Listener listener(domain);
  Process play({kBin + "usv-log", "play", rec, "--topics", "nav/state", "--domain",
                std::to_string(domain), "--qos", kConfig + "qos/usv_qos.xml"});
  ASSERT_TRUE(play.wait_for_output("playing 60 messages on 1 topics", 20s)) << play.output();
  std::this_thread::sleep_for(2500ms);
  play.signal(SIGINT);
  const auto asked = std::chrono::steady_clock::now();
  EXPECT_EQ(play.wait(10s), 0) << play.output();
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - asked).count(), 3.0);
  EXPECT_TRUE(play.wait_for_output("stopped", 5s)) << play.output();
  std::lock_guard<std::mutex> lock(listener.mutex);
  EXPECT_GE(listener.nav_seqs.size(), 2u);
  EXPECT_LE(listener.nav_seqs.size(), 5u);
  EXPECT_EQ(listener.stinger.load(), 0);
  EXPECT_EQ(listener.health.load(), 0);
  std::remove(rec.c_str());
}

}  // namespace
}  // namespace usv::test
