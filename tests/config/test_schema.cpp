#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <fstream>

#include "config/schema.hpp"

namespace sample {
struct Effect {
  bool enabled;
  double delay_s;
};
void declare(usv::config::Schema& s, Effect& p) {
  s.flag("enabled", p.enabled, false, "switch");
  s.number("delay_s", p.delay_s, 0.4, {0.0, 5.0}, "s", "delay");
}
struct Scenario {
  std::string name;
  int runs;
  std::vector<double> alpha;
  Effect delay;
};
void declare(usv::config::Schema& s, Scenario& p) {
  s.text("name", p.name, "calm", {"calm", "normal", "hard"}, "scenario name");
  s.integer("runs", p.runs, 10, {1, 1000}, "-", "runs");
  s.numbers("alpha", p.alpha, {0.7, 1.4}, 2, {0.0, 5.0}, "-", "predictor gains");
  s.group("actuator_delay", p.delay, "delay effect");
}
}  // namespace sample

using usv::config::ConfigError;
using usv::config::Schema;

namespace {
std::string error_of(const std::string& text) {
  sample::Scenario scenario{};
  Schema schema;
  declare(schema, scenario);
  try {
    usv::config::load_text(text, "scenario.yaml", schema);
  } catch (const ConfigError& error) {
    return error.what();
  }
  return "";
}
}  // namespace

TEST(ConfigSchema, DeclarationSetsDefaults) {
  const auto scenario = usv::config::default_params<sample::Scenario>();
  EXPECT_EQ(scenario.name, "calm");
  EXPECT_EQ(scenario.runs, 10);
  EXPECT_DOUBLE_EQ(scenario.delay.delay_s, 0.4);
  EXPECT_FALSE(scenario.delay.enabled);
}

TEST(ConfigSchema, UnknownKeyNamesFileLineAndKey) {
  EXPECT_EQ(
      error_of("name: calm\nactuator_delay:\n  delay_ms: 3\n"),
      "scenario.yaml:3: unknown key 'actuator_delay.delay_ms' (known here: enabled, delay_s)");
}

TEST(ConfigSchema, WrongTypeNamesKeyAndValue) {
  EXPECT_EQ(error_of("runs: many\n"), "scenario.yaml:1: key 'runs' = many: expected a number");
  EXPECT_EQ(error_of("actuator_delay:\n  enabled: maybe\n"),
            "scenario.yaml:2: key 'actuator_delay.enabled' = maybe: expected true or false");
  EXPECT_EQ(error_of("runs: 2.5\n"), "scenario.yaml:1: key 'runs' = 2.5: expected an integer");
  EXPECT_EQ(error_of("actuator_delay: 3\n"),
            "scenario.yaml:1: key 'actuator_delay' must be a mapping of keys to values");
}

TEST(ConfigSchema, OutOfRangeNamesKeyValueAndRange) {
  EXPECT_EQ(error_of("actuator_delay:\n  delay_s: 9\n"),
            "scenario.yaml:2: key 'actuator_delay.delay_s' = 9: out of range [0, 5] s");
  EXPECT_EQ(error_of("alpha: [0.7, 8]\n"),
            "scenario.yaml:1: key 'alpha[1]' = 8: out of range [0, 5] -");
  EXPECT_EQ(error_of("alpha: [0.7]\n"),
            "scenario.yaml:1: key 'alpha' = [sequence]: expected exactly 2 numbers");
  EXPECT_EQ(error_of("name: stormy\n"),
            "scenario.yaml:1: key 'name' = stormy: expected one of: calm, normal, hard");
  EXPECT_EQ(error_of("delay: .nan\n").find("unknown key 'delay'") != std::string::npos, true);
}

TEST(ConfigSchema, NonFiniteNumbersAreRejected) {
  EXPECT_EQ(error_of("actuator_delay:\n  delay_s: .nan\n"),
            "scenario.yaml:2: key 'actuator_delay.delay_s' = .nan: expected a number");
}

TEST(ConfigSchema, MalformedYamlNamesTheFile) {
  EXPECT_NE(error_of("runs: [1, 2\n").find("scenario.yaml:"), std::string::npos);
}

TEST(ConfigSchema, ValidFileRoundTrips) {
  sample::Scenario first{};
  Schema schema_first;
  declare(schema_first, first);
  usv::config::load_text(
      "name: hard\nruns: 42\nalpha: [1.0, 1.25]\nactuator_delay:\n"
      "  enabled: true\n  delay_s: 0.123456789\n",
      "in.yaml", schema_first);
  const std::string emitted = schema_first.to_yaml();

  sample::Scenario second{};
  Schema schema_second;
  declare(schema_second, second);
  usv::config::load_text(emitted, "emitted.yaml", schema_second);
  EXPECT_EQ(second.name, "hard");
  EXPECT_EQ(second.runs, 42);
  EXPECT_EQ(second.alpha, (std::vector<double>{1.0, 1.25}));
  EXPECT_TRUE(second.delay.enabled);
  EXPECT_DOUBLE_EQ(second.delay.delay_s, 0.123456789);
  EXPECT_EQ(schema_second.to_yaml(), emitted);
}

TEST(ConfigSchema, MissingFileIsAClearError) {
  sample::Scenario scenario{};
  Schema schema;
  declare(schema, scenario);
  try {
    usv::config::load_file("/nonexistent/scenario.yaml", schema);
    FAIL() << "expected an error";
  } catch (const ConfigError& error) {
    EXPECT_EQ(std::string(error.what()), "/nonexistent/scenario.yaml: cannot open the file");
  }
}

TEST(ConfigSchema, DescribeListsUnitRangeAndDescription) {
  sample::Scenario scenario{};
  Schema schema;
  declare(schema, scenario);
  const std::string text = schema.describe();
  EXPECT_NE(text.find("actuator_delay.delay_s (number, s) default 0.4, range [0, 5]: delay"),
            std::string::npos);
}

// Found by tests/fuzz (corpus/config/regression_non_scalar_key.yaml): a mapping key that is
// itself a mapping made yaml-cpp's conversion error escape instead of a ConfigError.
TEST(ConfigSchema, NonScalarKeyIsAConfigErrorNamingTheFileAndLine) {
  const std::string error = error_of("name: calm\nactuator_delay:\n  ? {a: 1}\n  : 2\n");
  EXPECT_EQ(error.rfind("scenario.yaml:", 0), 0u) << error;
  EXPECT_NE(error_of("? [x, y]: 3\n"), "");
}

// parse_text + apply_document are load_text in two halves: one parsed document applies to
// several schemas, each error naming the source it was applied as.
TEST(ConfigSchema, OneParsedDocumentAppliesToSeveralSchemasWithTheirOwnErrors) {
  EXPECT_THROW(usv::config::parse_text("a: [1, 2\n", "broken.yaml"), ConfigError);
  const YAML::Node document = usv::config::parse_text("runs: 42\n", "shared.yaml");
  sample::Scenario first{}, second{};
  Schema first_schema, second_schema;
  declare(first_schema, first);
  declare(second_schema, second);
  usv::config::apply_document(document, "first.yaml", first_schema);
  usv::config::apply_document(document, "second.yaml", second_schema);
  EXPECT_EQ(first.runs, 42);
  EXPECT_EQ(second.runs, 42);
  sample::Effect effect{};
  Schema effect_schema;
  declare(effect_schema, effect);
  try {
    usv::config::apply_document(document, "effect.yaml", effect_schema);
    FAIL() << "runs is not a key of the effect";
  } catch (const ConfigError& error) {
    EXPECT_EQ(std::string(error.what()).rfind("effect.yaml:1: unknown key 'runs'", 0), 0u)
        << error.what();
  }
}
