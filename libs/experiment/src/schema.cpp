#include "evogait/experiment/schema.h"

#include "evogait/common/error.h"
#include "evogait/common/fields_idl.h"
#include "evogait/common/fields_json.h"
#include "evogait/sim/conditions.h"
#include "evogait/experiment/experiment_config.h"
#include "evogait/gait/genome.h"
#include "evogait/sim/indicator_table.h"
#include "evogait/sim/options.h"

namespace evogait::experiment {
namespace {

std::string_view KindName(sim::IndicatorKind k) {
  switch (k) {
    case sim::IndicatorKind::kFlag:
      return "flag";
    case sim::IndicatorKind::kCount:
      return "count";
    case sim::IndicatorKind::kReal:
      break;
  }
  return "real";
}

}  // namespace

nlohmann::json SchemaDocument() {
  nlohmann::json genes = nlohmann::json::array();
  for (const auto& s : gait::GeneSpecs())
    genes.push_back({{"name", s.key},
                     {"min", s.min},
                     {"max", s.max},
                     {"levels", s.levels},
                     {"periodic", s.periodic},
                     {"model", s.feedback ? "cpg-feedback" : "cpg"},
                     {"meaning", s.meaning}});
  nlohmann::json indicators = nlohmann::json::array();
  for (const auto& s : sim::kIndicators)
    indicators.push_back({{"name", s.name}, {"unit", s.unit}, {"kind", KindName(s.kind)}, {"meaning", s.meaning}});
  const ExperimentConfig experiment;
  const sim::TrialOptions trial;
  return {{"genes", genes},
          {"indicators", indicators},
          {"schemas",
           {{"Genome", gait::GenomeSchema()},
            {"TrialOptions", fields::Schema(trial, "How one genome is tried. Every field is optional.")},
            {"FitnessOptions", fields::Schema(trial.fitness, "How the indicators become one fitness.")},
            {"ExperimentConfig",
             fields::Schema(experiment,
                            "An experiment. Every field is optional; the stored form has every default written out.")}}}};
}

std::string OptionsReference() {
  const nlohmann::json doc = SchemaDocument();
  const nlohmann::json& schemas = doc["schemas"];
  std::string out;
  out.append("# Options reference\n\n");
  out.append("Generated from the code's declarations by `evogait-sim schema --markdown` ");
  out.append("(`scripts/update-reference.sh`); do not edit. The same schemas are served at ");
  out.append("`GET /api/v1/schema` and in `GET /api/v1/openapi.json`.\n\n");
  out.append("## Experiment configuration\n\n");
  out.append("The body of `POST /api/v1/experiments` and the file of `evogait-evolve --config`. ");
  out.append("`trial` holds the trial options below (their defaults, except `fitness`, which is ");
  out.append("the experiment's section here, also accepted as `trial.fitness`).\n\n");
  std::vector<fields::Row> rows;
  for (auto& r : fields::RowsOf(schemas["ExperimentConfig"], ""))
    if (r.path.rfind("trial.", 0) != 0) rows.push_back(std::move(r));
  out.append(fields::MarkdownTable(rows));
  out.append("\n## Trial options\n\n");
  out.append("How one genome is tried: `trial` of an experiment, the body's `options` of ");
  out.append("`POST /api/v1/evaluations`, and the file of `evogait-sim evaluate --options`.\n\n");
  out.append(fields::MarkdownTable(fields::RowsOf(schemas["TrialOptions"], "")));
  out.append("\n## Genes\n\n| gene | min | max | levels | meaning |\n|---|---|---|---|---|\n");
  for (const auto& g : doc["genes"])
    out.append("| `")
        .append(g["name"].get<std::string>())
        .append("` | ")
        .append(FormatNumber(g["min"].get<double>()))
        .append(" | ")
        .append(FormatNumber(g["max"].get<double>()))
        .append(" | ")
        .append(std::to_string(g["levels"].get<int>()))
        .append(g["periodic"].get<bool>() ? " (periodic)" : "")
        .append(" | ")
        .append(g["meaning"].get<std::string>())
        .append(" |\n");
  out.append("\n## Indicators\n\n| indicator | unit | kind | meaning |\n|---|---|---|---|\n");
  for (const auto& i : doc["indicators"])
    out.append("| `")
        .append(i["name"].get<std::string>())
        .append("` | ")
        .append(i["unit"].get<std::string>())
        .append(" | ")
        .append(i["kind"].get<std::string>())
        .append(" | ")
        .append(i["meaning"].get<std::string>())
        .append(" |\n");
  return out;
}

std::string OptionsIdl() {
  std::string out;
  out.append("// Generated from the code's declarations by `evogait-sim schema --idl`\n");
  out.append("// (scripts/update-reference.sh); do not edit. The genes, and the trial and robust\n");
  out.append("// options as an evaluation request carries them (idl/evogait.idl), one member per\n");
  out.append("// gene and per field of docs/reference/options.md, in the order the code declares them.\n");
  out.append("#ifndef EVOGAIT_TYPES_IDL\n#define EVOGAIT_TYPES_IDL\n");
  out.append("module evogait {\nmodule msg {\n\n");
  out.append("  // The genes of the gait model (docs/concepts/gait-model.md), at full double precision.\n");
  out.append("  struct GaitGenes {\n");
  for (const auto& g : gait::GeneSpecs()) {
    out.append("    double ").append(g.key).append(";  // ").append(g.meaning).append(" Allowed: [");
    out.append(FormatNumber(g.min)).append(", ").append(FormatNumber(g.max)).append("], ");
    out.append(std::to_string(g.levels)).append(" levels").append(g.periodic ? " (periodic)" : "").append(".\n");
  }
  out.append("  };\n\n");
  out.append(fields::Idl(sim::TrialOptions{}, "TrialOptions"));
  out.append(fields::Idl(sim::RobustOptions{}, "RobustOptions"));
  out.append("  // One robust condition's draw of the nao-dc servo's parameters (TrialCondition).\n");
  out.append(fields::Idl(sim::ActuatorDraw{}, "ActuatorDraw"));
  out.append("};\n};\n#endif\n");
  return out;
}

}  // namespace evogait::experiment
