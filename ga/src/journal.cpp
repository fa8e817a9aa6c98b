#include "gaitforge/ga/journal.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "gaitforge/ga/number_text.hpp"

namespace gaitforge::ga {
namespace {

std::vector<std::string> split(const std::string& line, char separator) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, separator)) fields.push_back(field);
  if (!line.empty() && line.back() == separator) fields.emplace_back();
  return fields;
}

// generation,individual,status,attempts,fitness,<genes...>,reason
std::optional<JournalEntry> parse_line(const std::string& line, std::size_t gene_count) {
  const std::vector<std::string> fields = split(line, ',');
  if (fields.size() != 6 + gene_count) return std::nullopt;
  JournalEntry entry;
  const auto generation = parse_double(fields[0]);
  const auto individual = parse_double(fields[1]);
  const auto attempts = parse_double(fields[3]);
  const auto fitness = parse_double(fields[4]);
  if (!generation || !individual || !attempts || !fitness || (fields[2] != "ok" && fields[2] != "failed")) return std::nullopt;
  entry.generation = static_cast<std::size_t>(*generation);
  entry.individual = static_cast<std::size_t>(*individual);
  entry.failed = fields[2] == "failed";
  entry.attempts = static_cast<int>(*attempts);
  entry.fitness = *fitness;
  for (std::size_t i = 0; i < gene_count; ++i) {
    const auto gene = parse_double(fields[5 + i]);
    if (!gene) return std::nullopt;
    entry.genes.push_back(*gene);
  }
  entry.reason = fields.back();
  return entry;
}

std::string one_field(std::string text) {
  for (char& c : text) {
    if (c == ',' || c == '\n' || c == '\r') c = ';';
  }
  return text;
}

}  // namespace

Expected<Journal> Journal::open(const std::filesystem::path& file, std::span<const GeneSpec> genes) {
  std::vector<JournalEntry> entries;
  if (!std::filesystem::exists(file)) {
    std::ofstream out(file);
    out << "generation,individual,status,attempts,fitness";
    for (const GeneSpec& gene : genes) out << "," << gene.name;
    out << ",reason\n";
    if (!out) return Error{"cannot create " + file.string()};
    return Journal(file, std::move(entries));
  }
  std::ifstream in(file, std::ios::binary);
  std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // A kill can cut the last line short: keep whole lines only, so appends start on a fresh line.
  const std::size_t complete = content.rfind('\n') == std::string::npos ? 0 : content.rfind('\n') + 1;
  if (complete != content.size()) std::filesystem::resize_file(file, complete);
  std::istringstream lines(content.substr(0, complete));
  std::string line;
  std::getline(lines, line);  // header
  std::size_t number = 1;
  while (std::getline(lines, line)) {
    ++number;
    auto entry = parse_line(line, genes.size());
    if (!entry) return Error{file.string() + ":" + std::to_string(number) + ": not a journal line for these genes"};
    entries.push_back(std::move(*entry));
  }
  return Journal(file, std::move(entries));
}

Status Journal::append(const JournalEntry& entry) {
  std::string line = std::to_string(entry.generation) + "," + std::to_string(entry.individual) + "," +
                     (entry.failed ? "failed" : "ok") + "," + std::to_string(entry.attempts) + "," +
                     format_double(entry.fitness);
  for (double gene : entry.genes) line += "," + format_double(gene);
  line += "," + one_field(entry.reason) + "\n";
  // One write per line on an O_APPEND file: a kill leaves whole lines or a cut last line. No
  // fsync: what a killed coordinator wrote is kept by the kernel; a power cut may cost the last lines.
  const int fd = ::open(file_.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd < 0) return Error{"cannot open " + file_.string() + ": " + std::strerror(errno)};
  const ssize_t written = ::write(fd, line.data(), line.size());
  ::close(fd);
  if (written != static_cast<ssize_t>(line.size())) return Error{"cannot append to " + file_.string()};
  entries_.push_back(entry);
  return success();
}

}  // namespace gaitforge::ga
