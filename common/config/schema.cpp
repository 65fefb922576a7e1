#include "config/schema.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace usv::config {

namespace {

std::string where(const std::string& source, const YAML::Node& node) {
  std::ostringstream out;
  out << source;
  const YAML::Mark mark = node.Mark();
  if (!mark.is_null()) out << ":" << (mark.line + 1);
  return out.str();
}

std::string format_number(double value) {
  std::ostringstream out;
  out << std::setprecision(12) << value;
  return out.str();
}

std::string scalar_text(const YAML::Node& node) {
  if (node.IsScalar()) return node.Scalar();
  if (node.IsSequence()) return "[sequence]";
  if (node.IsMap()) return "{mapping}";
  return "null";
}

[[noreturn]] void fail(const std::string& source, const YAML::Node& node, const std::string& key,
                       const std::string& reason) {
  std::ostringstream out;
  out << where(source, node) << ": key '" << key << "' = " << scalar_text(node) << ": " << reason;
  throw ConfigError(out.str());
}

double parse_number(const YAML::Node& node, const std::string& source, const std::string& key) {
  if (!node.IsScalar()) fail(source, node, key, "expected a number");
  const std::string& text = node.Scalar();
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    fail(source, node, key, "expected a number");
  }
  if (used != text.size()) fail(source, node, key, "expected a number");
  if (!std::isfinite(value)) fail(source, node, key, "expected a finite number");
  return value;
}

void check_range(double value, const Range& range, const std::string& unit, const YAML::Node& node,
                 const std::string& source, const std::string& key) {
  if (value < range.min || value > range.max) {
    fail(source, node, key,
         "out of range [" + format_number(range.min) + ", " + format_number(range.max) + "]" +
             (unit.empty() ? "" : " " + unit));
  }
}

std::string range_text(const Range& range) {
  return "[" + format_number(range.min) + ", " + format_number(range.max) + "]";
}

}  // namespace

struct Schema::Entry {
  std::string key;
  std::string type;
  std::string unit;
  std::string description;
  std::string range;
  std::string default_text;
  std::function<void(const YAML::Node&, const std::string&, const std::string&)> assign;
  std::function<void(YAML::Emitter&)> emit;
  std::unique_ptr<Schema> children;  // set for groups only
};

Schema::Schema() = default;
Schema::~Schema() = default;
Schema::Schema(Schema&&) noexcept = default;
Schema& Schema::operator=(Schema&&) noexcept = default;

void Schema::add(std::unique_ptr<Entry> entry) {
  for (const auto& existing : entries_) {
    if (existing->key == entry->key) {
      throw std::logic_error("parameter '" + entry->key + "' declared twice");
    }
  }
  entries_.push_back(std::move(entry));
}

void Schema::number(const std::string& key, double& field, double default_value, Range range,
                    const std::string& unit, const std::string& description) {
  if (default_value < range.min || default_value > range.max) {
    throw std::logic_error("default of '" + key + "' is outside its range");
  }
  field = default_value;
  auto entry = std::make_unique<Entry>();
  entry->key = key;
  entry->type = "number";
  entry->unit = unit;
  entry->description = description;
  entry->range = range_text(range);
  entry->default_text = format_number(default_value);
  double* target = &field;
  entry->assign = [target, range, unit](const YAML::Node& node, const std::string& source,
                                        const std::string& full_key) {
    const double value = parse_number(node, source, full_key);
    check_range(value, range, unit, node, source, full_key);
    *target = value;
  };
  entry->emit = [target](YAML::Emitter& out) { out << YAML::Value << *target; };
  add(std::move(entry));
}

void Schema::integer(const std::string& key, int& field, int default_value, Range range,
                     const std::string& unit, const std::string& description) {
  if (default_value < range.min || default_value > range.max) {
    throw std::logic_error("default of '" + key + "' is outside its range");
  }
  field = default_value;
  auto entry = std::make_unique<Entry>();
  entry->key = key;
  entry->type = "integer";
  entry->unit = unit;
  entry->description = description;
  entry->range = range_text(range);
  entry->default_text = std::to_string(default_value);
  int* target = &field;
  entry->assign = [target, range, unit](const YAML::Node& node, const std::string& source,
                                        const std::string& full_key) {
    const double value = parse_number(node, source, full_key);
    if (std::floor(value) != value) fail(source, node, full_key, "expected an integer");
    check_range(value, range, unit, node, source, full_key);
    *target = static_cast<int>(value);
  };
  entry->emit = [target](YAML::Emitter& out) { out << YAML::Value << *target; };
  add(std::move(entry));
}

void Schema::flag(const std::string& key, bool& field, bool default_value,
                  const std::string& description) {
  field = default_value;
  auto entry = std::make_unique<Entry>();
  entry->key = key;
  entry->type = "bool";
  entry->description = description;
  entry->default_text = default_value ? "true" : "false";
  bool* target = &field;
  entry->assign = [target](const YAML::Node& node, const std::string& source,
                           const std::string& full_key) {
    if (!node.IsScalar()) fail(source, node, full_key, "expected true or false");
    const std::string& text = node.Scalar();
    if (text == "true" || text == "True" || text == "yes" || text == "on") {
      *target = true;
    } else if (text == "false" || text == "False" || text == "no" || text == "off") {
      *target = false;
    } else {
      fail(source, node, full_key, "expected true or false");
    }
  };
  entry->emit = [target](YAML::Emitter& out) { out << YAML::Value << *target; };
  add(std::move(entry));
}

void Schema::text(const std::string& key, std::string& field, const std::string& default_value,
                  const std::vector<std::string>& choices, const std::string& description) {
  field = default_value;
  auto entry = std::make_unique<Entry>();
  entry->key = key;
  entry->type = "string";
  entry->description = description;
  entry->default_text = "\"" + default_value + "\"";
  if (!choices.empty()) {
    std::string joined;
    for (const auto& choice : choices) joined += (joined.empty() ? "" : "|") + choice;
    entry->range = joined;
  }
  std::string* target = &field;
  entry->assign = [target, choices](const YAML::Node& node, const std::string& source,
                                    const std::string& full_key) {
    if (!node.IsScalar()) fail(source, node, full_key, "expected a string");
    const std::string& value = node.Scalar();
    if (!choices.empty()) {
      bool known = false;
      std::string joined;
      for (const auto& choice : choices) {
        known = known || choice == value;
        joined += (joined.empty() ? "" : ", ") + choice;
      }
      if (!known) fail(source, node, full_key, "expected one of: " + joined);
    }
    *target = value;
  };
  entry->emit = [target](YAML::Emitter& out) { out << YAML::Value << *target; };
  add(std::move(entry));
}

void Schema::numbers(const std::string& key, std::vector<double>& field,
                     const std::vector<double>& default_value, std::size_t size, Range range,
                     const std::string& unit, const std::string& description) {
  field = default_value;
  auto entry = std::make_unique<Entry>();
  entry->key = key;
  entry->type = size == 0 ? "list" : "list of " + std::to_string(size);
  entry->unit = unit;
  entry->description = description;
  entry->range = range_text(range);
  std::string defaults;
  for (double value : default_value)
    defaults += (defaults.empty() ? "" : ", ") + format_number(value);
  entry->default_text = "[" + defaults + "]";
  std::vector<double>* target = &field;
  entry->assign = [target, size, range, unit](const YAML::Node& node, const std::string& source,
                                              const std::string& full_key) {
    if (!node.IsSequence()) fail(source, node, full_key, "expected a list of numbers");
    if (size != 0 && node.size() != size) {
      fail(source, node, full_key, "expected exactly " + std::to_string(size) + " numbers");
    }
    std::vector<double> values;
    for (std::size_t i = 0; i < node.size(); ++i) {
      const std::string item_key = full_key + "[" + std::to_string(i) + "]";
      const double value = parse_number(node[i], source, item_key);
      check_range(value, range, unit, node[i], source, item_key);
      values.push_back(value);
    }
    *target = values;
  };
  entry->emit = [target](YAML::Emitter& out) {
    out << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (double value : *target) out << value;
    out << YAML::EndSeq;
  };
  add(std::move(entry));
}

Schema& Schema::open_group(const std::string& key, const std::string& description) {
  auto entry = std::make_unique<Entry>();
  entry->key = key;
  entry->type = "group";
  entry->description = description;
  entry->children = std::make_unique<Schema>();
  Schema& child = *entry->children;
  add(std::move(entry));
  return child;
}

void Schema::group(const std::string& key, const std::string& description,
                   const std::function<void(Schema&)>& declare_children) {
  declare_children(open_group(key, description));
}

void Schema::apply(const YAML::Node& node, const std::string& source) const {
  if (!node || node.IsNull()) return;  // an empty file keeps every default
  apply_at(node, source, "");
}

void Schema::apply_at(const YAML::Node& node, const std::string& source,
                      const std::string& prefix) const {
  if (!node.IsMap()) {
    std::ostringstream out;
    out << where(source, node) << ": "
        << (prefix.empty() ? std::string("the file") : "key '" + prefix + "'")
        << " must be a mapping of keys to values";
    throw ConfigError(out.str());
  }
  for (const auto& item : node) {
    const std::string key = item.first.as<std::string>();
    const std::string full_key = prefix.empty() ? key : prefix + "." + key;
    const Entry* match = nullptr;
    for (const auto& entry : entries_) {
      if (entry->key == key) match = entry.get();
    }
    if (match == nullptr) {
      std::string known;
      for (const auto& entry : entries_) known += (known.empty() ? "" : ", ") + entry->key;
      std::ostringstream out;
      out << where(source, item.first) << ": unknown key '" << full_key << "'"
          << " (known here: " << known << ")";
      throw ConfigError(out.str());
    }
    if (match->children) {
      match->children->apply_at(item.second, source, full_key);
    } else {
      match->assign(item.second, source, full_key);
    }
  }
}

void Schema::describe_into(std::string& out, const std::string& prefix,
                           const std::string& indent) const {
  for (const auto& entry : entries_) {
    const std::string full_key = prefix.empty() ? entry->key : prefix + "." + entry->key;
    if (entry->children) {
      out += indent + full_key + ":  " + entry->description + "\n";
      entry->children->describe_into(out, full_key, indent);
      continue;
    }
    out += indent + "  " + full_key + " (" + entry->type;
    if (!entry->unit.empty()) out += ", " + entry->unit;
    out += ") default " + entry->default_text;
    if (!entry->range.empty()) out += ", range " + entry->range;
    out += ": " + entry->description + "\n";
  }
}

std::string Schema::describe(const std::string& indent) const {
  std::string out;
  describe_into(out, "", indent);
  return out;
}

namespace {
void emit_schema(YAML::Emitter& out, const std::vector<std::unique_ptr<Schema::Entry>>& entries);
}

std::string Schema::to_yaml() const {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  emit_schema(out, entries_);
  return out.c_str();
}

namespace {
void emit_schema(YAML::Emitter& out, const std::vector<std::unique_ptr<Schema::Entry>>& entries) {
  out << YAML::BeginMap;
  for (const auto& entry : entries) {
    out << YAML::Key << entry->key;
    if (entry->children) {
      out << YAML::Value;
      // The child schema's entries are private; to_yaml of the child gives the same text.
      out << YAML::Load(entry->children->to_yaml());
    } else {
      entry->emit(out);
    }
  }
  out << YAML::EndMap;
}
}  // namespace

YAML::Node parse_text(const std::string& text, const std::string& source) {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& error) {
    std::ostringstream out;
    out << source << ":" << (error.mark.line + 1) << ": not valid YAML: " << error.msg;
    throw ConfigError(out.str());
  }
}

void apply_document(const YAML::Node& root, const std::string& source, const Schema& schema) {
  try {
    schema.apply(root, source);
  } catch (const YAML::Exception& error) {
    // e.g. a mapping key that is not a scalar ("? {a: 1}: 2"): yaml-cpp's conversion error
    // must not escape as anything but a ConfigError (found by tests/fuzz).
    std::ostringstream out;
    out << source << ":" << (error.mark.line + 1) << ": unusable YAML: " << error.msg;
    throw ConfigError(out.str());
  }
}

void load_text(const std::string& text, const std::string& source, const Schema& schema) {
  apply_document(parse_text(text, source), source, schema);
}

void load_file(const std::string& path, const Schema& schema) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open the file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  load_text(buffer.str(), path, schema);
}

}  // namespace usv::config
