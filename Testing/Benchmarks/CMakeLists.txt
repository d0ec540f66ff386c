# Benchmarks are built but not run by ctest; see BENCHMARKS.md for how to run them.
add_executable(BenchmarkContouring BenchmarkContouring.cxx)
target_include_directories(BenchmarkContouring PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Cxx")
target_compile_definitions(BenchmarkContouring PRIVATE "MM_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
target_link_libraries(BenchmarkContouring PRIVATE MultiMaterialMeshing::Filters MultiMaterialMeshing::Core
  VTK::CommonDataModel VTK::FiltersGeneral VTK::IOImage VTK::IOXML)

# Surface smoothing against VTK's windowed sinc (Slicer's settings).
add_executable(BenchmarkSmoothing BenchmarkSmoothing.cxx)
target_include_directories(BenchmarkSmoothing PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Cxx"
  "${PROJECT_SOURCE_DIR}/Filters")
target_link_libraries(BenchmarkSmoothing PRIVATE MultiMaterialMeshing::Filters MultiMaterialMeshing::Core
  VTK::CommonDataModel VTK::FiltersCore VTK::IOImage VTK::IOXML)

# Simplex conversion against ITK (optional: Debian's libinsighttoolkit5-dev).
find_package(ITK QUIET COMPONENTS ITKCommon ITKMesh)
if (ITK_FOUND)
  add_executable(BenchmarkSimplex BenchmarkSimplex.cxx)
  target_include_directories(BenchmarkSimplex PRIVATE
    "${PROJECT_SOURCE_DIR}/Filters" ${ITK_INCLUDE_DIRS})
  target_link_libraries(BenchmarkSimplex PRIVATE MultiMaterialMeshing::Filters MultiMaterialMeshing::Core
    VTK::CommonDataModel VTK::IOXML ${ITK_LIBRARIES})
else ()
  message(STATUS "ITK not found: BenchmarkSimplex is not built (apt-get install libinsighttoolkit5-dev)")
endif ()

# Deformation against ITK's DeformableSimplexMesh3DFilter (optional, as above).
find_package(ITK QUIET COMPONENTS ITKCommon ITKMesh ITKDeformableMesh ITKAnisotropicSmoothing
  ITKImageGradient ITKImageIntensity)
if (ITK_FOUND)
  add_executable(BenchmarkDeformation BenchmarkDeformation.cxx)
  target_include_directories(BenchmarkDeformation PRIVATE
    "${PROJECT_SOURCE_DIR}/Filters" "${PROJECT_SOURCE_DIR}/Testing/Cxx" ${ITK_INCLUDE_DIRS})
  target_link_libraries(BenchmarkDeformation PRIVATE MultiMaterialMeshing::Filters MultiMaterialMeshing::Core
    VTK::CommonDataModel VTK::CommonSystem VTK::IOImage VTK::ImagingGeneral ${ITK_LIBRARIES})
else ()
  message(STATUS "ITK not found: BenchmarkDeformation is not built")
endif ()
