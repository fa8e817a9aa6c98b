#include "static_content.hpp"

#include <fstream>
#include <sstream>

#include "web_assets.hpp"

namespace gaitforge::view {

namespace {

std::optional<std::string> read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  return std::move(text).str();
}

constexpr std::string_view kJavascript = "text/javascript; charset=utf-8";

}  // namespace

Expected<StaticContent> StaticContent::load(const std::string& three_dir) {
  StaticContent content;
  content.set("/", "text/html; charset=utf-8", std::string(web::kIndexHtml));
  content.set("/viewer.js", std::string(kJavascript), std::string(web::kViewerJs));
  content.set("/style.css", "text/css; charset=utf-8", std::string(web::kStyleCss));
  for (const auto& [url, file] : {std::pair{"/three.min.js", "/three.min.js"},
                                  std::pair{"/OrbitControls.js", "/examples/js/controls/OrbitControls.js"}}) {
    const std::string path = three_dir + file;
    auto text = read_file(path);
    if (!text) return Error{"three.js: cannot read " + path + " (install Debian's libjs-three or pass --three-dir)"};
    content.set(url, std::string(kJavascript), std::move(*text));
  }
  return content;
}

std::optional<Document> StaticContent::find(std::string_view target) const {
  target = target.substr(0, target.find('?'));
  const auto it = documents_.find(target);
  if (it == documents_.end()) return std::nullopt;
  return it->second;
}

void StaticContent::set(std::string path, std::string content_type, std::string body) {
  documents_[std::move(path)] = {std::move(content_type), std::make_shared<const std::string>(std::move(body))};
}

}  // namespace gaitforge::view
