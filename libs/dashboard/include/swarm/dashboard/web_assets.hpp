#pragma once
// The page's files (libs/dashboard/web/), embedded into the binary at build time so the
// dashboard works offline and from any folder.
#include <string_view>

namespace swarm::dashboard {

struct WebAsset {
  std::string_view path;  ///< "/index.html", "/dashboard.js", ...
  std::string_view content_type;
  std::string_view body;
};

/// The asset served at `path` ("/" is "/index.html"); nullptr when there is none.
const WebAsset* find_web_asset(std::string_view path);

}  // namespace swarm::dashboard
