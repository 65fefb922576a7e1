// usv-log: looks into, exports and plays back the stack's recordings (MCAP files written by
// usv-recorder).
//   info   REC                               channels, counts, rates, time span, integrity
//   export REC --topic T --out F.csv         one topic, fields flattened from its schema
//   export REC --simgap --out F.csv          the sim-vs-measured log (adapter/simgap_export)
//   play   REC [--rate X] [--domain D] ...   the samples back onto DDS, paced by log time
// Topic export is driven by the "omgidl" schema each channel carries (common/omgidl), so it
// works for every topic type without a table of per-type exporters.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "adapter/recording.hpp"
#include "adapter/simgap_export.hpp"
#include "cli/args.hpp"
#include "dds/domain.hpp"
#include "dds/participant.hpp"
#include "dds/publisher.hpp"
#include "dds/raw_type.hpp"
#include "dds/stop_signal.hpp"
#include "dds/topics.hpp"
#include "omgidl/omgidl.hpp"

namespace usv {
namespace {

constexpr int kExitOk = 0;
constexpr int kExitBadInput = 1;
constexpr int kExitUsage = 2;

/// A failure the user can fix (bad file, unknown topic): printed, exit 1.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

const char* const kOverview =
    "usv-log: look into, export and play back recordings of the stack (MCAP, usv-recorder).\n"
    "\n"
    "Usage:\n"
    "  usv-log info   REC\n"
    "  usv-log export REC --topic TOPIC --out FILE.csv [--max-elements N]\n"
    "  usv-log export REC --simgap --out FILE.csv [--stinger command|state]\n"
    "  usv-log play   REC [--rate X] [--domain D] [--qos FILE] [--topics T1,T2,...]\n"
    "\n"
    "`usv-log COMMAND --help` describes a command. Exit codes: 0 ok, 1 bad input (not a\n"
    "recording, unknown topic, undecodable data), 2 bad arguments.\n";

/// Parses the options of a subcommand (argv after the recording path).
int parse(cli::ArgParser& args, const std::vector<std::string>& rest) {
  std::vector<std::string> storage{"usv-log"};
  storage.insert(storage.end(), rest.begin(), rest.end());
  std::vector<char*> argv;
  for (auto& s : storage) argv.push_back(s.data());
  const std::string result = args.parse(static_cast<int>(argv.size()), argv.data());
  if (result.empty()) return -1;
  if (result == "help") {
    std::cout << args.usage();
    return kExitOk;
  }
  std::cerr << "usv-log: " << result << "\n\n" << args.usage();
  return kExitUsage;
}

adapter::Recording open_recording(const std::string& path) {
  if (!std::ifstream(path).good()) throw InputError(path + ": cannot open the file");
  if (!adapter::is_mcap_file(path)) {
    throw InputError(path + ": not an MCAP recording (no MCAP magic at the start)");
  }
  try {
    return adapter::read_recording(path);
  } catch (const std::exception& e) {
    throw InputError(path + ": " + e.what());
  }
}

double seconds(std::uint64_t ns) { return static_cast<double>(ns) * 1e-9; }

std::string available_topics(const adapter::Recording& recording) {
  std::string out;
  for (const auto& [id, channel] : recording.summary.channels) {
    out += (out.empty() ? "" : ", ") + channel.topic;
  }
  return out.empty() ? "(none)" : out;
}

// ---------------------------------------------------------------------------------------------
// info
// ---------------------------------------------------------------------------------------------

int info(const std::string& path) {
  const adapter::Recording recording = open_recording(path);
  const mcap::ReadSummary& s = recording.summary;
  std::printf("file        %s\n", path.c_str());
  std::printf("profile     %s (written by %s)\n", s.profile.empty() ? "-" : s.profile.c_str(),
              s.library.empty() ? "-" : s.library.c_str());
  std::printf("state       %s\n", s.complete    ? "complete (summary and footer present)"
                                  : s.truncated ? "truncated (writer stopped mid-file: read up "
                                                  "to the last complete chunk)"
                                                : "incomplete (no footer)");
  if (!s.problem.empty()) std::printf("problem     %s\n", s.problem.c_str());
  const double span = s.message_count > 0 ? seconds(s.last_time_ns - s.first_time_ns) : 0.0;
  std::printf("messages    %llu\n", static_cast<unsigned long long>(s.message_count));
  std::printf("log time    %.3f s span (%.3f .. %.3f s since the epoch)\n", span,
              seconds(s.first_time_ns), seconds(s.last_time_ns));
  std::uint64_t pub_first = 0, pub_last = 0;
  for (const auto& [topic, list] : recording.messages) {
    if (topic == dds::topics::kHealth.name) continue;  // health is stamped by each service's clock
    for (const mcap::Message& m : list) {
      if (m.publish_time_ns == 0) continue;
      pub_first = pub_first == 0 ? m.publish_time_ns : std::min(pub_first, m.publish_time_ns);
      pub_last = std::max(pub_last, m.publish_time_ns);
    }
  }
  std::printf("stack time  %.3f .. %.3f s (message stamps)\n", seconds(pub_first),
              seconds(pub_last));
  std::printf("\n%-24s %-28s %8s %9s\n", "topic", "schema", "count", "rate_hz");
  for (const auto& [id, channel] : s.channels) {
    const auto schema = s.schemas.find(channel.schema_id);
    const auto it = recording.messages.find(channel.topic);
    const std::size_t count = it == recording.messages.end() ? 0 : it->second.size();
    double rate = 0.0;
    if (count >= 2) {
      const double channel_span =
          seconds(it->second.back().log_time_ns - it->second.front().log_time_ns);
      if (channel_span > 0.0) rate = static_cast<double>(count - 1) / channel_span;
    }
    std::printf("%-24s %-28s %8zu %9.2f\n", channel.topic.c_str(),
                schema == s.schemas.end() ? "?" : schema->second.name.c_str(), count, rate);
  }
  return kExitOk;
}

// ---------------------------------------------------------------------------------------------
// export
// ---------------------------------------------------------------------------------------------

std::string csv_cell(const omgidl::Field& field) {
  if (!field.is_text) return field.value;
  if (field.value.find_first_of(",\"\n\r") == std::string::npos) return field.value;
  std::string out = "\"";
  for (char c : field.value) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

int export_topic(const std::string& path, const std::string& topic, const std::string& out_path,
                 int max_elements) {
  const adapter::Recording recording = open_recording(path);
  const mcap::Channel* channel = nullptr;
  for (const auto& [id, c] : recording.summary.channels) {
    if (c.topic == topic) channel = &c;
  }
  if (channel == nullptr) {
    throw InputError(path + ": no topic '" + topic + "' (topics: " + available_topics(recording) +
                     ")");
  }
  const auto schema_it = recording.summary.schemas.find(channel->schema_id);
  if (schema_it == recording.summary.schemas.end() || schema_it->second.encoding != "omgidl" ||
      channel->message_encoding != "cdr") {
    throw InputError(path + ": topic '" + topic +
                     "' has no omgidl schema with cdr messages; cannot decode it");
  }
  omgidl::Schema schema;
  try {
    schema = omgidl::Schema::parse(schema_it->second.data);
  } catch (const omgidl::Error& e) {
    throw InputError(path + ": schema of '" + topic + "': " + e.what());
  }
  const std::string& type = schema_it->second.name;
  if (!schema.has_struct(type)) {
    throw InputError(path + ": the schema of '" + topic + "' does not define '" + type + "'");
  }

  // Pass 1: decode every message, note the longest sequences.
  const auto limit = static_cast<std::size_t>(max_elements);
  std::vector<std::pair<std::uint64_t, std::vector<omgidl::Field>>> rows;
  std::map<std::string, std::size_t> lengths, longest;
  std::size_t undecodable = 0;
  std::string first_problem;
  const auto it = recording.messages.find(topic);
  if (it != recording.messages.end()) {
    for (const mcap::Message& m : it->second) {
      try {
        std::vector<omgidl::Field> fields = omgidl::flatten(schema, type, m.data, limit);
        for (const omgidl::Field& f : fields) {
          const std::size_t dot = f.path.size() > 5 ? f.path.size() - 5 : 0;
          if (dot > 0 && f.path.compare(dot, 5, ".size") == 0) {
            const std::string seq = f.path.substr(0, dot);
            const std::size_t n = std::stoul(f.value);
            longest[seq] = std::max(longest[seq], n);
            lengths[seq] = std::max(lengths[seq], std::min(n, limit));
          }
        }
        rows.emplace_back(m.log_time_ns, std::move(fields));
      } catch (const omgidl::Error& e) {
        if (undecodable++ == 0) first_problem = e.what();
      }
    }
  }
  const std::vector<std::string> columns = omgidl::columns(schema, type, lengths);
  std::map<std::string, std::size_t> column_index;
  for (std::size_t c = 0; c < columns.size(); ++c) column_index[columns[c]] = c;

  std::ofstream out(out_path);
  if (!out) throw InputError(out_path + ": cannot write the file");
  out << "log_time_s";
  for (const std::string& c : columns) out << "," << c;
  out << "\n";
  const std::uint64_t t0 = recording.summary.first_time_ns;
  char time_text[64];
  std::vector<std::string> cells(columns.size());
  for (const auto& [log_time, fields] : rows) {
    std::fill(cells.begin(), cells.end(), std::string());
    for (const omgidl::Field& f : fields) {
      const auto c = column_index.find(f.path);
      if (c != column_index.end()) cells[c->second] = csv_cell(f);
    }
    std::snprintf(time_text, sizeof time_text, "%.9f",
                  static_cast<double>(static_cast<std::int64_t>(log_time - t0)) * 1e-9);
    out << time_text;
    for (const std::string& cell : cells) out << "," << cell;
    out << "\n";
  }
  out.close();
  if (!out) throw InputError(out_path + ": write error");
  std::fprintf(stderr, "usv-log: %s: %zu messages, %zu columns -> %s\n", topic.c_str(), rows.size(),
               columns.size() + 1, out_path.c_str());
  std::fprintf(stderr,
               "usv-log: log_time_s is seconds since the recording's first message; stamp_ns "
               "is the stack clock\n");
  for (const auto& [seq, n] : longest) {
    if (n > limit) {
      std::fprintf(stderr,
                   "usv-log: note: %s has up to %zu elements; the first %zu are exported "
                   "(--max-elements), %s.size gives the count\n",
                   seq.c_str(), n, limit, seq.c_str());
    }
  }
  if (undecodable > 0) {
    std::fprintf(stderr, "usv-log: note: %zu messages did not decode and were skipped (%s)\n",
                 undecodable, first_problem.c_str());
  }
  return kExitOk;
}

int export_simgap(const std::string& path, const std::string& out_path,
                  const adapter::SimgapExportOptions& options) {
  const adapter::Recording recording = open_recording(path);
  std::vector<std::string> notes;
  simgap::Log log;
  try {
    log = adapter::to_simgap_log(recording, options, &notes);
    simgap::write_log(out_path, log);
  } catch (const simgap::LogError& e) {
    throw InputError(path + ": " + e.what());
  }
  for (const std::string& n : notes) std::fprintf(stderr, "usv-log: note: %s\n", n.c_str());
  std::fprintf(stderr, "usv-log: %zu rows at 10 Hz (%.1f s) -> %s\n", log.size(), log.duration_s(),
               out_path.c_str());
  return kExitOk;
}

// ---------------------------------------------------------------------------------------------
// play
// ---------------------------------------------------------------------------------------------

struct PlayOptions {
  double rate = 1.0;
  int domain = -1;
  std::string qos_file;
  std::string topics;
  std::string clock = "log";
  double settle_s = 1.0;
};

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

/// One topic's writer: raw bytes as recorded; health (keyed by service) through its typed
/// writer, keeping the recorded sequence numbers.
class TopicWriter {
 public:
  TopicWriter(dds::Participant& participant, const dds::TopicInfo& topic) {
    const std::string profile = dds::writer_profile(topic.qos);
    if (topic.keyed) {
      if (topic.name != dds::topics::kHealth.name) {
        throw InputError("keyed topic '" + topic.name + "' cannot be played back");
      }
      health_ = std::make_unique<dds::Publisher<msg::Health>>(participant, topic.name, profile);
    } else {
      raw_ = std::make_unique<dds::RawWriter>(participant, topic.name, topic.type_name, profile);
    }
  }
  /// Waits until the reliable readers acknowledged what was written (or `timeout`).
  void wait_for_acknowledgments(const eprosima::fastrtps::Duration_t& timeout) {
    (raw_ ? raw_->native() : health_->native())->wait_for_acknowledgments(timeout);
  }
  bool write(const mcap::Message& m) {
    if (raw_) return raw_->write(std::vector<std::uint8_t>(m.data.begin(), m.data.end()));
    msg::Health h;
    if (!adapter::decode(m.data, h)) return false;
    return health_->native()->write(&h);
  }

 private:
  std::unique_ptr<dds::RawWriter> raw_;
  std::unique_ptr<dds::Publisher<msg::Health>> health_;
};

int play(const std::string& path, const PlayOptions& options) {
  const adapter::Recording recording = open_recording(path);
  std::map<std::string, dds::TopicInfo> known;
  for (const dds::TopicInfo& t : dds::all_topics()) known.emplace(t.name, t);
  std::set<std::string> chosen;
  if (!options.topics.empty()) {
    for (const std::string& t : split(options.topics)) {
      if (recording.messages.count(t) == 0) {
        throw InputError(path + ": no messages on topic '" + t +
                         "' (topics: " + available_topics(recording) + ")");
      }
      if (known.count(t) == 0) throw InputError("'" + t + "' is not a topic of the stack");
      chosen.insert(t);
    }
  } else {
    for (const auto& [topic, list] : recording.messages) {
      if (known.count(topic) != 0) {
        chosen.insert(topic);
      } else {
        std::fprintf(stderr, "usv-log: note: '%s' is not a topic of the stack: not played\n",
                     topic.c_str());
      }
    }
  }
  const bool by_publish_time = options.clock == "publish";
  struct Item {
    std::uint64_t t_ns;
    const std::string* topic;
    const mcap::Message* message;
  };
  std::vector<Item> items;
  for (const std::string& t : chosen) {
    for (const mcap::Message& m : recording.messages.at(t)) {
      items.push_back({by_publish_time ? m.publish_time_ns : m.log_time_ns, &t, &m});
    }
  }
  std::stable_sort(items.begin(), items.end(),
                   [](const Item& a, const Item& b) { return a.t_ns < b.t_ns; });
  if (items.empty()) throw InputError(path + ": nothing to play");

  auto& stop = dds::StopSignal::install();
  dds::ParticipantOptions po;
  po.domain_id = options.domain >= 0 ? options.domain : dds::domain_id_from_env(0);
  po.qos_file = options.qos_file;
  po.name = "usv_log_play";
  dds::Participant participant(po);
  std::map<std::string, std::unique_ptr<TopicWriter>> writers;
  for (const std::string& t : chosen) {
    writers[t] = std::make_unique<TopicWriter>(participant, known.at(t));
  }
  // Let discovery match the readers that are already there before the first sample.
  stop.wait_for(std::chrono::duration_cast<std::chrono::nanoseconds>(
      std::chrono::duration<double>(options.settle_s)));

  const std::uint64_t t0 = items.front().t_ns;
  const double span_s = seconds(items.back().t_ns - t0);
  std::fprintf(stderr, "usv-log: playing %zu messages on %zu topics (%.1f s at %gx) on domain %d\n",
               items.size(), chosen.size(), span_s, options.rate, po.domain_id);
  const bool tty = ::isatty(STDERR_FILENO) != 0;
  const auto start = std::chrono::steady_clock::now();
  auto next_progress = start;
  std::size_t sent = 0, failed = 0;
  std::map<std::string, std::size_t> per_topic;
  for (const Item& item : items) {
    const auto due =
        start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                    std::chrono::duration<double>(seconds(item.t_ns - t0) / options.rate));
    const auto now = std::chrono::steady_clock::now();
    if (due > now && stop.wait_for(due - now)) break;
    if (stop.requested()) break;
    if (writers.at(*item.topic)->write(*item.message)) {
      ++sent;
      ++per_topic[*item.topic];
    } else {
      ++failed;
    }
    if (std::chrono::steady_clock::now() >= next_progress) {
      next_progress += std::chrono::seconds(1);
      std::fprintf(stderr, "%splay: %7.1f / %.1f s recorded, %zu messages sent%s", tty ? "\r" : "",
                   seconds(item.t_ns - t0), span_s, sent, tty ? "" : "\n");
    }
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::fprintf(stderr, "%susv-log: %s: %zu messages sent in %.1f s%s", tty ? "\n" : "",
               stop.requested() ? "stopped" : "done", sent, wall,
               failed > 0 ? (", " + std::to_string(failed) + " writes failed").c_str() : "");
  std::string counts;
  for (const auto& [t, n] : per_topic) counts += " " + t + "=" + std::to_string(n);
  std::fprintf(stderr, ";%s\n", counts.c_str());
  // Reliable readers get the last samples before the writers go.
  for (auto& [t, w] : writers) w->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(2, 0));
  writers.clear();
  return kExitOk;
}

int run(int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    std::cout << kOverview;
    return argc < 2 ? kExitUsage : kExitOk;
  }
  const std::string command = argv[1];
  // usv-log COMMAND REC [options]: the recording comes right after the command.
  std::string recording;
  std::vector<std::string> rest;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (i == 2 && !a.empty() && a[0] != '-') {
      recording = a;
    } else {
      rest.push_back(a);
    }
  }
  const bool wants_help = std::find(rest.begin(), rest.end(), "--help") != rest.end() ||
                          std::find(rest.begin(), rest.end(), "-h") != rest.end();
  auto need_recording = [&](cli::ArgParser& args) {
    if (recording.empty() && !wants_help) {
      std::cerr << "usv-log " << command << ": the recording (REC) is missing\n\n" << args.usage();
      return false;
    }
    return true;
  };

  if (command == "info") {
    cli::ArgParser args("usv-log info REC",
                        "Channels of a recording (topic, schema, count, rate), its time span and "
                        "whether it is complete or was cut short.");
    args.epilog("Exit codes: 0 ok, 1 not a recording, 2 bad arguments.");
    if (const int r = parse(args, rest); r >= 0) return r;
    if (!need_recording(args)) return kExitUsage;
    return info(recording);
  }
  if (command == "export") {
    std::string topic, out;
    bool simgap = false;
    int max_elements = 16;
    std::string stinger = "command";
    int latency = 1;
    cli::ArgParser args("usv-log export REC",
                        "One topic to CSV (columns: log_time_s, then the message's fields, "
                        "nested structs as dotted names, sequences as NAME.size and "
                        "NAME[i]...), or the whole recording as a sim-gap log (--simgap).");
    args.option("--topic", topic, "topic to export, e.g. nav/state", "TOPIC");
    args.option("--out", out, "CSV file to write", "FILE", /*required=*/true);
    args.option("--max-elements", max_elements,
                "sequence elements exported per message (more are counted in NAME.size)", "N");
    args.flag("--simgap", simgap,
              "write the sim-vs-measured log (t,x,y,psi,u,v,r,tau_x,tau_y,tau_n,stinger) at the "
              "10 Hz loop: navigation, the demands in effect at the jets, the Stinger");
    args.option("--stinger", stinger,
                "sim-gap Stinger column: 'command' (1 from the step a lower command acted; "
                "replay with usv-replay --stinger commanded) or 'state' (1 while at least half "
                "submerged)",
                "MODE");
    args.option("--chain-latency-ticks", latency,
                "sim-gap demand timing: the demand stamped at tick k acts from tick k+N (1 in "
                "the simulation stack, 0 for jets that act on receipt)",
                "N");
    args.epilog(
        "Examples:\n  usv-log export run.mcap --topic sim/truth --out truth.csv\n"
        "  usv-log export run.mcap --simgap --out run_simgap.csv\n"
        "Exit codes: 0 ok, 1 bad input (not a recording, no such topic), 2 bad arguments.");
    if (const int r = parse(args, rest); r >= 0) return r;
    if (!need_recording(args)) return kExitUsage;
    if (simgap == !topic.empty()) {
      std::cerr << "usv-log export: give exactly one of --topic and --simgap\n\n" << args.usage();
      return kExitUsage;
    }
    if (max_elements < 0) {
      std::cerr << "usv-log export: --max-elements must be >= 0\n";
      return kExitUsage;
    }
    if (simgap) {
      if (stinger != "command" && stinger != "state") {
        std::cerr << "usv-log export: --stinger must be 'command' or 'state', not '" << stinger
                  << "'\n";
        return kExitUsage;
      }
      if (latency < 0 || latency > 10) {
        std::cerr << "usv-log export: --chain-latency-ticks must be in 0..10\n";
        return kExitUsage;
      }
      adapter::SimgapExportOptions options;
      options.stinger =
          stinger == "command" ? adapter::StingerColumn::kCommand : adapter::StingerColumn::kState;
      options.chain_latency_ticks = latency;
      return export_simgap(recording, out, options);
    }
    return export_topic(recording, topic, out, max_elements);
  }
  if (command == "play") {
    PlayOptions options;
    cli::ArgParser args("usv-log play REC",
                        "Publishes the recorded samples back onto DDS (each topic with its "
                        "writer QoS), paced by their log times at --rate times real time, so "
                        "services and DDS tools see them. SIGINT stops cleanly.");
    args.option("--rate", options.rate, "playback speed, 1 = as recorded (0.01 .. 1000)", "X");
    args.option("--domain", options.domain, "DDS domain id (default: USV_DDS_DOMAIN, else 0)", "D");
    args.option("--qos", options.qos_file,
                "Fast DDS XML profiles (default: USV_QOS_FILE, else config/qos/usv_qos.xml)",
                "FILE");
    args.option("--topics", options.topics, "only these topics, comma-separated", "T1,T2,...");
    args.option("--clock", options.clock,
                "pace by 'log' time (when the recorder received each sample) or 'publish' "
                "time (the messages' stack-clock stamps, e.g. for a synchronous-mode run)",
                "log|publish");
    args.option("--settle", options.settle_s,
                "wait this long for readers to be discovered before the first sample [s]",
                "SECONDS");
    args.epilog(
        "Example:\n  usv-log play run.mcap --rate 5 --topics nav/state,jet/thrust_demand\n"
        "Exit codes: 0 done or stopped by SIGINT/SIGTERM, 1 bad input, 2 bad arguments.");
    if (const int r = parse(args, rest); r >= 0) return r;
    if (!need_recording(args)) return kExitUsage;
    if (!(options.rate >= 0.01 && options.rate <= 1000.0)) {
      std::cerr << "usv-log play: --rate must be in 0.01 .. 1000, not " << options.rate << "\n";
      return kExitUsage;
    }
    if (options.domain > dds::kMaxDomainId) {
      std::cerr << "usv-log play: --domain must be in 0.." << dds::kMaxDomainId << "\n";
      return kExitUsage;
    }
    if (options.clock != "log" && options.clock != "publish") {
      std::cerr << "usv-log play: --clock must be 'log' or 'publish'\n";
      return kExitUsage;
    }
    if (!(options.settle_s >= 0.0 && options.settle_s <= 60.0)) {
      std::cerr << "usv-log play: --settle must be in 0 .. 60 s\n";
      return kExitUsage;
    }
    return play(recording, options);
  }
  std::cerr << "usv-log: unknown command '" << command << "'\n\n" << kOverview;
  return kExitUsage;
}

}  // namespace
}  // namespace usv

int main(int argc, char** argv) {
  try {
    return usv::run(argc, argv);
  } catch (const usv::InputError& e) {
    std::cerr << "usv-log: " << e.what() << "\n";
    return usv::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "usv-log: " << e.what() << "\n";
    return usv::kExitBadInput;
  }
}
