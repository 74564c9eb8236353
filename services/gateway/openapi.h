// The OpenAPI 3.0.3 description of the API: services/gateway/openapi.json, embedded at build
// time, with the parts that follow the indicator table (the Indicators schema, the sort
// columns) filled in from it, so the document cannot fall behind the code.
#pragma once

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace evogait::gateway {

std::string_view OpenApiTemplate();       // the embedded file as it is
const nlohmann::json& OpenApiDocument();  // with the derived parts, built once

}  // namespace evogait::gateway
