find_package(benchmark REQUIRED)

add_executable(framework_benchmarks framework_benchmarks.cc)
target_link_libraries(framework_benchmarks PRIVATE tracepick benchmark::benchmark)
