// The OpenAPI 3.0.3 description of the API, embedded from services/gateway/openapi.json at
// build time.
#pragma once

#include <string_view>

namespace evogait::gateway {

std::string_view OpenApiDocument();

}  // namespace evogait::gateway
