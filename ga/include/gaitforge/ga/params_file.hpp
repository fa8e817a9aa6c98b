// The params file of the file loop: `family`, [genes] name = value, [trial] and [fitness]
// (ARCHITECTURE.md).
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

#include <toml++/toml.h>

#include "gaitforge/ga/config.hpp"
#include "gaitforge/error/expected.hpp"
#include "gaitforge/ga/genome.hpp"

namespace gaitforge::ga {

// `note` (e.g. how a genome was repaired) goes first, as comment lines.
std::string params_text(const RunConfig& config, const Genome& genome, std::string_view note = {});
// Written through a temporary file and a rename, so a reader never sees half of it.
Status write_file_atomically(const std::filesystem::path& file, std::string_view text);

}  // namespace gaitforge::ga
