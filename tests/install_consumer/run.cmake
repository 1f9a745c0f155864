# ctest install.consumer: installs the build tree into a fresh prefix, then configures, builds
# and runs the consumer project (this directory) against it, as another project would.
#   cmake -DBUILD_DIR=<slasim build> -DSOURCE_DIR=<this directory> -DWORK_DIR=<scratch>
#         -DDESIGN=<examples/fsae_baseline.json> -P run.cmake
foreach(var BUILD_DIR SOURCE_DIR WORK_DIR DESIGN)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run.cmake: ${var} is not set")
  endif()
endforeach()

file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
set(consumer_build ${WORK_DIR}/build)

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}")
  endif()
  message(STATUS "${what}: ok")
  set(run_output "${out}" PARENT_SCOPE)
endfunction()

run("install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
# A header of each layer's include root, merged into include/slasim/.
foreach(f bin/slasim include/slasim/analysis.hpp include/slasim/api.hpp include/slasim/io/input_error.hpp
          include/slasim/io/design_reader.hpp include/slasim/report/html_report.hpp include/slasim/serve/server.hpp)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()
# Private headers stay in the source tree.
file(GLOB_RECURSE private ${prefix}/include/*api_error.hpp ${prefix}/include/*search.hpp ${prefix}/include/*commands.hpp)
if(private)
  message(FATAL_ERROR "private headers installed: ${private}")
endif()
file(GLOB_RECURSE config ${prefix}/*/slasimConfig.cmake ${prefix}/*/slasimConfigVersion.cmake)
list(LENGTH config n)
if(NOT n EQUAL 2)
  message(FATAL_ERROR "slasimConfig.cmake and slasimConfigVersion.cmake not installed (found: ${config})")
endif()
run("installed slasim --version" ${prefix}/bin/slasim --version)

# Only the installed prefix: the consumer must not see slasim's sources or build tree.
run("configure consumer" ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${consumer_build} -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
run("build consumer" ${CMAKE_COMMAND} --build ${consumer_build})
run("run consumer" ${consumer_build}/consumer ${DESIGN})
message(STATUS "${run_output}")
# The baseline's caster, read from its file through the installed facade.
if(NOT run_output MATCHES "design file: caster 5\\.336 deg")
  message(FATAL_ERROR "the consumer did not print the design file's caster 5.336 deg")
endif()
