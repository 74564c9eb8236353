// Loads the project's Nao URDF for tests.
#pragma once

#include <fstream>
#include <sstream>
#include <string>

inline std::string NaoUrdfText() {
  std::ifstream in(std::string(EVOGAIT_MODELS_DIR) + "/nao/nao_h25_v5.urdf");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
