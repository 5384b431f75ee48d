// The page of `taugait view` (index.html and its bundle), compiled into the binary at build time
// from services/view/web by esbuild: nothing is read from disk or fetched at run time.
#pragma once

#include <string_view>
#include <vector>

namespace taugait::view {

struct Asset {
  std::string_view path;          // the route, e.g. "/" or "/app.js"
  std::string_view content_type;  // e.g. "text/javascript; charset=utf-8"
  std::string_view bytes;
};

const std::vector<Asset>& page_assets();

}  // namespace taugait::view
