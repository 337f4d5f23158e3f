# A minimal project outside the tracepick tree that uses the installed package.
cmake_minimum_required(VERSION 3.20)
project(tracepick_consumer LANGUAGES CXX)

find_package(tracepick REQUIRED)

add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE tracepick::tracepick)

# Components: the Bullet plant (brings its own dependency, Bullet in double precision) and the
# hardware plant (libmodbus, Aravis).
find_package(tracepick REQUIRED COMPONENTS synthetic bullet hardware)
add_executable(plant_consumer plant_consumer.cc)
target_link_libraries(plant_consumer PRIVATE tracepick::bullet tracepick::hardware)
