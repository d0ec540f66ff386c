# Unit tests of the pure core link its library (MultiMaterialMeshing::Core); with
# MM_ENABLE_SANITIZERS the core and these tests are built with -fsanitize=address,undefined
# (ParaView's own libraries are not instrumented).
function (mm_add_core_test name)
  add_executable(${name} ${name}.cxx)
  target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(${name} PRIVATE MultiMaterialMeshing::Core)
  if (MM_ENABLE_SANITIZERS)
    target_compile_options(${name} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
    target_link_options(${name} PRIVATE -fsanitize=address,undefined)
  endif ()
  add_test(NAME Core.${name} COMMAND ${name} ${ARGN})
endfunction ()
mm_add_core_test(TestDualContouringExhaustive)
mm_add_core_test(TestDualContouringCases)
mm_add_core_test(TestSimplexMesh)
mm_add_core_test(TestSimplexTopology)
mm_add_core_test(TestSimplexDeformation)
mm_add_core_test(TestDualGuard)
mm_add_core_test(TestSurfaceSmoothing)
mm_add_core_test(TestIntersections)
mm_add_core_test(TestInputChecks)
mm_add_core_test(TestLabelTable "${PROJECT_SOURCE_DIR}/Testing/Data")

# Tests of the VTK filters (link the plugin's module).
function (mm_add_vtk_test name)
  add_executable(${name} ${name}.cxx)
  target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}"
    "${PROJECT_SOURCE_DIR}/Filters")
  target_link_libraries(${name} PRIVATE MultiMaterialMeshing::Filters MultiMaterialMeshing::Core
    VTK::CommonDataModel VTK::CommonExecutionModel VTK::CommonSystem VTK::IOImage VTK::IOXML)
  add_test(NAME Filters.${name} COMMAND ${name} ${ARGN})
endfunction ()
mm_add_vtk_test(TestMultiMaterialFilters)
mm_add_vtk_test(TestSimplexFilters)
target_link_libraries(TestSimplexFilters PRIVATE VTK::FiltersCore)
mm_add_vtk_test(TestImageEdgeMap)
mm_add_vtk_test(TestSimplexDeformationFilter "${PROJECT_SOURCE_DIR}/Testing/Data")
mm_add_vtk_test(TestRealData "${MM_SHARED_DATA_DIR}")
target_link_libraries(TestRealData PRIVATE VTK::IOPLY VTK::FiltersCore)
set_tests_properties(Filters.TestRealData PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
mm_add_vtk_test(TestResolutionRealData "${MM_SHARED_DATA_DIR}")
set_tests_properties(Filters.TestResolutionRealData PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 1200)
mm_add_vtk_test(TestDeformationRealData "${MM_SHARED_DATA_DIR}")
target_link_libraries(TestDeformationRealData PRIVATE VTK::FiltersCore)
mm_add_vtk_test(TestDeformationKnownTruth "${MM_SHARED_DATA_DIR}")
target_link_libraries(TestDeformationKnownTruth PRIVATE VTK::FiltersCore VTK::ImagingGeneral)
# TetGen (Debian tetgen) is the volume mesher users run on the exported surfaces.
find_program(MM_TETGEN_EXECUTABLE tetgen)
if (MM_TETGEN_EXECUTABLE)
  mm_add_vtk_test(TestTetGen "${PROJECT_SOURCE_DIR}/Testing/Data" "${MM_TETGEN_EXECUTABLE}"
    "${CMAKE_CURRENT_BINARY_DIR}/tetgen-work" "${MM_SHARED_DATA_DIR}")
  set_tests_properties(Filters.TestTetGen PROPERTIES TIMEOUT 1200)
endif ()
# The tetrahedral mesh filter (with TetGen's library), beside the tetgen program when found.
if (TARGET MultiMaterialMeshing::Tet)
  mm_add_vtk_test(TestTetrahedralMesh "${PROJECT_SOURCE_DIR}/Testing/Data"
    "${CMAKE_CURRENT_BINARY_DIR}/tetrahedral-work" "${MM_SHARED_DATA_DIR}" "${MM_TETGEN_EXECUTABLE}")
  target_link_libraries(TestTetrahedralMesh PRIVATE MultiMaterialMeshing::Tet)
  set_tests_properties(Filters.TestTetrahedralMesh PROPERTIES TIMEOUT 1800)
endif ()
# CGAL (Debian libcgal-dev, header-only) is a test-only oracle of crossing triangles.
find_package(CGAL QUIET)
if (CGAL_FOUND)
  mm_add_vtk_test(TestDeformationIntersections "${PROJECT_SOURCE_DIR}/Testing/Data")
  target_link_libraries(TestDeformationIntersections PRIVATE CGAL::CGAL)
  set_tests_properties(Filters.TestDeformationIntersections PROPERTIES TIMEOUT 600)
  mm_add_vtk_test(TestSmoothingIntersections "${PROJECT_SOURCE_DIR}/Testing/Data"
    "${MM_SHARED_DATA_DIR}")
  target_link_libraries(TestSmoothingIntersections PRIVATE CGAL::CGAL)
  set_tests_properties(Filters.TestSmoothingIntersections PROPERTIES TIMEOUT 1200)
  mm_add_vtk_test(TestSmoothingQuality "${PROJECT_SOURCE_DIR}/Testing/Data"
    "${MM_SHARED_DATA_DIR}")
  target_link_libraries(TestSmoothingQuality PRIVATE CGAL::CGAL VTK::FiltersCore)
  set_tests_properties(Filters.TestSmoothingQuality PROPERTIES TIMEOUT 1200)
  mm_add_vtk_test(TestIntersectionCheck "${PROJECT_SOURCE_DIR}/Testing/Data"
    "${MM_SHARED_DATA_DIR}")
  target_link_libraries(TestIntersectionCheck PRIVATE CGAL::CGAL)
  set_tests_properties(Filters.TestIntersectionCheck PROPERTIES TIMEOUT 900)
  target_link_libraries(TestDeformationRealData PRIVATE CGAL::CGAL)
  target_compile_definitions(TestDeformationRealData PRIVATE MM_HAVE_CGAL)
  target_link_libraries(TestDeformationKnownTruth PRIVATE CGAL::CGAL)
  target_compile_definitions(TestDeformationKnownTruth PRIVATE MM_HAVE_CGAL)
  target_link_libraries(TestResolutionRealData PRIVATE CGAL::CGAL)
  target_compile_definitions(TestResolutionRealData PRIVATE MM_HAVE_CGAL)
endif ()
set_tests_properties(Filters.TestDeformationRealData PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 2400)
set_tests_properties(Filters.TestDeformationKnownTruth PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 2400)
mm_add_vtk_test(TestNIfTIWorldReader "${PROJECT_SOURCE_DIR}/Testing/Data" "${MM_SHARED_DATA_DIR}")
mm_add_vtk_test(TestProgressAbort "${PROJECT_SOURCE_DIR}/Testing/Data")
mm_add_vtk_test(TestSurfaceSmoothingFilter "${PROJECT_SOURCE_DIR}/Testing/Data")
target_link_libraries(TestSurfaceSmoothingFilter PRIVATE VTK::FiltersCore VTK::FiltersGeneral)

# The Qt label picker on a builtin ParaView session (no render view, so Qt's offscreen platform
# is enough).
if (TARGET ParaView::pqApplicationComponents AND TARGET MultiMaterialMeshing)
  add_executable(TestLabelPicker TestLabelPicker.cxx
    "${PROJECT_SOURCE_DIR}/Plugin/pqLabelPickerWidget.cxx"
    "${PROJECT_SOURCE_DIR}/Plugin/pqLabelPickerWidget.h")
  set_target_properties(TestLabelPicker PROPERTIES AUTOMOC ON)
  target_include_directories(TestLabelPicker PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}"
    "${PROJECT_SOURCE_DIR}/Plugin")
  target_link_libraries(TestLabelPicker PRIVATE ParaView::pqApplicationComponents
    ParaView::pqComponents ParaView::pqCore ParaView::RemotingServerManager
    MultiMaterialMeshing::Core)
  add_test(NAME GUI.TestLabelPicker
    COMMAND TestLabelPicker "$<TARGET_FILE:MultiMaterialMeshing>" "${PROJECT_SOURCE_DIR}/Testing/Data")
  set_tests_properties(GUI.TestLabelPicker PROPERTIES TIMEOUT 120
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
  # The same at 200 % scaling (the panel's default width in logical pixels is the same).
  add_test(NAME GUI.TestLabelPicker200
    COMMAND TestLabelPicker "$<TARGET_FILE:MultiMaterialMeshing>" "${PROJECT_SOURCE_DIR}/Testing/Data")
  set_tests_properties(GUI.TestLabelPicker200 PROPERTIES TIMEOUT 120
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;QT_SCALE_FACTOR=2")
endif ()
