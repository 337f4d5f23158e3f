# Example diagrams built on the framework (not installed).
add_subdirectory(servo)
