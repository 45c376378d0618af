# A project outside Singletrack that uses an installed Singletrack: find_package and link
# Singletrack::sim. Built by tests/install/install_test.cmake against a moved install prefix.
cmake_minimum_required(VERSION 3.25)
project(SingletrackConsumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(Singletrack 0.1 REQUIRED)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE Singletrack::sim)
# every_public_header.hpp (written by the test) includes each installed header: the public API
# compiles on its own, without Bullet's include folder.
target_include_directories(consumer PRIVATE ${CMAKE_BINARY_DIR})
target_compile_definitions(consumer PRIVATE
  SINGLETRACK_INSTALLED_CONTENT="${Singletrack_CONTENT_DIR}")
