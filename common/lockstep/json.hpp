#pragma once
// A small JSON writer for campaign results: numbers are written with 9 significant digits,
// and `quantize` rounds a value the same way, so results computed from values read back from
// a file are identical to results computed before writing it (shards merge exactly).
#include <cstdint>
#include <string>
#include <vector>

namespace usv::lockstep {

double quantize(double value);
std::string json_number(double value);
std::string json_string(const std::string& text);

/// Builds one JSON text with indentation; keys and values are appended in order.
class JsonWriter {
 public:
  void begin_object(const std::string& key = "");
  void end_object();
  void begin_array(const std::string& key = "");
  void end_array();
  void number(const std::string& key, double value);
  void integer(const std::string& key, std::int64_t value);
  void boolean(const std::string& key, bool value);
  void text(const std::string& key, const std::string& value);
  /// A compact one-line array of numbers.
  void numbers(const std::string& key, const std::vector<double>& values);
  const std::string& str() const { return out_; }

 private:
  void prefix(const std::string& key);
  std::string out_;
  std::vector<bool> first_;  // per open container: no element written yet
};

}  // namespace usv::lockstep
