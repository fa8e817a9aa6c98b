// What a run leaves for people: generations.csv rows, the best individual as a gait file and as
// a Table-1-style Markdown table.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "gaitforge/error/expected.hpp"
#include "gaitforge/ga/genome.hpp"
#include "gaitforge/ga/progress.hpp"

namespace gaitforge::ga {

std::string generations_header();
std::string generations_row(const GenerationStats& stats, const Genome& best);
// Keeps the header and the rows of generations before `next_generation` (a resume redoes the rest).
Status truncate_generations(const std::filesystem::path& file, std::size_t next_generation);

// Genes named <prefix><index> become rows by index and columns by prefix, the others follow
// the table; `row_labels[i-1]` names row i when given.
std::string best_table_markdown(std::span<const GeneSpec> genes, const Individual& best,
                                std::span<const std::string> row_labels);

}  // namespace gaitforge::ga
