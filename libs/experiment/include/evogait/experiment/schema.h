// What users write and read, described from its one declaration (fields.h, gait::GeneSpecs,
// sim::kIndicators): the genes, the indicators, the trial options and the experiment
// configuration. The gateway serves it at GET /api/v1/schema and puts its schemas into the
// OpenAPI document's components; `evogait-sim schema --markdown` writes the options reference
// (docs/reference/options.md).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace evogait::experiment {

// {"genes": [{name, min, max, levels, periodic, meaning}], "indicators": [{name, unit, kind,
//  meaning}], "schemas": {"Genome", "TrialOptions", "FitnessOptions", "ExperimentConfig"}}.
// The schemas are JSON Schemas (OpenAPI 3.0) whose defaults are the code's.
nlohmann::json SchemaDocument();

// The options reference in Markdown: one table per document users write.
std::string OptionsReference();

// idl/evogait_types.idl: the trial and robust options as the DDS evaluation request carries
// them, one member per declared field (fields_idl.h); `evogait-sim schema --idl` writes it.
std::string OptionsIdl();

}  // namespace evogait::experiment
