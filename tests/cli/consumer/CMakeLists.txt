# A project outside htloops that uses an installed copy (tests/consumer.sh builds it).
cmake_minimum_required(VERSION 3.20)
project(htloops_consumer LANGUAGES CXX)
find_package(htloops 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE htloops::htloops)
