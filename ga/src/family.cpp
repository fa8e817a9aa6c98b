#include "gaitforge/ga/family.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include <fmt/format.h>

#include "gaitforge/ga/number_text.hpp"

namespace gaitforge::ga {
namespace {

class FamilyReader {
 public:
  FamilyReader(std::string_view source, const std::vector<GeneSpec>& genes) : source_(source), genes_(genes) {}

  Error at(const toml::node& node, std::string_view key, std::string_view what) const {
    return Error{fmt::format("{}:{}: {}: {}", source_, node.source().begin.line, key, what)};
  }

  Expected<GeneValue> value(const toml::node& node, std::string_view key) const {
    if (const auto name = node.value_exact<std::string>()) {
      const auto found = std::find_if(genes_.begin(), genes_.end(), [&](const GeneSpec& g) { return g.name == *name; });
      if (found == genes_.end()) return at(node, key, fmt::format("'{}' is not a gene of [genes]", *name));
      return GeneValue{0.0, static_cast<std::size_t>(found - genes_.begin())};
    }
    const auto number = node.value<double>();
    if (!number || !node.is_number() || !std::isfinite(*number)) return at(node, key, "expected a number or a gene's name");
    return GeneValue{*number, GeneValue::kConstant};
  }

  Expected<GeneValue> value_in(const toml::table& table, std::string_view section, std::string_view key) const {
    const std::string name = fmt::format("{}.{}", section, key);
    const toml::node* node = table.get(key);
    if (!node) return at(table, name, "missing");
    return value(*node, name);
  }

  Expected<std::vector<GeneValue>> values_in(const toml::table& table, std::string_view section, std::string_view key) const {
    const std::string name = fmt::format("{}.{}", section, key);
    const toml::array* array = table.get_as<toml::array>(key);
    if (!array || array->empty()) return at(table, name, "expected a non-empty array of gene names or numbers");
    std::vector<GeneValue> out;
    for (const toml::node& item : *array) {
      auto one = value(item, name);
      if (!one) return one.error();
      out.push_back(*one);
    }
    return out;
  }

  Expected<double> number_in(const toml::table& table, std::string_view section, std::string_view key) const {
    const std::string name = fmt::format("{}.{}", section, key);
    const toml::node* node = table.get(key);
    const auto number = node ? node->value<double>() : std::nullopt;
    if (!number || !node->is_number() || !std::isfinite(*number)) return at(node ? *node : table, name, "expected a number");
    return *number;
  }

  Status only(const toml::table& table, std::string_view section, std::initializer_list<std::string_view> keys) const {
    for (const auto& [key, node] : table) {
      if (std::find(keys.begin(), keys.end(), key.str()) == keys.end()) return at(node, fmt::format("{}.{}", section, key.str()), "unknown key");
    }
    return success();
  }

  // `joints` only labels a limit in messages (the agent's tests check it against nao/).
  std::string label(const toml::table& table) const {
    std::string out;
    if (const toml::array* joints = table.get_as<toml::array>("joints")) {
      for (const toml::node& joint : *joints) out += (out.empty() ? "" : "+") + joint.value_or(std::string("?"));
    }
    return out;
  }

  std::vector<const toml::table*> tables(const toml::node* node) const {
    std::vector<const toml::table*> out;
    if (const toml::array* array = node ? node->as_array() : nullptr) {
      for (const toml::node& item : *array) out.push_back(item.as_table());
    }
    return out;
  }

 private:
  std::string_view source_;
  const std::vector<GeneSpec>& genes_;
};

Expected<SpeedLimit> read_speed(const FamilyReader& reader, const toml::table& table) {
  if (Status s = reader.only(table, "speed", {"joints", "amplitudes_deg", "period_s", "max_deg_s"}); !s) return s.error();
  SpeedLimit limit;
  limit.label = reader.label(table);
  auto amplitudes = reader.values_in(table, "speed", "amplitudes_deg");
  if (!amplitudes) return amplitudes.error();
  auto period = reader.value_in(table, "speed", "period_s");
  if (!period) return period.error();
  auto max = reader.number_in(table, "speed", "max_deg_s");
  if (!max) return max.error();
  if (!(*max > 0)) return reader.at(table, "speed.max_deg_s", "must be > 0");
  limit.amplitudes_deg = std::move(*amplitudes);
  limit.period_s = *period;
  limit.max_deg_s = *max;
  return limit;
}

Expected<RangeLimit> read_range(const FamilyReader& reader, const toml::table& table) {
  if (Status s = reader.only(table, "range", {"joints", "offset_deg", "amplitudes_deg", "low_deg", "high_deg"}); !s) return s.error();
  RangeLimit limit;
  limit.label = reader.label(table);
  auto offset = reader.value_in(table, "range", "offset_deg");
  if (!offset) return offset.error();
  auto amplitudes = reader.values_in(table, "range", "amplitudes_deg");
  if (!amplitudes) return amplitudes.error();
  auto low = reader.number_in(table, "range", "low_deg");
  if (!low) return low.error();
  auto high = reader.number_in(table, "range", "high_deg");
  if (!high) return high.error();
  if (!(*low < *high)) return reader.at(table, "range", "needs low_deg < high_deg");
  limit.offset_deg = *offset;
  limit.amplitudes_deg = std::move(*amplitudes);
  limit.low_deg = *low;
  limit.high_deg = *high;
  return limit;
}

Expected<Family> read_family(const toml::table& root, std::string_view source) {
  const auto fail = [&](std::string_view what) { return Error{fmt::format("{}: {}", source, what)}; };
  const toml::table* about = root.get_as<toml::table>("family");
  if (!about) return fail("missing table [family] (name, kind, repair)");
  const toml::table* genes = root.get_as<toml::table>("genes");
  if (!genes) return fail("missing table [genes]");
  Family family;
  auto bounds = parse_gene_bounds(*genes, source);
  if (!bounds) return bounds.error();
  family.genes = std::move(*bounds);
  const FamilyReader reader(source, family.genes);
  // [motion], [[mirror]], [[gyro_feedback]], [phase_reset], [heading_control] and [[keyframe]] are the agent's; it checks them when it reads the family.
  if (Status s = reader.only(root, "", {"family", "genes", "motion", "mirror", "gyro_feedback", "phase_reset", "heading_control", "keyframe", "speed", "range"}); !s) return s.error();
  if (Status s = reader.only(*about, "family", {"name", "kind", "repair"}); !s) return s.error();
  family.name = about->get("name") ? about->get("name")->value_or(std::string{}) : std::string{};
  if (family.name.empty()) return reader.at(*about, "family.name", "expected a name");
  const std::string repair = about->get("repair") ? about->get("repair")->value_or(std::string{}) : std::string("scale");
  if (repair != "scale" && repair != "reject") {
    return reader.at(*about->get("repair"), "family.repair", "must be \"scale\" or \"reject\"");
  }
  family.repair = repair == "scale" ? RepairRule::scale : RepairRule::reject;
  for (const toml::table* table : reader.tables(root.get("speed"))) {
    if (!table) return reader.at(*root.get("speed"), "speed", "expected [[speed]] tables");
    auto limit = read_speed(reader, *table);
    if (!limit) return limit.error();
    family.speed_limits.push_back(std::move(*limit));
  }
  for (const toml::table* table : reader.tables(root.get("range"))) {
    if (!table) return reader.at(*root.get("range"), "range", "expected [[range]] tables");
    auto limit = read_range(reader, *table);
    if (!limit) return limit.error();
    family.range_limits.push_back(std::move(*limit));
  }
  return family;
}

double value_of(const GeneValue& value, const Genome& genome) {
  return value.gene == GeneValue::kConstant ? value.constant : genome[value.gene];
}

double amplitude_sum(const std::vector<GeneValue>& amplitudes, const Genome& genome, bool weighted) {
  double sum = 0.0;
  for (std::size_t n = 0; n < amplitudes.size(); ++n) {
    sum += (weighted ? static_cast<double>(n + 1) : 1.0) * std::abs(value_of(amplitudes[n], genome));
  }
  return sum;
}

void scale_amplitudes(const std::vector<GeneValue>& amplitudes, double factor, Genome& genome) {
  for (const GeneValue& amplitude : amplitudes) {
    if (amplitude.gene != GeneValue::kConstant) genome[amplitude.gene] *= factor;
  }
}

void add_note(std::string& notes, const std::string& note) { notes += (notes.empty() ? "" : "; ") + note; }

}  // namespace

Expected<std::vector<GeneSpec>> parse_gene_bounds(const toml::table& genes, std::string_view source_name) {
  // toml++ keeps keys sorted; the genome follows the order of the file.
  std::vector<std::pair<const toml::key*, const toml::node*>> entries;
  for (const auto& [key, node] : genes) entries.emplace_back(&key, &node);
  std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) {
    const auto& pa = a.first->source().begin;
    const auto& pb = b.first->source().begin;
    return pa.line != pb.line ? pa.line < pb.line : pa.column < pb.column;
  });
  std::vector<GeneSpec> out;
  for (const auto& [key, node] : entries) {
    const auto at = [&](std::string_view what) {
      return Error{fmt::format("{}:{}:{}: key 'genes.{}': {}", source_name, node->source().begin.line,
                               node->source().begin.column, key->str(), what)};
    };
    const toml::array* bounds = node->as_array();
    std::optional<double> low;
    std::optional<double> high;
    if (bounds && bounds->size() == 2) {
      low = bounds->get(0)->value<double>();
      high = bounds->get(1)->value<double>();
    }
    if (!low || !high) return at("must be [low, high]");
    if (!(std::isfinite(*low) && std::isfinite(*high) && *low <= *high)) return at("needs finite bounds with low <= high");
    out.push_back({std::string(key->str()), *low, *high});
  }
  if (out.empty()) return Error{fmt::format("{}: table [genes] has no gene", source_name)};
  return out;
}

Expected<Family> parse_family(std::string_view text, std::string_view source_name) {
  try {
    return read_family(toml::parse(text, source_name), source_name);
  } catch (const toml::parse_error& error) {
    const auto& where = error.source().begin;
    return Error{fmt::format("{}:{}:{}: {}", source_name, where.line, where.column, error.description())};
  }
}

Expected<Family> load_family(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return Error{fmt::format("{}: cannot read the gait family file", file.string())};
  std::ostringstream text;
  text << in.rdbuf();
  return parse_family(text.str(), file.string());
}

Realised realise(const Family& family, const Genome& asked) {
  Realised out{asked, Verdict::kept, {}};
  // Ranges first: clamping an offset and shrinking amplitudes never breaks a speed limit, and
  // shrinking for speed never breaks a range.
  for (const RangeLimit& limit : family.range_limits) {
    const double offset = value_of(limit.offset_deg, out.genome);
    const double swing = amplitude_sum(limit.amplitudes_deg, out.genome, false);
    if (offset - swing >= limit.low_deg && offset + swing <= limit.high_deg) continue;
    std::string note = fmt::format("range {}: C {} ± {} outside [{}, {}]", limit.label, format_double(offset),
                                   format_double(swing), limit.low_deg, limit.high_deg);
    const double clamped = std::clamp(offset, limit.low_deg, limit.high_deg);
    if (limit.offset_deg.gene != GeneValue::kConstant) out.genome[limit.offset_deg.gene] = clamped;
    const double room = std::min(clamped - limit.low_deg, limit.high_deg - clamped);
    scale_amplitudes(limit.amplitudes_deg, swing > 0 ? room / swing : 1.0, out.genome);
    add_note(out.note, note);
  }
  for (const SpeedLimit& limit : family.speed_limits) {
    const double period_s = value_of(limit.period_s, out.genome);
    const double speed = amplitude_sum(limit.amplitudes_deg, out.genome, true) * 2.0 * std::numbers::pi / period_s;
    if (speed <= limit.max_deg_s) continue;
    add_note(out.note, fmt::format("speed {}: {:.1f} deg/s over {}", limit.label, speed, limit.max_deg_s));
    scale_amplitudes(limit.amplitudes_deg, limit.max_deg_s / speed, out.genome);
  }
  if (!out.note.empty()) out.verdict = family.repair == RepairRule::scale ? Verdict::repaired : Verdict::rejected;
  if (out.verdict == Verdict::rejected) out.genome = asked;
  return out;
}

std::string bounds_violation(const Genome& genome, std::span<const GeneSpec> genes) {
  if (genome.size() != genes.size()) return fmt::format("{} genes, the run has {}", genome.size(), genes.size());
  for (std::size_t i = 0; i < genes.size(); ++i) {
    if (!(genome[i] >= genes[i].low && genome[i] <= genes[i].high)) {
      return fmt::format("gene {} = {} outside [{}, {}]", genes[i].name, format_double(genome[i]), genes[i].low, genes[i].high);
    }
  }
  return {};
}

}  // namespace gaitforge::ga
