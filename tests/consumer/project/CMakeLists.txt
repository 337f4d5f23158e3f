# A minimal project outside the tracepick tree that uses the installed package.
cmake_minimum_required(VERSION 3.20)
project(tracepick_consumer LANGUAGES CXX)

find_package(tracepick REQUIRED)

add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE tracepick::tracepick)
