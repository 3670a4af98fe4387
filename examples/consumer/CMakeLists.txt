# A separate project that uses an installed viabot, as a user's would:
#
#   cmake -S examples/consumer -B build-consumer -DCMAKE_PREFIX_PATH=<viabot prefix>
#   cmake --build build-consumer && build-consumer/viabot_consumer
#
# tests/install builds and runs it against a fresh install in every test run.
cmake_minimum_required(VERSION 3.25)
project(viabot_consumer LANGUAGES CXX)

find_package(viabot 0.1 CONFIG REQUIRED)

add_executable(viabot_consumer main.cpp)
target_link_libraries(viabot_consumer PRIVATE viabot::viabot)
