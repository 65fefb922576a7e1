// Fuzz target: YAML text into the real parameter schemas of the stack (config::parse_text and
// config::apply_document, the two halves of config::load_text, the loader behind
// load_params). The only exception a bad file may raise is config::ConfigError (naming file,
// line, key, value); anything else escaping - a yaml-cpp exception, std::bad_alloc, a crash -
// is a finding.
//
// Speed (10^6 executions must finish in minutes, not hours): each schema is declared once, at
// the first input, and each input first puts the declared defaults back into the fields the
// schema is bound to, so every input starts from the same state as a fresh load_params. The
// text is parsed once and the one document applied to every schema (parsing the same bytes
// four times exercised nothing more). Declaring a schema per input (thousands of small
// allocations under ASan) and four parses were ~90 % of the time of an execution.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "adapter/stack_config.hpp"
#include "config/schema.hpp"
#include "control/preset.hpp"
#include "lockstep/scenario.hpp"
#include "model/vessel_model.hpp"
#include "sim/simulator.hpp"

namespace usv::fuzz {
namespace {

/// Anything but a ConfigError naming `source` ends the run as a finding.
template <class Body>
void expect_only_config_errors(const char* source, Body&& body) {
  try {
    body();
  } catch (const config::ConfigError& error) {
    // Expected for bad input; the message must name the source.
    if (std::string(error.what()).find(source) == std::string::npos) {
      std::fprintf(stderr, "ConfigError without the file name %s: %s\n", source, error.what());
      std::abort();
    }
  } catch (const std::exception& error) {
    std::fprintf(stderr, "%s: not a ConfigError: %s\n", source, error.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "%s: unknown exception\n", source);
    std::abort();
  }
}

/// One parameter struct with its schema, declared once; the schema is bound to `params_`, so
/// an instance never moves.
template <class Params>
class SchemaTarget {
 public:
  explicit SchemaTarget(const char* source) : source_(source) {
    declare(schema_, params_);
    defaults_ = params_;
  }
  SchemaTarget(const SchemaTarget&) = delete;
  SchemaTarget& operator=(const SchemaTarget&) = delete;

  void apply(const YAML::Node& document) {
    params_ = defaults_;  // as a fresh load_params: declared defaults, then the file
    expect_only_config_errors(source_, [&] { config::apply_document(document, source_, schema_); });
  }

 private:
  const char* source_;
  Params params_{};
  Params defaults_{};
  config::Schema schema_;
};

struct Targets {
  SchemaTarget<adapter::StackParams> stack{"stack.yaml"};
  SchemaTarget<lockstep::ScenarioParams> scenario{"scenario.yaml"};
  SchemaTarget<control::ControlPreset> preset{"preset.yaml"};
  SchemaTarget<model::VesselParams> vessel{"vessel.yaml"};
};

Targets& targets() {
  static Targets instance;
  return instance;
}

}  // namespace
}  // namespace usv::fuzz

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  usv::fuzz::targets();  // declare the schemas before the first input
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  constexpr const char* kSource = "input.yaml";
  YAML::Node document;
  bool parsed = false;
  usv::fuzz::expect_only_config_errors(kSource, [&] {
    document = usv::config::parse_text(text, kSource);
    parsed = true;
  });
  if (!parsed) return 0;
  usv::fuzz::Targets& targets = usv::fuzz::targets();
  targets.stack.apply(document);
  targets.scenario.apply(document);
  targets.preset.apply(document);
  targets.vessel.apply(document);
  return 0;
}
