#include "gaitforge/ga/pagmo_algorithm.hpp"

#include <algorithm>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <utility>

#include <boost/archive/text_iarchive.hpp>
#include <boost/archive/text_oarchive.hpp>
#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/de.hpp>
#include <pagmo/algorithms/pso_gen.hpp>
#include <pagmo/algorithms/xnes.hpp>
#include <pagmo/batch_evaluators/member_bfe.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/s11n.hpp>

#include "gaitforge/ga/rng.hpp"

namespace gaitforge::ga {
namespace {

// pagmo searches the unit cube; genes are its affine image. One scale for every gene keeps the
// step sizes of CMA-ES and xNES meaningful whether a gene is in degrees, radians or seconds.
using Point = pagmo::vector_double;

// The fitness pagmo sees: measured values, and for every other point a placeholder worse than
// any real fitness, with the point noted so the coordinator can evaluate it.
struct Lookup {
  std::map<Point, double> known;
  std::vector<Point> requested;  // in the order pagmo asked, each once
  bool missing = false;
  std::size_t largest_batch = 0;  // the most points one call of pagmo asked for at once

  double fitness(const Point& x) {
    if (std::find(requested.begin(), requested.end(), x) == requested.end()) requested.push_back(x);
    const auto it = known.find(x);
    if (it != known.end()) return it->second;
    missing = true;
    return std::numeric_limits<double>::max();
  }
};

struct UnitCubeProblem {
  std::shared_ptr<Lookup> lookup;
  std::size_t dimension = 0;

  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    lookup->largest_batch = std::max<std::size_t>(lookup->largest_batch, 1);
    return {lookup->fitness(x)};
  }
  // What pagmo's member_bfe calls: a whole generation at once (pso_gen in pagmo 2.18).
  pagmo::vector_double batch_fitness(const pagmo::vector_double& xs) const {
    pagmo::vector_double out;
    const std::size_t count = dimension ? xs.size() / dimension : 0;
    lookup->largest_batch = std::max(lookup->largest_batch, count);
    for (std::size_t i = 0; i < count; ++i) {
      out.push_back(lookup->fitness(Point(xs.begin() + static_cast<std::ptrdiff_t>(i * dimension),
                                          xs.begin() + static_cast<std::ptrdiff_t>((i + 1) * dimension))));
    }
    return out;
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {pagmo::vector_double(dimension, 0.0), pagmo::vector_double(dimension, 1.0)};
  }
  std::string get_name() const { return "gaitforge genes on the unit cube"; }
};

// Each pagmo algorithm runs one generation per evolve() call and keeps what it adapts between
// calls (memory = true), so the stored algorithm is the search state at a generation boundary.
std::optional<pagmo::algorithm> make_uda(std::string_view name, unsigned seed, double sigma0) {
  constexpr double kTolerance = 1e-9;  // pagmo's own stops off in practice: the coordinator stops runs
  if (name == "cmaes") return pagmo::algorithm{pagmo::cmaes(1, -1, -1, -1, -1, sigma0, kTolerance, kTolerance, true, true, seed)};
  if (name == "xnes") return pagmo::algorithm{pagmo::xnes(1, -1, -1, -1, sigma0, kTolerance, kTolerance, true, true, seed)};
  if (name == "pso") {
    pagmo::pso_gen pso(1, 0.7298, 2.05, 2.05, 0.5, 5, 2, 4, true, seed);
    pso.set_bfe(pagmo::bfe{pagmo::member_bfe{}});
    return pagmo::algorithm{std::move(pso)};
  }
  if (name == "de") return pagmo::algorithm{pagmo::de(1, 0.8, 0.9, 2, kTolerance, kTolerance, seed)};
  return std::nullopt;
}

// pagmo 2.18's CMA-ES archives a scratch vector it never initialises; a non-finite value there
// would make the archive unreadable (Boost's text archive cannot read nan or inf back), so such
// tokens are written as 0. They are never read before being overwritten.
std::string to_text(const pagmo::algorithm& algorithm) {
  std::ostringstream text;
  {
    boost::archive::text_oarchive archive(text);
    archive << algorithm;
  }
  const std::string archive = text.str();
  std::string out;
  std::size_t start = 0;
  while (start < archive.size()) {
    const std::size_t space = std::min(archive.find(' ', start), archive.size());
    const std::string_view token(archive.data() + start, space - start);
    const bool non_finite = token == "nan" || token == "-nan" || token == "inf" || token == "-inf";
    out += non_finite ? std::string_view("0") : token;
    if (space < archive.size()) out += ' ';
    start = space + 1;
  }
  return out;
}

toml::array to_toml(const std::vector<Point>& points) {
  toml::array out;
  for (const Point& point : points) {
    toml::array row;
    for (double u : point) row.push_back(u);
    out.push_back(std::move(row));
  }
  return out;
}

toml::array to_toml(const std::vector<double>& values) {
  toml::array out;
  for (double value : values) out.push_back(value);
  return out;
}

Expected<std::vector<Point>> points_from(const toml::table& state, std::string_view key, std::size_t dimension) {
  const toml::array* rows = state[key].as_array();
  if (!rows) return Error{"checkpoint: algorithm." + std::string(key) + " missing"};
  std::vector<Point> points;
  for (const toml::node& row : *rows) {
    const toml::array* values = row.as_array();
    if (!values || values->size() != dimension) {
      return Error{"checkpoint: algorithm." + std::string(key) + " does not match the genes"};
    }
    Point point;
    for (const toml::node& value : *values) point.push_back(value.value<double>().value_or(-1.0));
    if (std::any_of(point.begin(), point.end(), [](double u) { return !(u >= 0.0 && u <= 1.0); })) {
      return Error{"checkpoint: algorithm." + std::string(key) + " holds a point outside the unit cube"};
    }
    points.push_back(std::move(point));
  }
  return points;
}

Expected<std::vector<double>> values_from(const toml::table& state, std::string_view key, std::size_t count) {
  const toml::array* values = state[key].as_array();
  if (!values || values->size() != count) {
    return Error{"checkpoint: algorithm." + std::string(key) + " must list one value per point"};
  }
  std::vector<double> out;
  for (const toml::node& value : *values) {
    const auto number = value.value<double>();
    if (!number) return Error{"checkpoint: algorithm." + std::string(key) + " must hold numbers"};
    out.push_back(*number);
  }
  return out;
}

class PagmoAlgorithm final : public Algorithm {
 public:
  PagmoAlgorithm(std::string name, PagmoSettings settings, std::vector<GeneSpec> genes, std::uint64_t seed)
      : name_(std::move(name)),
        settings_(std::move(settings)),
        algorithm_(*make_uda(name_, epoch_seed(seed, 0), settings_.sigma0)),
        population_size_(settings_.population),
        genes_(std::move(genes)),
        seed_(seed),
        rng_(seed),
        population_seed_(static_cast<unsigned>(seed)),
        restart_stall_generations_(settings_.restart_stall_generations) {}

  std::string_view name() const override { return name_; }

  std::vector<Genome> ask() override {
    if (points_.empty()) {
      Rng rng = rng_;  // the same initial population however often it is asked for
      asked_.clear();
      for (std::size_t i = 0; i < population_size_; ++i) {
        Point point;
        for (std::size_t g = 0; g < genes_.size(); ++g) point.push_back(rng.uniform01());
        // The given genomes start the first epoch only; a restart searches afresh.
        asked_.push_back(restarts_ == 0 && i < settings_.initial.size() ? to_point(settings_.initial[i]) : std::move(point));
      }
    } else {
      asked_ = run_generation().lookup->requested;
      // pagmo's algorithm stopped on its own tolerances (a population scored alike, as when every
      // evaluation failed): where restarts are on the search starts afresh, else it has converged.
      if (asked_.empty() && restart_stall_generations_ > 0) {
        restart();
        return ask();
      }
    }
    std::vector<Genome> genomes;
    for (const Point& point : asked_) genomes.push_back(to_genome(point));
    return genomes;
  }

  void tell(std::span<const double> fitness) override {
    for (std::size_t i = 0; i < asked_.size() && i < fitness.size(); ++i) known_[asked_[i]] = fitness[i];
    ++batches_;
    if (points_.empty()) {
      for (std::size_t i = 0; i < asked_.size(); ++i) {
        points_.push_back(asked_[i]);
        fitness_.push_back(known_[asked_[i]]);
      }
      known_.clear();
      note_epoch_progress();
    } else {
      Generation next = run_generation();
      // A generation whose later points depend on earlier fitness needs more than one batch.
      if (!next.lookup->missing) commit(next);
    }
    asked_.clear();
  }

  toml::table save_state() const override {
    std::vector<Point> known_points;
    std::vector<double> known_fitness;
    for (const auto& [point, value] : known_) {
      known_points.push_back(point);
      known_fitness.push_back(value);
    }
    return toml::table{{"name", name_},
                       {"pagmo_generations", static_cast<std::int64_t>(generations_)},
                       {"batches", static_cast<std::int64_t>(batches_)},
                       {"largest_pagmo_batch", static_cast<std::int64_t>(largest_batch_)},
                       {"restarts", static_cast<std::int64_t>(restarts_)},
                       {"epoch_best", epoch_best_},
                       {"epoch_stall_generations", static_cast<std::int64_t>(epoch_stall_)},
                       {"population", to_toml(points_)},
                       {"fitness", to_toml(fitness_)},
                       {"known_points", to_toml(known_points)},
                       {"known_fitness", to_toml(known_fitness)},
                       {"pagmo_algorithm", to_text(algorithm_)}};
  }

  Status restore_state(const toml::table& state) override {
    if (state["name"].value_or(std::string{}) != name_) return Error{"the checkpoint is not of " + name_};
    auto points = points_from(state, "population", genes_.size());
    if (!points) return points.error();
    auto fitness = values_from(state, "fitness", points->size());
    if (!fitness) return fitness.error();
    auto known_points = points_from(state, "known_points", genes_.size());
    if (!known_points) return known_points.error();
    auto known_fitness = values_from(state, "known_fitness", known_points->size());
    if (!known_fitness) return known_fitness.error();
    pagmo::algorithm algorithm = algorithm_;
    try {
      std::istringstream text(state["pagmo_algorithm"].value_or(std::string{}));
      boost::archive::text_iarchive archive(text);
      archive >> algorithm;
    } catch (const std::exception& error) {
      return Error{std::string("checkpoint: algorithm.pagmo_algorithm: ") + error.what()};
    }
    if (algorithm.get_name() != algorithm_.get_name()) return Error{"checkpoint: algorithm.pagmo_algorithm is not " + name_};
    algorithm_ = std::move(algorithm);
    points_ = std::move(*points);
    fitness_ = std::move(*fitness);
    known_.clear();
    for (std::size_t i = 0; i < known_points->size(); ++i) known_[(*known_points)[i]] = (*known_fitness)[i];
    generations_ = static_cast<std::size_t>(state["pagmo_generations"].value_or(std::int64_t{0}));
    batches_ = static_cast<std::size_t>(state["batches"].value_or(std::int64_t{0}));
    largest_batch_ = static_cast<std::size_t>(state["largest_pagmo_batch"].value_or(std::int64_t{0}));
    restarts_ = static_cast<std::size_t>(state["restarts"].value_or(std::int64_t{0}));
    epoch_best_ = state["epoch_best"].value_or(std::numeric_limits<double>::max());
    epoch_stall_ = static_cast<std::size_t>(state["epoch_stall_generations"].value_or(std::int64_t{0}));
    rng_ = epoch_rng(seed_, restarts_);
    asked_.clear();
    return success();
  }

 private:
  struct Generation {
    pagmo::algorithm algorithm;
    pagmo::population population;
    std::shared_ptr<Lookup> lookup;
  };

  // One generation from the stored state, on copies: the stored state changes only in commit().
  Generation run_generation() const {
    auto lookup = std::make_shared<Lookup>();
    lookup->known = known_;
    pagmo::population population{pagmo::problem{UnitCubeProblem{lookup, genes_.size()}}, 0, population_seed_};
    for (std::size_t i = 0; i < points_.size(); ++i) population.push_back(points_[i], {fitness_[i]});
    pagmo::algorithm algorithm = algorithm_;
    population = algorithm.evolve(population);
    return {std::move(algorithm), std::move(population), std::move(lookup)};
  }

  void commit(Generation& next) {
    algorithm_ = std::move(next.algorithm);
    points_ = next.population.get_x();
    fitness_.clear();
    for (const pagmo::vector_double& f : next.population.get_f()) fitness_.push_back(f.front());
    largest_batch_ = std::max(largest_batch_, next.lookup->largest_batch);
    known_.clear();
    ++generations_;
    note_epoch_progress();
    if (restart_stall_generations_ > 0 && epoch_stall_ >= restart_stall_generations_) restart();
  }

  // The best of this epoch (since the start or the last restart) and how long it has stood.
  void note_epoch_progress() {
    const double best = *std::min_element(fitness_.begin(), fitness_.end());
    if (best < epoch_best_ - kImprovement) {
      epoch_best_ = best;
      epoch_stall_ = 0;
    } else {
      ++epoch_stall_;
    }
  }

  // A new epoch: a fresh algorithm with its own seed, and the next ask() draws a new population.
  void restart() {
    ++restarts_;
    algorithm_ = *make_uda(name_, epoch_seed(seed_, restarts_), settings_.sigma0);
    rng_ = epoch_rng(seed_, restarts_);
    points_.clear();
    fitness_.clear();
    epoch_best_ = std::numeric_limits<double>::max();
    epoch_stall_ = 0;
  }

  static unsigned epoch_seed(std::uint64_t seed, std::size_t epoch) {
    Rng seeds(seed + epoch);
    return static_cast<unsigned>(seeds.below(1ull << 32));
  }
  // Epoch 0 draws the initial population from the run's seed, as before restarts existed.
  static Rng epoch_rng(std::uint64_t seed, std::size_t epoch) {
    Rng rng(seed);
    for (std::size_t i = 0; i < epoch; ++i) rng = Rng(rng.below(1ull << 62) + 1);
    return rng;
  }

  static constexpr double kImprovement = 1e-6;

  Point to_point(const Genome& genome) const {
    Point point;
    for (std::size_t g = 0; g < genes_.size(); ++g) {
      const double range = genes_[g].high - genes_[g].low;
      point.push_back(range > 0 ? std::clamp((genome[g] - genes_[g].low) / range, 0.0, 1.0) : 0.0);
    }
    return point;
  }

  Genome to_genome(const Point& point) const {
    Genome genome;
    for (std::size_t g = 0; g < genes_.size(); ++g) {
      genome.push_back(genes_[g].low + point[g] * (genes_[g].high - genes_[g].low));
    }
    return genome;
  }

  std::string name_;
  PagmoSettings settings_;
  pagmo::algorithm algorithm_;
  std::size_t population_size_;
  std::vector<GeneSpec> genes_;
  std::uint64_t seed_;
  Rng rng_;  // draws the epoch's initial population; unused once it has been told
  unsigned population_seed_;
  std::vector<Point> points_;  // pagmo's population after the last finished generation
  std::vector<double> fitness_;
  std::map<Point, double> known_;  // fitness measured for the generation under way
  std::vector<Point> asked_;
  std::size_t generations_ = 0;
  std::size_t batches_ = 0;
  std::size_t largest_batch_ = 0;
  std::size_t restart_stall_generations_;
  std::size_t restarts_ = 0;
  double epoch_best_ = std::numeric_limits<double>::max();
  std::size_t epoch_stall_ = 0;
};

}  // namespace

Expected<std::unique_ptr<Algorithm>> make_pagmo_algorithm(std::string_view name, PagmoSettings settings,
                                                          std::vector<GeneSpec> genes, std::uint64_t seed) {
  // CMA-ES, xNES and DE (variant 2) need at least 5 individuals in pagmo 2.18.
  if (settings.population < 5) return Error{std::string(name) + " needs a population of at least 5"};
  if (!(settings.sigma0 > 0 && settings.sigma0 <= 1)) return Error{"sigma0 must lie in (0, 1]"};
  if (!make_uda(name, 0, settings.sigma0)) return Error{"unknown pagmo algorithm '" + std::string(name) + "'"};
  return std::unique_ptr<Algorithm>(std::make_unique<PagmoAlgorithm>(std::string(name), std::move(settings), std::move(genes), seed));
}

}  // namespace gaitforge::ga
