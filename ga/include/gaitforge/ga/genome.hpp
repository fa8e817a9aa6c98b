// What the GA knows of a gait: named real genes with bounds. No joints, no units beyond the names.
#pragma once

#include <span>
#include <string>
#include <vector>

namespace gaitforge::ga {

struct GeneSpec {
  std::string name;
  double low;
  double high;
};

using Genome = std::vector<double>;

struct Individual {
  Genome genes;
  double fitness;
};

bool within_bounds(const Genome& genome, std::span<const GeneSpec> genes);

}  // namespace gaitforge::ga
