cmake_minimum_required(VERSION 3.25)
project(slasim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(SLASIM_BUILD_TESTS "Build the tests" ON)
option(SLASIM_BUILD_BENCH "Build the benchmark executable" ON)
option(SLASIM_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (clang and sanitizers: scripts/fuzz.sh)" OFF)
option(SLASIM_PYTHON "Build the Python module (python/: import slasim; python3-pybind11, python3-numpy)" ON)
if(SLASIM_PYTHON)
  # The module is a shared object that links the static libraries below, so they are compiled as
  # position-independent code; without semantic interposition, so that calls within a library
  # are still inlined as in an executable (docs/python.md, how it is built).
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  add_compile_options(-fno-semantic-interposition)
  # Debian's interpreter, which has python3-numpy, rather than whatever python3 comes first on
  # PATH (a pyenv shim, say); every find_package(Python3) of the build then agrees on it.
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter the module is built for")
  endif()
endif()

find_package(Ceres REQUIRED)
find_package(NLopt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
include(GNUInstallDirs)

# No errno from the math functions: lets sqrt inline and atan2 skip its wrapper; slasim never reads errno.
# No straight-line vectorisation: it pairs up the coordinates of 3-vectors that were just written one
# by one, and each such 16-byte load then waits for the stores to retire instead of being forwarded
# from them (the sprung heave sweep ran 7 % slower with it; see the README's Speed section).
add_compile_options(-Wall -Wextra -fno-math-errno -fno-tree-slp-vectorize)

# The core: templated kinematics and metrics, no I/O.
add_library(slasim_core
  src/core/names.cpp
  src/core/design_check.cpp
  src/core/plausibility.cpp
  src/core/travel_solver.cpp
  src/core/sweep.cpp
  src/core/statistics.cpp
  src/core/analysis.cpp
  src/core/targets.cpp
  src/core/objective.cpp
  src/core/comparison.cpp
  src/core/loads.cpp
  src/core/body_motion.cpp
  src/core/vehicle_analysis.cpp
  src/core/vehicle_plausibility.cpp
  src/core/vehicle_problem.cpp
)
add_library(slasim::core ALIAS slasim_core)
target_include_directories(slasim_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(slasim_core PROPERTIES EXPORT_NAME core)
# Only ceres' header-only Jet is used by the core: Ceres' include path and Eigen, not its library
# (whose dependencies, loaded with the program, were most of `slasim analyze`'s time).
target_include_directories(slasim_core SYSTEM PUBLIC $<TARGET_PROPERTY:Ceres::ceres,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(slasim_core PUBLIC Eigen3::Eigen PRIVATE fmt::fmt)

# The optimizer: NLopt global and local stages, Ceres refinement, on the core's evaluator.
# Ceres' solver is in a module of its own, loaded when a refine stage first runs
# (src/optimize/ceres_module.hpp): beside the program, at its place in this build, or installed
# in LIBDIR/slasim.
add_library(slasim_ceres MODULE src/optimize/ceres_module.cpp)
set_target_properties(slasim_ceres PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_libraries(slasim_ceres PRIVATE Ceres::ceres)
add_library(slasim_optimize
  src/optimize/constraint_plan.cpp
  src/optimize/search.cpp
  src/optimize/measure.cpp
  src/optimize/robust.cpp
  src/optimize/pareto.cpp
  src/optimize/optimize.cpp
  src/optimize/vehicle_optimize.cpp
)
add_library(slasim::optimize ALIAS slasim_optimize)
# Its public header is slasim/optimize.hpp; its private ones sit beside its sources.
set_target_properties(slasim_optimize PROPERTIES EXPORT_NAME optimize)
target_link_libraries(slasim_optimize PUBLIC slasim_core PRIVATE slasim_studies NLopt::nlopt fmt::fmt ${CMAKE_DL_LIBS})
target_compile_definitions(slasim_optimize PRIVATE
  SLASIM_CERES_MODULE_NAME="$<TARGET_FILE_NAME:slasim_ceres>"
  SLASIM_CERES_MODULE_BUILD_PATH="$<TARGET_FILE:slasim_ceres>"
  SLASIM_CERES_MODULE_INSTALL_RELATIVE="${CMAKE_INSTALL_LIBDIR}/slasim"
  SLASIM_CERES_MODULE_INSTALL_DIR="${CMAKE_INSTALL_FULL_LIBDIR}/slasim")
add_dependencies(slasim_optimize slasim_ceres)  # whatever links the optimizer has its module built

# Studies: exact sensitivities, Monte Carlo tolerance, one-at-a-time scans.
find_package(Threads REQUIRED)
add_library(slasim_studies
  src/studies/study_problem.cpp
  src/studies/sensitivity.cpp
  src/studies/tolerance.cpp
  src/studies/scan.cpp
  src/studies/vehicle_sensitivity.cpp
)
add_library(slasim::studies ALIAS slasim_studies)
set_target_properties(slasim_studies PROPERTIES EXPORT_NAME studies)
target_link_libraries(slasim_studies PUBLIC slasim_core PRIVATE Threads::Threads fmt::fmt)

# I/O: design files, result files (JSON, CSV). Depends on the core, never the reverse.
add_library(slasim_io
  src/io/input_error.cpp
  src/io/design_reader.cpp
  src/io/analysis_writer.cpp
  src/io/output_file.cpp
  src/io/json_reader.cpp
  src/io/targets_reader.cpp
  src/io/optimize_writer.cpp
  src/io/study_inputs.cpp
  src/io/study_writer.cpp
  src/io/comparison_writer.cpp
  src/io/motion_limits.cpp
  src/io/number_text.cpp
  src/io/loads_reader.cpp
  src/io/loads_writer.cpp
  src/io/vehicle_reader.cpp
  src/io/vehicle_writer.cpp
)
add_library(slasim::io ALIAS slasim_io)
set_target_properties(slasim_io PROPERTIES EXPORT_NAME io)
# Its public headers are slasim/io/*.hpp, under its own include root.
target_include_directories(slasim_io PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src/io/include>
                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(slasim_io PUBLIC slasim_core slasim_optimize slasim_studies nlohmann_json::nlohmann_json fmt::fmt)

# The facade (slasim/api.hpp): a design in by path, by JSON text or as a Design, with its
# plausibility warnings; the analysis and its JSON out; errors as slasim::InputError. What the
# command line, the server and a Python module call; it only calls io and the core.
add_library(slasim_api src/api/api.cpp)
add_library(slasim::api ALIAS slasim_api)
target_include_directories(slasim_api PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src/api/include>
                                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(slasim_api PROPERTIES EXPORT_NAME api)
target_link_libraries(slasim_api PUBLIC slasim_core slasim_io)  # slasim/api.hpp names slasim::InputError

# Reports: SVG plots and self-contained HTML. Uses the core and the results of the others.
add_library(slasim_report
  src/report/svg_plot.cpp
  src/report/design_plots.cpp
  src/report/html_report.cpp
)
add_library(slasim::report ALIAS slasim_report)
set_target_properties(slasim_report PROPERTIES EXPORT_NAME report)
# Its public headers are slasim/report/*.hpp, under its own include root.
target_include_directories(slasim_report PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src/report/include>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(slasim_report PUBLIC slasim_io PRIVATE fmt::fmt)

add_executable(slasim
  src/cli/main.cpp
  src/cli/analyze_command.cpp
  src/cli/optimize_command.cpp
  src/cli/sensitivity_command.cpp
  src/cli/tolerance_command.cpp
  src/cli/scan_command.cpp
  src/cli/compare_command.cpp
  src/cli/loads_command.cpp
  src/cli/progress.cpp
  src/cli/validators.cpp
  src/cli/design_loading.cpp
  src/cli/summary_printer.cpp
  src/cli/vehicle_analyze.cpp
  src/cli/vehicle_optimize.cpp
)
target_link_libraries(slasim PRIVATE slasim_api slasim_io slasim_report CLI11::CLI11 fmt::fmt)
# The command line's files are compiled in two batches (one per core) rather than one by one:
# CLI/CLI.hpp (CLI11 2.1, header-only) defines its validators in every file that includes it,
# some 8 s of compiling per file before the file's own code (scripts/tu-times.sh). The files keep
# their helpers in anonymous namespaces, so a batch needs their names distinct.
set_target_properties(slasim PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE BATCH UNITY_BUILD_BATCH_SIZE 6)

# slasim serve: a local web page over the same core (docs/serve-api.md), as a library that the
# executable and the HTTP fuzzer link. Its HTTP/1.1 server is our own (src/serve/http_server.cpp,
# POSIX sockets and poll): every limit of a request is checked while it is read. The page's files
# (web/) and the seed design are turned into a generated source at build time, so that the
# executable needs nothing beside it.
file(GLOB SLASIM_WEB_FILES CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/web/*)
set(SLASIM_EMBEDDED ${SLASIM_WEB_FILES} examples/fsae_baseline.json)
list(JOIN SLASIM_EMBEDDED "|" SLASIM_EMBEDDED_LIST)
list(TRANSFORM SLASIM_EMBEDDED PREPEND ${PROJECT_SOURCE_DIR}/ OUTPUT_VARIABLE SLASIM_EMBEDDED_PATHS)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/serve_embedded_files.cpp
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/serve_embedded_files.cpp -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DFILES=${SLASIM_EMBEDDED_LIST} -P ${PROJECT_SOURCE_DIR}/src/serve/embed_files.cmake
  DEPENDS ${SLASIM_EMBEDDED_PATHS} ${PROJECT_SOURCE_DIR}/src/serve/embed_files.cmake
  COMMENT "Embedding the serve page (web/) and the seed design"
  VERBATIM)
add_library(slasim_serve
  src/serve/analysis_cache.cpp
  src/serve/api.cpp
  src/serve/api_error.cpp
  src/serve/assets.cpp
  src/serve/http_request.cpp
  src/serve/http_server.cpp
  src/serve/optimize_jobs.cpp
  src/serve/plots_history.cpp
  src/serve/request_checks.cpp
  src/serve/server.cpp
  src/serve/stop_signal.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/serve_embedded_files.cpp
)
add_library(slasim::serve ALIAS slasim_serve)
set_target_properties(slasim_serve PROPERTIES EXPORT_NAME serve)
# Its public headers are slasim/serve/*.hpp, under its own include root; its private ones sit
# beside its sources (src/serve, also the include path of the generated source).
target_include_directories(slasim_serve PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src/serve/include>
                                               $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
                                        PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/serve)
target_link_libraries(slasim_serve PUBLIC slasim_io slasim_report PRIVATE slasim_api Threads::Threads fmt::fmt)
target_sources(slasim PRIVATE src/cli/serve_command.cpp)
target_link_libraries(slasim PRIVATE slasim_serve)

# Installation: `cmake --install build --prefix <dir>` installs the executable, the public
# headers and the CMake package slasim (docs/library.md), which exports every library:
# slasim::core, studies, optimize, io, api (the facade), report and serve. Each layer's include
# root (include/, src/LAYER/include/) is installed into the one include/, so that slasim/io/*.hpp,
# slasim/api.hpp, ... are included by the same names as in the tree. Private headers (beside the
# sources) are not installed.
include(CMakePackageConfigHelpers)
set(SLASIM_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/slasim)
install(TARGETS slasim_core slasim_studies slasim_optimize slasim_io slasim_api slasim_report slasim_serve
        EXPORT slasimTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS slasim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS slasim_ceres LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/slasim)
install(DIRECTORY include/slasim src/io/include/slasim src/api/include/slasim src/report/include/slasim
                  src/serve/include/slasim
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
install(EXPORT slasimTargets NAMESPACE slasim:: DESTINATION ${SLASIM_INSTALL_CMAKEDIR})
configure_package_config_file(cmake/slasimConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/slasimConfig.cmake
                              INSTALL_DESTINATION ${SLASIM_INSTALL_CMAKEDIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/slasimConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/slasimConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/slasimConfigVersion.cmake
        DESTINATION ${SLASIM_INSTALL_CMAKEDIR})

if(SLASIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# The Python module, built into build/python/slasim (PYTHONPATH=build/python; docs/python.md).
if(SLASIM_PYTHON)
  add_subdirectory(python)
endif()

if(SLASIM_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(slasim_bench bench/bench_main.cpp)
  target_link_libraries(slasim_bench PRIVATE slasim_io slasim_report benchmark::benchmark)
  target_compile_definitions(slasim_bench PRIVATE SLASIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

if(SLASIM_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
