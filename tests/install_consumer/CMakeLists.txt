# A project outside slasim's tree: finds the installed package and calls the core, the studies
# and the facade (a design file read through io) as any user would. Built and run by run.cmake
# (ctest: install.consumer), which passes it the design file.
cmake_minimum_required(VERSION 3.25)
project(slasim_install_consumer LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(slasim 0.1 REQUIRED)
# slasim::optimize is only linked, so that its exported dependencies (NLopt) are checked too;
# slasim::serve for one call, so that it and its own (report, Threads) link from the package.
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE slasim::core slasim::studies slasim::optimize slasim::api slasim::serve)
