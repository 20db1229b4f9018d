# autoexp: long-term robot experimentation and learning from experience.
# One folder = one library target = one namespace (see DESIGN.md).
cmake_minimum_required(VERSION 3.22)
project(autoexp VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(AUTOEXP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(AUTOEXP_WERROR "Treat warnings as errors" ON)
option(AUTOEXP_BUILD_TESTS "Build the Catch2 test binaries" ON)
option(AUTOEXP_BUILD_BENCH "Build the benchmark executables under bench/" ON)

add_compile_options(-Wall -Wextra)
if(AUTOEXP_WERROR)
  add_compile_options(-Werror)
endif()
if(AUTOEXP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # GCC 12's flow analysis under ASan reports libstdc++'s own <regex> and <functional>
  # internals as maybe-uninitialized (false positives outside our code)
  add_compile_options(-Wno-maybe-uninitialized)
endif()

include(cmake/dependencies.cmake)
include(cmake/embed.cmake)

# All programs (autoexp, tablesetter, benchmarks) land in build/bin so that the
# supervisor finds sibling workers next to itself.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")

# Where tests and tools find the repository's own data (knowledge, models, testdata).
set(AUTOEXP_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
configure_file(cmake/build_info.h.in "${CMAKE_CURRENT_BINARY_DIR}/generated/autoexp/build_info.h" @ONLY)
add_library(autoexp_build_info INTERFACE)
target_include_directories(autoexp_build_info INTERFACE "${CMAKE_CURRENT_BINARY_DIR}/generated")
add_library(autoexp::build_info ALIAS autoexp_build_info)

# Library folders, in dependency order (dependencies point one way).
add_subdirectory(recorder)
add_subdirectory(learners)
add_subdirectory(planner)
add_subdirectory(scenario)
add_subdirectory(experimenter)

if(AUTOEXP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(AUTOEXP_BUILD_BENCH)
  add_subdirectory(bench)
endif()
