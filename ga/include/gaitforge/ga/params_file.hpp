// The params file of the file loop: [genes] name = value and [trial] (ARCHITECTURE.md).
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

#include <toml++/toml.h>

#include "gaitforge/ga/expected.hpp"
#include "gaitforge/ga/genome.hpp"

namespace gaitforge::ga {

std::string params_text(std::span<const GeneSpec> genes, const Genome& genome, const toml::table& trial,
                        std::uint64_t seed);
// Written through a temporary file and a rename, so a reader never sees half of it.
Status write_file_atomically(const std::filesystem::path& file, std::string_view text);

}  // namespace gaitforge::ga
