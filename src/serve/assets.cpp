#include "slasim/serve/assets.hpp"

#include "embedded_files.hpp"

namespace slasim::serve {

namespace {

std::string contentType(std::string_view name) {
  auto endsWith = [&](std::string_view ext) {
    return name.size() >= ext.size() && name.compare(name.size() - ext.size(), ext.size(), ext) == 0;
  };
  if (endsWith(".html")) return "text/html; charset=utf-8";
  if (endsWith(".js")) return "text/javascript; charset=utf-8";
  if (endsWith(".css")) return "text/css; charset=utf-8";
  if (endsWith(".svg")) return "image/svg+xml";
  if (endsWith(".png")) return "image/png";
  if (endsWith(".json")) return "application/json";
  return "application/octet-stream";
}

std::optional<std::string_view> embedded(std::string_view name) {
  for (std::size_t i = 0; i < kEmbeddedFileCount; ++i)
    if (kEmbeddedFiles[i].name == name) return std::string_view(kEmbeddedFiles[i].data, kEmbeddedFiles[i].size);
  return std::nullopt;
}

}  // namespace

std::optional<Asset> findAsset(const std::string& url_path) {
  // Only the page's own files, by exact name: no path from the request reaches the file system.
  const std::string name = url_path == "/" ? "web/index.html" : "web" + url_path;
  if (url_path.find('/', 1) != std::string::npos) return std::nullopt;
  const auto content = embedded(name);
  if (!content) return std::nullopt;
  return Asset{*content, contentType(name)};
}

std::string_view seedDesignText() { return *embedded("examples/fsae_baseline.json"); }

}  // namespace slasim::serve
