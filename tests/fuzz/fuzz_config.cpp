// Fuzz target: YAML text into the real parameter schemas of the stack (config::load_text,
// the loader behind load_params). The only exception a bad file may raise is
// config::ConfigError (naming file, line, key, value); anything else escaping - a yaml-cpp
// exception, std::bad_alloc, a crash - is a finding.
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

template <class Params>
void load_into_schema(const std::string& text, const char* name) {
  Params params{};
  config::Schema schema;
  declare(schema, params);
  try {
    config::load_text(text, name, schema);
  } catch (const config::ConfigError& error) {
    // Expected for bad input; the message must name the source.
    if (std::string(error.what()).find(name) == std::string::npos) {
      std::fprintf(stderr, "ConfigError without the file name: %s\n", error.what());
      std::abort();
    }
  } catch (const std::exception& error) {
    std::fprintf(stderr, "%s: not a ConfigError: %s\n", name, error.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "%s: unknown exception\n", name);
    std::abort();
  }
}

}  // namespace
}  // namespace usv::fuzz

extern "C" int LLVMFuzzerInitialize(int*, char***) { return 0; }

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  usv::fuzz::load_into_schema<usv::adapter::StackParams>(text, "stack.yaml");
  usv::fuzz::load_into_schema<usv::lockstep::ScenarioParams>(text, "scenario.yaml");
  usv::fuzz::load_into_schema<usv::control::ControlPreset>(text, "preset.yaml");
  usv::fuzz::load_into_schema<usv::model::VesselParams>(text, "vessel.yaml");
  return 0;
}
