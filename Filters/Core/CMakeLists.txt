# The pure C++ core: the algorithms, with no VTK pipeline code. It links only VTK::CommonCore
# (for vtkSMPTools), so the build refuses any other VTK class here. The VTK module
# (Filters/), the unit tests and the benchmarks all link this one library.
set(sources
  mmCubeTables.cxx
  mmDualGuard.cxx
  mmIntersections.cxx
  mmLabelTable.cxx
  mmMeshCheck.cxx
  mmNiftiHeader.cxx
  mmRegionPoints.cxx
  mmResolutionControl.cxx
  mmSimplexAnalysis.cxx
  mmSimplexBuild.cxx
  mmSimplexConvert.cxx
  mmSimplexDeformation.cxx
  mmSimplexEditor.cxx
  mmSimplexEditorGuard.cxx
  mmSimplexOperators.cxx
  mmSimplexValidate.cxx
  mmSurfaceSmoothing.cxx
  mmTriangleGuard.cxx)
add_library(MultiMaterialMeshingCore STATIC ${sources})
add_library(MultiMaterialMeshing::Core ALIAS MultiMaterialMeshingCore)
# Linked into the module's shared library.
set_target_properties(MultiMaterialMeshingCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(MultiMaterialMeshingCore PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(MultiMaterialMeshingCore PUBLIC VTK::CommonCore)
if (MM_ENABLE_SANITIZERS)
  # A sanitizer build is for the core's unit tests (.ci/run builds only those): every target
  # that links the core is instrumented with it.
  target_compile_options(MultiMaterialMeshingCore PUBLIC
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(MultiMaterialMeshingCore PUBLIC -fsanitize=address,undefined)
endif ()
