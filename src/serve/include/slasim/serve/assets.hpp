// The files built into the executable: the page (web/) and the seed design, so that `serve`
// needs nothing at run time but itself (no CDN, no files beside the binary).
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace slasim::serve {

struct Asset {
  std::string_view content;
  std::string content_type;
};

// The page's file at a URL path ("/" is index.html), or empty.
std::optional<Asset> findAsset(const std::string& url_path);

// examples/fsae_baseline.json, the design opened when none is given.
std::string_view seedDesignText();

}  // namespace slasim::serve
