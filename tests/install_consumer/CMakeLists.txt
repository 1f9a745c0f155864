# A project outside slasim's tree: finds the installed package and calls the core (and the
# studies) as any user would. Built and run by run.cmake (ctest: install.consumer).
cmake_minimum_required(VERSION 3.25)
project(slasim_install_consumer LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(slasim 0.1 REQUIRED)
# slasim::optimize is only linked, so that its exported dependencies (NLopt) are checked too.
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE slasim::core slasim::studies slasim::optimize)
