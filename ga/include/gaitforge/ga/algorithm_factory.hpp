// The optimisers a run may name ([ga] algorithm, --algorithm): the one table a new one is added to.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "gaitforge/ga/algorithm.hpp"
#include "gaitforge/ga/config.hpp"

namespace gaitforge::ga {

// Every name make_algorithm knows, the paper's GA first (the config reader and the command line check against it).
std::span<const std::string_view> algorithm_names();
// The same list as text for messages: "paper-ga, cmaes, ...".
std::string algorithm_name_list();

Expected<std::unique_ptr<Algorithm>> make_algorithm(const RunConfig& config);

}  // namespace gaitforge::ga
