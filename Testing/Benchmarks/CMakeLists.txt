# Benchmarks are built but not run by ctest; see BENCHMARKS.md for how to run them.
add_executable(BenchmarkContouring BenchmarkContouring.cxx)
target_include_directories(BenchmarkContouring PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Cxx")
target_link_libraries(BenchmarkContouring PRIVATE MultiMaterialMeshing::Filters VTK::CommonCore
  VTK::CommonDataModel VTK::FiltersGeneral VTK::IOImage)
