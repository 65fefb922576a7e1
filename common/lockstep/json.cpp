#include "lockstep/json.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace usv::lockstep {

std::string json_number(double value) {
  if (!std::isfinite(value)) return "null";
  char buffer[40];
  std::snprintf(buffer, sizeof(buffer), "%.9g", value);
  return buffer;
}

double quantize(double value) {
  if (!std::isfinite(value)) return value;
  return std::strtod(json_number(value).c_str(), nullptr);
}

std::string json_string(const std::string& text) {
  std::string out = "\"";
  for (const char ch : text) {
    switch (ch) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(ch) < 0x20) {
          char buffer[8];
          std::snprintf(buffer, sizeof(buffer), "\\u%04x", ch);
          out += buffer;
        } else {
          out += ch;
        }
    }
  }
  return out + "\"";
}

void JsonWriter::prefix(const std::string& key) {
  if (!first_.empty()) {
    if (!first_.back()) out_ += ",";
    first_.back() = false;
    out_ += "\n" + std::string(2 * first_.size(), ' ');
  }
  if (!key.empty()) out_ += json_string(key) + ": ";
}

void JsonWriter::begin_object(const std::string& key) {
  prefix(key);
  out_ += "{";
  first_.push_back(true);
}

void JsonWriter::end_object() {
  const bool empty = first_.back();
  first_.pop_back();
  if (!empty) out_ += "\n" + std::string(2 * first_.size(), ' ');
  out_ += "}";
  if (first_.empty()) out_ += "\n";
}

void JsonWriter::begin_array(const std::string& key) {
  prefix(key);
  out_ += "[";
  first_.push_back(true);
}

void JsonWriter::end_array() {
  const bool empty = first_.back();
  first_.pop_back();
  if (!empty) out_ += "\n" + std::string(2 * first_.size(), ' ');
  out_ += "]";
}

void JsonWriter::number(const std::string& key, double value) {
  prefix(key);
  out_ += json_number(value);
}

void JsonWriter::integer(const std::string& key, std::int64_t value) {
  prefix(key);
  out_ += std::to_string(value);
}

void JsonWriter::boolean(const std::string& key, bool value) {
  prefix(key);
  out_ += value ? "true" : "false";
}

void JsonWriter::text(const std::string& key, const std::string& value) {
  prefix(key);
  out_ += json_string(value);
}

void JsonWriter::numbers(const std::string& key, const std::vector<double>& values) {
  prefix(key);
  out_ += "[";
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) out_ += ", ";
    out_ += json_number(values[i]);
  }
  out_ += "]";
}

}  // namespace usv::lockstep
