find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(slasim_tests
  reference_values_test.cpp
  kinematics_invariants_test.cpp
  analytic_cases_test.cpp
  frames_units_test.cpp
  derivatives_test.cpp
  macpherson_test.cpp
  design_reader_test.cpp
  optimize_test.cpp
  optimize_extensions_test.cpp
  targets_reader_test.cpp
  studies_test.cpp
  report_test.cpp
  steer_test.cpp
  roll_test.cpp
  actuation_test.cpp
  wheel_setting_test.cpp
  wheel_axes_metrics_test.cpp
  side_test.cpp
  hostile_input_test.cpp
  geometry_test.cpp
  travel_solver_test.cpp
  constraint_plan_test.cpp
  comparison_test.cpp
  http_request_test.cpp
  json_reader_test.cpp
  number_text_test.cpp
  statistics_test.cpp
  sweep_test.cpp
  analysis_writer_test.cpp
  search_test.cpp
  robust_test.cpp
  pareto_test.cpp
  serve_api_unit_test.cpp
  api_test.cpp
  serve_cache_test.cpp
  plots_history_test.cpp
  loads_test.cpp
  loads_reader_test.cpp
  load_targets_test.cpp
  vehicle_test.cpp
)
find_package(pugixml REQUIRED)  # an XML parser, to check that reports are well-formed
target_link_libraries(slasim_tests PRIVATE slasim_api slasim_io slasim_report slasim_serve pugixml::pugixml GTest::gtest_main)
target_compile_definitions(slasim_tests PRIVATE SLASIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The tests also reach the layers' private headers (src/optimize/robust.hpp as optimize/robust.hpp).
target_include_directories(slasim_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
gtest_discover_tests(slasim_tests DISCOVERY_TIMEOUT 60)

# The command line, end to end: every shipped example analyses; bad input fails cleanly.
set(SLASIM_EXE $<TARGET_FILE:slasim>)
# Each example's `analyze --json` against its golden copy (tests/golden/, written before the
# assembly redesign): every number to 1e-10 relative, every key, string and null.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
foreach(example fsae_baseline fsae_improved fsae_optimized fsae_baseline_iso_mm fsae_pushrod rear_inboard_drive)
  add_test(NAME cli.analyze.${example}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/golden_check.py ${SLASIM_EXE}
                   ${PROJECT_SOURCE_DIR}/examples/${example}.json ${CMAKE_CURRENT_SOURCE_DIR}/golden/${example}.analysis.json)
endforeach()
add_test(NAME cli.bad_input
         COMMAND ${CMAKE_COMMAND} -DSLASIM=${SLASIM_EXE} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli_bad_input -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_bad_input.cmake)
add_test(NAME cli.outputs
         COMMAND ${CMAKE_COMMAND} -DSLASIM=${SLASIM_EXE} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli_outputs -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_outputs.cmake)
add_test(NAME cli.optimize
         COMMAND ${CMAKE_COMMAND} -DSLASIM=${SLASIM_EXE} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli_optimize -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_optimize.cmake)
add_test(NAME cli.studies
         COMMAND ${CMAKE_COMMAND} -DSLASIM=${SLASIM_EXE} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli_studies -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_studies.cmake)
add_test(NAME cli.loads COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli_loads.py ${SLASIM_EXE} ${PROJECT_SOURCE_DIR}
                                 ${CMAKE_CURRENT_BINARY_DIR}/cli_loads)
add_test(NAME cli.vehicle COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli_vehicle.py ${SLASIM_EXE} ${PROJECT_SOURCE_DIR}
                                   ${CMAKE_CURRENT_BINARY_DIR}/cli_vehicle)
add_test(NAME cli.output_paths COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_output_paths.sh ${SLASIM_EXE} ${PROJECT_SOURCE_DIR})

# The layers: no #include runs up one (core < studies < optimize < io < api, report < serve < cli),
# and the check itself finds every bad include of a small tree made for it.
add_test(NAME layers COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check_layers.py ${PROJECT_SOURCE_DIR})
add_test(NAME layers.self_test COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check_layers.py --self-test)

# slasim serve: the HTTP API end to end (python3's standard library), and the page in headless
# Chromium driven by puppeteer-core (npm, from tests/browser/package-lock.json). The browser test
# runs alone: it measures the page's latency.
add_test(NAME serve.api
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/serve_api_test.py ${SLASIM_EXE} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/serve_api)
set_tests_properties(serve.api PROPERTIES TIMEOUT 120)
add_test(NAME browser.npm_install COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser/run.sh install)
set_tests_properties(browser.npm_install PROPERTIES FIXTURES_SETUP browser_deps TIMEOUT 300)
add_test(NAME browser.serve
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser/run.sh test ${SLASIM_EXE} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/browser ${CMAKE_CURRENT_BINARY_DIR}/browser/serve.png)
set_tests_properties(browser.serve PROPERTIES FIXTURES_REQUIRED browser_deps TIMEOUT 120 RUN_SERIAL TRUE)

# The installed package (docs/library.md): `cmake --install` into a fresh prefix under the build
# tree, then a consumer project outside the tree finds slasim, links its libraries, checks the
# baseline's caster and kingpin inclination, and reads the baseline's file through the facade.
add_test(NAME install.consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/install_consumer
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_consumer -DDESIGN=${PROJECT_SOURCE_DIR}/examples/fsae_baseline.json
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer/run.cmake)
set_tests_properties(install.consumer PROPERTIES LABELS install TIMEOUT 120)
