// What the GA reads of a gait family file (configs/families/*.toml): the genes with their bounds,
// and the constraints that couple them, written as numbers (no joints: the agent reads the
// motion). A genome inside the bounds that breaks a coupled constraint is repaired or rejected by
// the rule the family names; realise() says which, so the run can log it.
#pragma once

#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "gaitforge/error/expected.hpp"
#include "gaitforge/ga/genome.hpp"

namespace gaitforge::ga {

// A constraint's operand: a constant, or the value of gene `gene`.
struct GeneValue {
  static constexpr std::size_t kConstant = static_cast<std::size_t>(-1);
  double constant = 0.0;
  std::size_t gene = kConstant;
};

// sum_n n |A_n| 2 pi / T <= max_deg_s: the peak speed of a Fourier series, A_n in degrees.
struct SpeedLimit {
  std::string label;                   // what it limits, for messages (the file's `joints`)
  std::vector<GeneValue> amplitudes_deg;  // harmonic n = index + 1
  GeneValue period_s;
  double max_deg_s = 0.0;
};

// low_deg <= C - sum |A_n| and C + sum |A_n| <= high_deg: the joint's stops.
struct RangeLimit {
  std::string label;
  GeneValue offset_deg;
  std::vector<GeneValue> amplitudes_deg;
  double low_deg = 0.0;
  double high_deg = 0.0;
};

// scale: amplitudes shrink by the factor that meets each broken limit (offsets are clamped into
// their range first); reject: the genome is not evaluated and scores the evaluation penalty.
enum class RepairRule { scale, reject };

struct Family {
  std::string name;
  std::vector<GeneSpec> genes;  // in the file's order: the genome's order
  RepairRule repair = RepairRule::scale;
  std::vector<SpeedLimit> speed_limits;
  std::vector<RangeLimit> range_limits;
};

Expected<Family> parse_family(std::string_view text, std::string_view source_name);
Expected<Family> load_family(const std::filesystem::path& file);

// [genes] name = [low, high] in file order; errors name the source, line and key.
Expected<std::vector<GeneSpec>> parse_gene_bounds(const toml::table& genes, std::string_view source_name);

enum class Verdict { kept, repaired, rejected };

struct Realised {
  Genome genome;   // what is evaluated: the asked genome, or its repair
  Verdict verdict = Verdict::kept;
  std::string note;  // which limits were broken and what was done, for the log
};

// The genome the family makes of `asked` (within the gene bounds).
Realised realise(const Family& family, const Genome& asked);

// The first gene of `genome` outside its bounds, as a message; empty when all are inside.
std::string bounds_violation(const Genome& genome, std::span<const GeneSpec> genes);

}  // namespace gaitforge::ga
