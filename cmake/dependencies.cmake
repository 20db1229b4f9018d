# Every external library autoexp uses, found once (names from PLATFORM-NOTES.md).
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(mujoco 2.2 REQUIRED)
find_package(ompl REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS filesystem)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(fmt REQUIRED)
find_package(pugixml REQUIRED)
find_package(PNG REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS EGL)
pkg_check_modules(LIBGIT2 REQUIRED IMPORTED_TARGET libgit2)

# OMPL ships no imported target: wrap its variables in one.
add_library(autoexp_ompl INTERFACE)
target_include_directories(autoexp_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
target_link_libraries(autoexp_ompl INTERFACE ${OMPL_LIBRARIES})
add_library(autoexp::ompl ALIAS autoexp_ompl)

# Boost.Process is header-only but needs Boost.Filesystem and threads.
add_library(autoexp_boost_process INTERFACE)
target_link_libraries(autoexp_boost_process INTERFACE Boost::boost Boost::filesystem Threads::Threads)
add_library(autoexp::boost_process ALIAS autoexp_boost_process)

find_package(Catch2 2 REQUIRED)
include(Catch)

# autoexp_add_test(NAME SOURCES... LIBS ... [PROPERTIES key value ...]): one Catch2 binary;
# each of its test cases becomes a CTest test (working directory: the tests folder), with
# the given extra CTest properties (e.g. FIXTURES_REQUIRED slurm).
function(autoexp_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;PROPERTIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE Catch2::Catch2WithMain autoexp::build_info ${ARG_LIBS})
  catch_discover_tests(${name} WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}"
    PROPERTIES ENVIRONMENT "AUTOEXP_BUILD_DIR=${CMAKE_BINARY_DIR}" ${ARG_PROPERTIES})
endfunction()
