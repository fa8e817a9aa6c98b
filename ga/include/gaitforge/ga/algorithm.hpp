// An optimiser as the coordinator drives it: ask for a population, tell its fitness, repeat.
// The coordinator owns evaluation, caching, checkpoints and stopping; an algorithm owns only its
// search state, which it saves into and restores from a TOML table of the checkpoint.
#pragma once

#include <span>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "gaitforge/error/expected.hpp"
#include "gaitforge/ga/genome.hpp"

namespace gaitforge::ga {

class Algorithm {
 public:
  virtual ~Algorithm() = default;

  virtual std::string_view name() const = 0;
  // The next population to evaluate; the first call gives the initial one. Repeating a call
  // without tell() gives the same genomes (it draws from the state saved in the checkpoint).
  // None: the search has converged and asks for nothing more, which ends the run.
  virtual std::vector<Genome> ask() = 0;
  // The fitness of every genome of the last ask(), in its order.
  virtual void tell(std::span<const double> fitness) = 0;

  virtual toml::table save_state() const = 0;
  virtual Status restore_state(const toml::table& state) = 0;
};

}  // namespace gaitforge::ga
