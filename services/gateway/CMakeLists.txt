# The gateway's HTTP layer: a library so the executable and the tests share it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)

# The OpenAPI document is embedded in the library, so the binary needs no file at run time.
set(openapi_json "${CMAKE_CURRENT_SOURCE_DIR}/openapi.json")
set(openapi_cpp "${CMAKE_CURRENT_BINARY_DIR}/openapi_embedded.cpp")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${openapi_json}")
file(READ "${openapi_json}" openapi_text)
file(CONFIGURE OUTPUT "${openapi_cpp}" CONTENT
  "// Generated from services/gateway/openapi.json by services/gateway/CMakeLists.txt. Do not edit.\n#include \"openapi.h\"\nnamespace evogait::gateway {\nstd::string_view OpenApiDocument() {\n  static constexpr std::string_view kDocument = R\"evogait_json(${openapi_text})evogait_json\";\n  return kDocument;\n}\n}  // namespace evogait::gateway\n"
  @ONLY)

add_library(evogait_gateway
  api.cpp
  local_farm.cpp
  ${openapi_cpp}
)
target_include_directories(evogait_gateway PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(evogait_gateway
  PUBLIC evogait_experiment evogait_sim evogait_store nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::HTTPLIB Threads::Threads)
evogait_target_defaults(evogait_gateway)

# The executable: the HTTP layer above wired to the DDS farm.
add_executable(evogait-gateway gateway_main.cpp dds_farm.cpp)
target_link_libraries(evogait-gateway PRIVATE evogait_gateway evogait_dds evogait_service CLI11::CLI11)
evogait_target_defaults(evogait-gateway)
