# libFuzzer targets, one per input reader (issue 11) and one for slasim serve's HTTP (issue 19). Built only with -DSLASIM_BUILD_FUZZERS=ON,
# with clang, and the whole project compiled with the sanitizers: scripts/fuzz.sh configures it
# so (CMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined ..."); the targets add
# libFuzzer's main at link time.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SLASIM_BUILD_FUZZERS needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++, see scripts/fuzz.sh")
endif()
if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize=")
  message(WARNING "SLASIM_BUILD_FUZZERS without sanitizers in CMAKE_CXX_FLAGS: only libFuzzer's own checks apply (see scripts/fuzz.sh)")
endif()

set(SLASIM_FUZZERS fuzz_design_reader fuzz_targets_reader fuzz_study_inputs)
foreach(fuzzer ${SLASIM_FUZZERS})
  add_executable(${fuzzer} ${fuzzer}.cpp)
  target_link_libraries(${fuzzer} PRIVATE slasim_io fmt::fmt)
  target_link_options(${fuzzer} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${fuzzer} PRIVATE SLASIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
# slasim serve: the HTTP parser and the API's handlers, over a connection's bytes.
add_executable(fuzz_serve_http fuzz_serve_http.cpp)
target_link_libraries(fuzz_serve_http PRIVATE slasim_serve fmt::fmt)
target_link_options(fuzz_serve_http PRIVATE -fsanitize=fuzzer)
target_compile_definitions(fuzz_serve_http PRIVATE SLASIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_custom_target(fuzzers DEPENDS ${SLASIM_FUZZERS} fuzz_serve_http)
