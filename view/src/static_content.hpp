// What the HTTP side serves: the page (built into the program), three.js from a Debian
// libjs-three folder read once at start, and data documents the viewer sets (run listing).
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "gaitforge/error/expected.hpp"

namespace gaitforge::view {

struct Document {
  std::string content_type;
  std::shared_ptr<const std::string> body;
};

class StaticContent {
 public:
  // The page plus three.min.js and OrbitControls.js from `three_dir` (Debian: /usr/share/javascript/three).
  // A missing file is an error naming it.
  static Expected<StaticContent> load(const std::string& three_dir);

  // The document at `target` ("/", "/viewer.js", ...; the query is ignored), or nullopt.
  std::optional<Document> find(std::string_view target) const;
  void set(std::string path, std::string content_type, std::string body);

 private:
  std::map<std::string, Document, std::less<>> documents_;
};

}  // namespace gaitforge::view
