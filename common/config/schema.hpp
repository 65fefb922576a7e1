#pragma once
// Parameters are declared once, next to the code that uses them, with type, default, range,
// unit and a line of description (DESIGN.md section 6). A Schema binds YAML keys to the
// fields of a parameter struct:
//
//   struct DelayParams { bool enabled; double delay_s; };
//   void declare(config::Schema& s, DelayParams& p) {
//     s.flag("enabled", p.enabled, false, "switch the effect on");
//     s.number("delay_s", p.delay_s, 0.4, {0.0, 5.0}, "s", "actuator delay (thesis 3.1.2)");
//   }
//
// Declaring writes the default into the field. Loading a YAML file then overwrites the fields
// it names; an unknown key, a wrong type or an out-of-range value throws ConfigError with a
// message naming the file, the line, the key and the value.
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace YAML {
class Node;
}

namespace usv::config {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Range {
  double min;
  double max;
};

class Schema {
 public:
  Schema();
  ~Schema();
  Schema(Schema&&) noexcept;
  Schema& operator=(Schema&&) noexcept;
  Schema(const Schema&) = delete;
  Schema& operator=(const Schema&) = delete;

  void number(const std::string& key, double& field, double default_value, Range range,
              const std::string& unit, const std::string& description);
  void integer(const std::string& key, int& field, int default_value, Range range,
               const std::string& unit, const std::string& description);
  void flag(const std::string& key, bool& field, bool default_value,
            const std::string& description);
  /// A string that must be one of `choices` (an empty list accepts any string).
  void text(const std::string& key, std::string& field, const std::string& default_value,
            const std::vector<std::string>& choices, const std::string& description);
  /// A list of numbers; `size` 0 accepts any length, otherwise exactly `size` entries.
  void numbers(const std::string& key, std::vector<double>& field,
               const std::vector<double>& default_value, std::size_t size, Range range,
               const std::string& unit, const std::string& description);

  /// A nested group of parameters under `key`, declared by `declare(Schema&, Params&)`.
  template <class Params>
  void group(const std::string& key, Params& params, const std::string& description) {
    Schema& child = open_group(key, description);
    declare(child, params);
  }
  /// A nested group declared by a callable.
  void group(const std::string& key, const std::string& description,
             const std::function<void(Schema&)>& declare_children);

  /// One line per parameter: key, type, default, range, unit, description (for --help).
  std::string describe(const std::string& indent = "") const;
  /// The current values of every field, as YAML text that loads back to the same values.
  std::string to_yaml() const;

  /// Overwrite the declared fields from a YAML mapping; `source` names the file in errors.
  void apply(const YAML::Node& node, const std::string& source) const;

  struct Entry;

 private:
  Schema& open_group(const std::string& key, const std::string& description);
  void add(std::unique_ptr<Entry> entry);
  void describe_into(std::string& out, const std::string& prefix, const std::string& indent) const;
  void apply_at(const YAML::Node& node, const std::string& source, const std::string& prefix) const;

  std::vector<std::unique_ptr<Entry>> entries_;
};

/// Parse a YAML file and apply it to the schema. Errors name the file (and line).
void load_file(const std::string& path, const Schema& schema);
/// Parse YAML text and apply it; `source` is the name used in error messages. The same as
/// apply_document(parse_text(text, source), source, schema).
void load_text(const std::string& text, const std::string& source, const Schema& schema);
/// The two halves of load_text, for applying one parsed text to several schemas (the config
/// fuzz target): parse (ConfigError naming `source` and the line when it is not YAML) ...
YAML::Node parse_text(const std::string& text, const std::string& source);
/// ... and apply (ConfigError for anything wrong, yaml-cpp's own exceptions included).
void apply_document(const YAML::Node& root, const std::string& source, const Schema& schema);

/// Convenience: a parameter struct with its defaults, overwritten from a file when `path`
/// is non-empty.
template <class Params>
Params load_params(const std::string& path) {
  Params params{};
  Schema schema;
  declare(schema, params);
  if (!path.empty()) load_file(path, schema);
  return params;
}

/// The defaults of a parameter struct, as declared.
template <class Params>
Params default_params() {
  return load_params<Params>("");
}

}  // namespace usv::config
