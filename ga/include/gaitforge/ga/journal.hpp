// evaluations.csv in the run folder: one line per finished evaluation, appended as it finishes.
// It is the log of every evaluation and the state --resume rebuilds its cache from, so a
// coordinator killed mid-generation redoes no finished evaluation.
#pragma once

#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "gaitforge/error/expected.hpp"
#include "gaitforge/ga/genome.hpp"

namespace gaitforge::ga {

struct JournalEntry {
  std::size_t generation = 0;
  std::size_t individual = 0;
  Genome genes;
  double fitness = 0;
  int attempts = 0;
  bool failed = false;
  std::string reason;  // why it failed, empty otherwise
};

class Journal {
 public:
  // Reads the entries already there (a line cut short by a kill is dropped from the file) and
  // opens the file for appending; creates it with a header when absent.
  static Expected<Journal> open(const std::filesystem::path& file, std::span<const GeneSpec> genes);

  const std::vector<JournalEntry>& entries() const { return entries_; }
  Status append(const JournalEntry& entry);

 private:
  Journal(std::filesystem::path file, std::vector<JournalEntry> entries) : file_(std::move(file)), entries_(std::move(entries)) {}
  std::filesystem::path file_;
  std::vector<JournalEntry> entries_;
};

}  // namespace gaitforge::ga
