# slasim's Python module (docs/python.md): `_slasim`, a pybind11 extension for the interpreter
# found here (Debian's /usr/bin/python3 by default), built into build/python/slasim beside the
# package's __init__.py and type stubs, so that PYTHONPATH=build/python makes `import slasim` work.
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(FATAL_ERROR "The Python module needs pybind11 (Debian: apt-get install python3-pybind11 python3-numpy; "
                      "scripts/install-deps.sh installs them), or configure with -DSLASIM_PYTHON=OFF")
endif()
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy" RESULT_VARIABLE SLASIM_NUMPY_MISSING OUTPUT_QUIET ERROR_QUIET)
if(SLASIM_NUMPY_MISSING)
  message(FATAL_ERROR "The Python module needs numpy for ${Python3_EXECUTABLE} (Debian: apt-get install python3-numpy), "
                      "or configure with -DSLASIM_PYTHON=OFF")
endif()

set(SLASIM_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/slasim)
pybind11_add_module(slasim_python MODULE src/module.cpp)
set_target_properties(slasim_python PROPERTIES OUTPUT_NAME _slasim LIBRARY_OUTPUT_DIRECTORY ${SLASIM_PYTHON_PACKAGE_DIR})
target_link_libraries(slasim_python PRIVATE slasim_api slasim_io slasim_optimize slasim_studies fmt::fmt)

# The pure-Python part of the package, copied beside the extension (again whenever it changes).
set(SLASIM_PYTHON_FILES __init__.py __init__.pyi py.typed)
foreach(file ${SLASIM_PYTHON_FILES})
  configure_file(slasim/${file} ${SLASIM_PYTHON_PACKAGE_DIR}/${file} COPYONLY)
endforeach()

# `cmake --install build --component python`: the package into the interpreter's site-packages
# (SLASIM_PYTHON_INSTALL_DIR), with the optimizer's Ceres module beside the extension. Not part
# of a plain `cmake --install` (the C++ library's prefix is not the interpreter's).
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
                OUTPUT_VARIABLE SLASIM_PYTHON_SITE OUTPUT_STRIP_TRAILING_WHITESPACE)
set(SLASIM_PYTHON_INSTALL_DIR ${SLASIM_PYTHON_SITE} CACHE PATH "Where `cmake --install build --component python` puts the slasim package")
install(TARGETS slasim_python LIBRARY DESTINATION ${SLASIM_PYTHON_INSTALL_DIR}/slasim COMPONENT python EXCLUDE_FROM_ALL)
install(TARGETS slasim_ceres LIBRARY DESTINATION ${SLASIM_PYTHON_INSTALL_DIR}/slasim COMPONENT python EXCLUDE_FROM_ALL)
list(TRANSFORM SLASIM_PYTHON_FILES PREPEND slasim/ OUTPUT_VARIABLE SLASIM_PYTHON_SOURCES)
install(FILES ${SLASIM_PYTHON_SOURCES} DESTINATION ${SLASIM_PYTHON_INSTALL_DIR}/slasim COMPONENT python EXCLUDE_FROM_ALL)

if(SLASIM_BUILD_TESTS)
  # The pytest suite (Debian's python3-pytest), one ctest test per file so that ctest -j runs
  # them side by side. Each compares the module's numbers with the command line's --json.
  file(GLOB SLASIM_PYTESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(test ${SLASIM_PYTESTS})
    get_filename_component(name ${test} NAME_WE)
    string(REGEX REPLACE "^test_" "" name ${name})
    add_test(NAME python.${name}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test})
    set_tests_properties(python.${name} PROPERTIES TIMEOUT 300 ENVIRONMENT
      "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;SLASIM_EXE=$<TARGET_FILE:slasim>;SLASIM_SOURCE_DIR=${PROJECT_SOURCE_DIR};SLASIM_BUILD_DIR=${PROJECT_BINARY_DIR};SLASIM_PYTHON_INSTALL_DIR=${SLASIM_PYTHON_INSTALL_DIR}")
  endforeach()
endif()
