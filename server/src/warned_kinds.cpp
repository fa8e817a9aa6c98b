#include "warned_kinds.hpp"

namespace gaitforge::server {

bool WarnedKinds::first(IgnoredInput kind) { return ++counts_[static_cast<std::size_t>(kind)] == 1; }

bool WarnedKinds::first(IgnoredInput kind, std::string_view detail, std::string_view name) {
  ++counts_[static_cast<std::size_t>(kind)];
  const Key key{kind, detail, name};
  if (seen_.find(key) != seen_.end()) return false;
  seen_.insert({kind, std::string(detail), std::string(name)});
  return true;
}

}  // namespace gaitforge::server
