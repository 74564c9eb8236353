// Shared fixtures for the simulator tests: the Nao model and the project's genome files.
#pragma once

#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "evogait/common/json_fields.h"
#include "evogait/gait/genome.h"
#include "evogait/sim/sim_model.h"

inline std::shared_ptr<const evogait::sim::SimModel> Nao() {
  static const auto model = evogait::sim::SimModel::LoadFile(evogait::sim::SimModel::DefaultUrdfPath());
  return model;
}

inline evogait::gait::Genome GenomeFile(const std::string& name) {
  std::ifstream in(std::string(EVOGAIT_CONFIG_DIR) + "/genomes/" + name);
  std::stringstream ss;
  ss << in.rdbuf();
  return evogait::gait::GenomeFromJson(evogait::ParseJson(ss.str(), name));
}
