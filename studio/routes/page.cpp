#include <fmt/format.h>

#include "studio/page_assets.hpp"
#include "studio/routes/answers.hpp"
#include "studio/routes/routes.hpp"

namespace anygeo::studio {

Route page_route() {
  return [](const httplib::Request& req, httplib::Response& res) {
    const PageAsset* asset = page_asset(req.path);
    if (!asset) return error_answer(res, 404, fmt::format("{}: no such page", req.path));
    res.set_content(asset->bytes.data(), asset->bytes.size(), content_type_of(asset->name));
  };
}

}  // namespace anygeo::studio
