#include "gaitforge/ga/run_folder.hpp"

#include <fmt/format.h>

namespace gaitforge::ga {

std::filesystem::path RunFolder::generation_dir(std::size_t generation) const {
  return root / fmt::format("gen-{:03}", generation);
}

std::filesystem::path RunFolder::individual_dir(std::size_t generation, std::size_t individual) const {
  return generation_dir(generation) / fmt::format("ind-{:03}", individual);
}

}  // namespace gaitforge::ga
