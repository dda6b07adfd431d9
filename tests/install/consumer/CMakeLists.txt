cmake_minimum_required(VERSION 3.25)
project(lesplan_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(lesplan REQUIRED)
find_package(GTest REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE lesplan::lesplan)
# The project's own sampler, registered under its own name, through lesplan's sampler
# conformance suite.
add_executable(consumer_conformance conformance_main.cpp consumer_sampler.cpp)
target_link_libraries(consumer_conformance PRIVATE lesplan::testing GTest::gtest_main)
