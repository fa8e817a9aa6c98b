// Reads a --config TOML file into Settings. Sections: [noise], [senses], [rules], [field],
// [limits]; see configs/server/default.toml for every key with its unit.
#pragma once

#include <string>
#include <string_view>

#include "gaitforge/error/expected.hpp"
#include "gaitforge/server/settings.hpp"

namespace gaitforge::server {

// Applies the file's values on top of `settings`. A failure is an error whose message names the
// file, the line and the key ("server.toml:7: [rules] half_time_s: expected a number");
// `settings` may then be partly updated.
Status apply_config_file(const std::string& path, Settings& settings);

// The same for TOML text already in memory; `source_name` stands for the file in messages.
Status apply_config_text(std::string_view text, const std::string& source_name, Settings& settings);

}  // namespace gaitforge::server
