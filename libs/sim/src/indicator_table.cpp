#include "evogait/sim/indicator_table.h"

namespace evogait::sim {

const IndicatorSpec* FindIndicator(std::string_view name) {
  for (const auto& spec : kIndicators)
    if (spec.name == name) return &spec;
  return nullptr;
}

}  // namespace evogait::sim
