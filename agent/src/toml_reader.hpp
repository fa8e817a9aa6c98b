// The agent's TOML reading helpers for gait, params and family files: every problem becomes
// "file:line: key: what". Private to the agent's sources.
#pragma once

#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "gaitforge/error/expected.hpp"

namespace gaitforge::agent {

// Raised inside the parser only; parse_gait_file turns it into an Error value.
struct FileError {
  std::string message;
};

class Reader {
 public:
  explicit Reader(std::string_view source) : source_(source) {}

  [[noreturn]] void fail(const toml::node* node, std::string_view key, std::string_view what) const {
    if (node != nullptr && node->source().begin.line > 0) {
      throw FileError{fmt::format("{}:{}: {}: {}", source_, node->source().begin.line, key, what)};
    }
    throw FileError{fmt::format("{}: {}: {}", source_, key, what)};
  }

  double number(const toml::node& node, std::string_view key) const {
    std::optional<double> value = node.value<double>();
    if (!node.is_number() || !value) fail(&node, key, "expected a number");
    if (!std::isfinite(*value)) fail(&node, key, "expected a finite number");
    return *value;
  }

  double number_in(const toml::table& table, std::string_view table_name, std::string_view key,
                   double fallback) const {
    const toml::node* node = table.get(key);
    return node == nullptr ? fallback : number(*node, qualified(table_name, key));
  }

  std::string string_in(const toml::table& table, std::string_view table_name, std::string_view key) const {
    const toml::node* node = table.get(key);
    if (node == nullptr) fail(&table, qualified(table_name, key), "missing");
    std::optional<std::string> value = node->value_exact<std::string>();
    if (!value) fail(node, qualified(table_name, key), "expected a string");
    return *value;
  }

  bool boolean_in(const toml::table& table, std::string_view table_name, std::string_view key, bool fallback) const {
    const toml::node* node = table.get(key);
    if (node == nullptr) return fallback;
    std::optional<bool> value = node->value_exact<bool>();
    if (!value) fail(node, qualified(table_name, key), "expected true or false");
    return *value;
  }

  const toml::array& array_of(const toml::node& node, std::string_view key, std::size_t size) const {
    const toml::array* array = node.as_array();
    if (array == nullptr) fail(&node, key, "expected an array of numbers");
    if (size != 0 && array->size() != size) {
      fail(&node, key, fmt::format("expected {} numbers, found {}", size, array->size()));
    }
    return *array;
  }

  const toml::table& table_of(const toml::node& node, std::string_view key) const {
    const toml::table* table = node.as_table();
    if (table == nullptr) fail(&node, key, "expected a table");
    return *table;
  }

  void only_keys(const toml::table& table, std::string_view table_name,
                 std::initializer_list<std::string_view> allowed) const {
    for (const auto& [key, node] : table) {
      bool known = false;
      for (std::string_view name : allowed) known = known || key.str() == name;
      if (!known) fail(&node, qualified(table_name, key.str()), "unknown key");
    }
  }

  static std::string qualified(std::string_view table_name, std::string_view key) {
    return table_name.empty() ? std::string(key) : fmt::format("{}.{}", table_name, key);
  }

 private:
  std::string_view source_;
};

// Parses `text` as TOML and reads its root with `read(reader, root)`: a syntax error or a
// FileError raised by the reader becomes the Error, naming the source and line.
template <class T, class Read>
Expected<T> read_toml(std::string_view text, std::string_view source_name, Read read) {
  try {
    const toml::table root = toml::parse(text, source_name);
    return read(Reader(source_name), root);
  } catch (const toml::parse_error& error) {
    return Error{fmt::format("{}:{}: {}", source_name, error.source().begin.line, error.description())};
  } catch (const FileError& error) {
    return Error{error.message};
  }
}

// The whole of `path`; `what` names the file in the error ("the gait file").
inline Expected<std::string> read_text_file(const std::filesystem::path& path, std::string_view what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{fmt::format("{}: cannot open {}", path.string(), what)};
  std::ostringstream text;
  text << in.rdbuf();
  return std::move(text).str();
}

}  // namespace gaitforge::agent
