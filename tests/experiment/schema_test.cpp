#include "evogait/experiment/schema.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "evogait/common/error.h"
#include "evogait/experiment/experiment_config.h"
#include "evogait/sim/options.h"

namespace {

namespace ex = evogait::experiment;
namespace sim = evogait::sim;
using nlohmann::json;

// The schema's defaults, as one document: {"key": default, "section": {...}}.
json DefaultsOf(const json& schema) {
  json out = json::object();
  for (const auto& [key, p] : schema["properties"].items()) {
    if (p.contains("default")) {
      out[key] = p["default"];
    } else if (p.value("type", "") == "object" && p.contains("properties")) {
      out[key] = DefaultsOf(p);
    }
  }
  return out;
}

TEST(Schema, ListsTheTenGenesOfTableIAndTheIndicators) {
  const json doc = ex::SchemaDocument();
  ASSERT_EQ(doc["genes"].size(), 14u);  // Table I's ten, then the feedback model's four gains
  for (std::size_t i = 0; i < 14; ++i) EXPECT_EQ(doc["genes"][i]["model"], i < 10 ? "cpg" : "cpg-feedback") << i;
  EXPECT_EQ(doc["genes"][13]["name"], "heading_gain_per_rad");
  EXPECT_EQ(doc["genes"][0]["name"], "frequency_hz");
  EXPECT_EQ(doc["genes"][1]["name"], "hip_pitch_amplitude_deg");
  EXPECT_EQ(doc["genes"][1]["max"], 62.0);
  EXPECT_EQ(doc["genes"][4]["name"], "knee_pitch_phase_rad");
  EXPECT_EQ(doc["genes"][4]["periodic"], true);
  EXPECT_EQ(doc["genes"][9]["name"], "swing_amplitude");
  EXPECT_EQ(doc["genes"][9]["levels"], 100);
  bool speed = false;
  for (const auto& i : doc["indicators"])
    if (i["name"] == "speed_mps") speed = i["unit"] == "m/s" && i["kind"] == "real";
  EXPECT_TRUE(speed);
  const json& genome = doc["schemas"]["Genome"];
  EXPECT_EQ(genome["required"].size(), 10u);
  EXPECT_EQ(genome["properties"]["ankle_pitch_offset_deg"]["minimum"], -75.0);
}

// The defaults a user reads in the schema are the ones the code applies (docs/concepts/optimisers.md's
// choices: the stance, the upright fitness, a mutation rate of 0.2, the frequency fixed at 2 Hz).
TEST(Schema, TheDefaultsAreTheCodes) {
  const json doc = ex::SchemaDocument();
  const json& e = doc["schemas"]["ExperimentConfig"]["properties"];
  EXPECT_EQ(e["initial"]["default"], "stance");
  EXPECT_EQ(e["ga"]["properties"]["mutation_rate"]["default"], 0.2);
  EXPECT_EQ(e["fitness"]["properties"]["preset"]["default"], "upright");
  EXPECT_EQ(e["fixed_genes"]["default"], (json{{"frequency_hz", 2.0}}));
  EXPECT_EQ(e["population_size"]["maximum"], 1000);
  EXPECT_EQ(e["algorithm"]["enum"], (json{"ga", "cmaes", "random", "grid", "nsga2"}));
  const json& t = doc["schemas"]["TrialOptions"]["properties"];
  EXPECT_EQ(t["fitness"]["properties"]["preset"]["default"], "paper");
  EXPECT_EQ(t["servo"]["properties"]["position_gain_per_s"]["default"], 50.0);
  EXPECT_EQ(t["physics"]["properties"]["time_step_s"]["minimum"], 1e-5);
  EXPECT_EQ(t["duration_s"]["maximum"], 600.0);
}

// Every field the schema describes is one the readers take, with its default as a valid value:
// the document of all defaults reads, and writes back as itself.
TEST(Schema, EveryDescribedFieldReadsAndItsDefaultsWriteBack) {
  const json doc = ex::SchemaDocument();
  json trial = DefaultsOf(doc["schemas"]["TrialOptions"]);
  // The nao-dc servo's fields exist only with that model: the defaults read with it, and
  // without them under the default model.
  json dc = trial;
  dc["servo"]["model"] = "nao-dc";
  dc["servo"].erase("armature_kg_m2");
  dc["servo"].erase("velocity_response_s");
  EXPECT_EQ(sim::ToJson(sim::TrialOptionsFromJson(dc)), dc);
  for (const auto& [key, field] : doc["schemas"]["TrialOptions"]["properties"]["servo"]["properties"].items())
    if (field.value("description", "").find("only when the servo model is \"nao-dc\"") != std::string::npos)
      trial["servo"].erase(key);
  EXPECT_EQ(sim::ToJson(sim::TrialOptionsFromJson(trial)), trial);
  json experiment = DefaultsOf(doc["schemas"]["ExperimentConfig"]);
  experiment["trial"].erase("fitness");  // the fitness section is written at the top level
  for (const auto& [key, value] : dc["servo"].items())
    if (!trial["servo"].contains(key)) experiment["trial"]["servo"].erase(key);  // nao-dc's own
  EXPECT_EQ(ex::ToJson(ex::ExperimentConfigFromJson(experiment)), experiment);
}

TEST(Schema, TheOptionsReferenceHasEveryFieldWithItsBounds) {
  const std::string md = ex::OptionsReference();
  EXPECT_EQ(md.find("| `trial.physics.time_step_s` |"), std::string::npos) << "the experiment's table leaves trial.* to its own";
  EXPECT_NE(md.find("| `physics.time_step_s` | number | `0.002` | [1e-05, 0.01] |"), std::string::npos);
  EXPECT_NE(md.find("| `servo.velocity_response_s` |"), std::string::npos);
  EXPECT_NE(md.find("Given only when the servo model is \"ideal\"."), std::string::npos);
  EXPECT_NE(md.find("| `ga.elitism` | integer | `2` | >= 0 |"), std::string::npos);
  EXPECT_NE(md.find("| `frequency_hz` | 0.1 | 2.5 | 25 |"), std::string::npos);
}

// docs/reference/options.md is this reference as the code declares it now
// (scripts/update-reference.sh writes it).
TEST(Schema, TheCommittedOptionsReferenceIsCurrent) {
  const std::filesystem::path file = std::filesystem::path(EVOGAIT_SOURCE_DIR_FOR_TESTS) / "docs/reference/options.md";
  std::ifstream in(file);
  ASSERT_TRUE(in) << file;
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), ex::OptionsReference()) << file << " is stale: run scripts/update-reference.sh";
}

}  // namespace
