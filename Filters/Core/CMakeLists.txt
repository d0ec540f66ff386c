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

# The tetrahedral mesher (mmTetrahedralMesh): TetGen 1.5's library, compiled from its published
# source (Testing/fetch-tetgen.sh puts it in the build tree). TetGen is AGPL v3: a plugin built
# with it is covered by the AGPL (README.md, "Licences"). Without the source the plugin is
# built without the Multi-Material Tetrahedral Mesh filter.
set(MM_TETGEN_SOURCE_DIR "${CMAKE_BINARY_DIR}/_deps/tetgen" CACHE PATH
  "Folder with TetGen 1.5's tetgen.cxx, tetgen.h and predicates.cxx")
if (EXISTS "${MM_TETGEN_SOURCE_DIR}/tetgen.cxx" AND EXISTS "${MM_TETGEN_SOURCE_DIR}/predicates.cxx")
  add_library(mmTetGen STATIC
    "${MM_TETGEN_SOURCE_DIR}/tetgen.cxx" "${MM_TETGEN_SOURCE_DIR}/predicates.cxx"
    mmTetGenRandom.cxx)
  # TetGen's rand()/srand() shuffles as a sequence per thread (mmTetGenRandom.cxx), so that labels
  # meshed at once do not share one.
  set_source_files_properties("${MM_TETGEN_SOURCE_DIR}/tetgen.cxx" PROPERTIES
    COMPILE_OPTIONS "-include;${CMAKE_CURRENT_SOURCE_DIR}/mmTetGenRandom.h")
  target_compile_definitions(mmTetGen PUBLIC TETLIBRARY)
  target_include_directories(mmTetGen SYSTEM PUBLIC "${MM_TETGEN_SOURCE_DIR}")
  set_target_properties(mmTetGen PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_options(mmTetGen PRIVATE -w)
  # As TetGen's own makefile: the exact predicates unoptimised.
  set_source_files_properties("${MM_TETGEN_SOURCE_DIR}/predicates.cxx" PROPERTIES COMPILE_OPTIONS -O0)
  add_library(MultiMaterialMeshingTet STATIC mmTetrahedralMesh.cxx)
  add_library(MultiMaterialMeshing::Tet ALIAS MultiMaterialMeshingTet)
  set_target_properties(MultiMaterialMeshingTet PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_link_libraries(MultiMaterialMeshingTet PUBLIC MultiMaterialMeshingCore PRIVATE mmTetGen)
  message(STATUS "TetGen source: ${MM_TETGEN_SOURCE_DIR} (Multi-Material Tetrahedral Mesh built)")
else ()
  message(STATUS "TetGen source not found in MM_TETGEN_SOURCE_DIR (${MM_TETGEN_SOURCE_DIR}): "
    "the Multi-Material Tetrahedral Mesh filter is not built. Testing/fetch-tetgen.sh fetches it.")
endif ()
