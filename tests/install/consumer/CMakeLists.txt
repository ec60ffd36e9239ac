# A project outside granpipe that uses its installed libraries, as a user would:
#   cmake -S tests/install/consumer -B B -DCMAKE_PREFIX_PATH=<granpipe's install prefix>
cmake_minimum_required(VERSION 3.25)
project(granpipe_consumer LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(granpipe 0.1 REQUIRED)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE granpipe::setup granpipe::observe)
