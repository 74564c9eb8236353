# The gateway's HTTP layer: a library so the executable and the tests share it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)

# The OpenAPI document is embedded in the library, so the binary needs no file at run time.
set(openapi_json "${CMAKE_CURRENT_SOURCE_DIR}/openapi.json")
set(openapi_cpp "${CMAKE_CURRENT_BINARY_DIR}/openapi_embedded.cpp")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${openapi_json}")
file(READ "${openapi_json}" openapi_text)
file(CONFIGURE OUTPUT "${openapi_cpp}" CONTENT
  "// Generated from services/gateway/openapi.json by services/gateway/CMakeLists.txt. Do not edit.\n#include \"openapi.h\"\nnamespace evogait::gateway {\nstd::string_view OpenApiTemplate() {\n  static constexpr std::string_view kDocument = R\"evogait_json(${openapi_text})evogait_json\";\n  return kDocument;\n}\n}  // namespace evogait::gateway\n"
  @ONLY)

find_package(prometheus-cpp REQUIRED)

# The HTTP layer runs no physics: it links the store, the experiment configuration, the
# engine-neutral trial types and the exporter (the robot model's limits) only.
add_library(evogait_gateway
  api.cpp
  web_bundle.cpp
  http.cpp
  query.cpp
  router.cpp
  views.cpp
  metrics.cpp
  openapi.cpp
  ${openapi_cpp}
)
target_include_directories(evogait_gateway PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(evogait_gateway
  PUBLIC evogait_experiment evogait_sim_core evogait_store evogait_export nlohmann_json::nlohmann_json PkgConfig::HTTPLIB
  PRIVATE prometheus-cpp::core Threads::Threads)
evogait_target_defaults(evogait_gateway)

# In-process evaluation (single-host use and tests): the one gateway target with physics.
add_library(evogait_gateway_local INTERFACE)
target_include_directories(evogait_gateway_local INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/local)
target_link_libraries(evogait_gateway_local INTERFACE evogait_gateway evogait_local_evaluator)

# The executable: the HTTP layer wired to the DDS farm; with -DEVOGAIT_GATEWAY_LOCAL=ON also
# --local-threads, which runs POST /evaluations in the gateway's own process.
option(EVOGAIT_GATEWAY_LOCAL "Build evogait-gateway with in-process evaluation (--local-threads)" OFF)
add_executable(evogait-gateway gateway_main.cpp dds_farm.cpp)
target_link_libraries(evogait-gateway PRIVATE evogait_gateway evogait_remote_farm evogait_service)
if(EVOGAIT_GATEWAY_LOCAL)
  target_link_libraries(evogait-gateway PRIVATE evogait_gateway_local)
  target_compile_definitions(evogait-gateway PRIVATE EVOGAIT_GATEWAY_LOCAL=1)
endif()
evogait_target_defaults(evogait-gateway)
# The dashboard: web/ in the data folder (data_dir.h; build/web in the build tree), unless
# EVOGAIT_WEB or --web.
