cmake_minimum_required(VERSION 3.25)
project(evogait VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Binaries go to the build tree: build/bin with the README's default build directory, and a
# second build directory never overwrites the first one's.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(EVOGAIT_SOURCE_DIR ${PROJECT_SOURCE_DIR})

option(EVOGAIT_BUILD_TESTS "Build the tests" ON)
option(EVOGAIT_BUILD_BENCH "Build the benchmarks" ON)

# Warnings are errors in our own code only; third-party headers are included as SYSTEM.
set(EVOGAIT_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Werror)
function(evogait_target_defaults target)
  target_compile_options(${target} PRIVATE ${EVOGAIT_WARNINGS})
endfunction()

find_package(Threads REQUIRED)
find_package(Eigen3 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(urdfdom REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(Pagmo REQUIRED)

include(third_party/bullet/bullet.cmake)

add_library(evogait_urdfdom INTERFACE)
target_include_directories(evogait_urdfdom SYSTEM INTERFACE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(evogait_urdfdom INTERFACE ${urdfdom_LIBRARIES})

add_compile_definitions(EVOGAIT_MODELS_DIR="${PROJECT_SOURCE_DIR}/models"
                        EVOGAIT_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")

add_subdirectory(libs/common)
add_subdirectory(libs/robot)
add_subdirectory(libs/gait)
add_subdirectory(libs/mujoco)
add_subdirectory(libs/sim)
add_subdirectory(libs/evolve)
add_subdirectory(libs/store)
add_subdirectory(libs/experiment)
add_subdirectory(libs/local_evaluator)
add_subdirectory(libs/export)
add_subdirectory(libs/live)
add_subdirectory(libs/render)
add_subdirectory(services/common)
add_subdirectory(services/dds)
add_subdirectory(services/simulator)
add_subdirectory(services/evolution)
add_subdirectory(services/gateway)
add_subdirectory(services/robot)
add_subdirectory(examples)
add_subdirectory(tools)

if(EVOGAIT_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  enable_testing()
  add_subdirectory(tests)
endif()
if(EVOGAIT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
