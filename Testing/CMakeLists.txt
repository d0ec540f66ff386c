add_subdirectory(Cxx)
add_subdirectory(Benchmarks)
add_subdirectory(Python)
