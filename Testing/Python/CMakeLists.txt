# pvpython / pvbatch / MPI / GUI tests. The plugin path is passed on the command line.
set(plugin_file "$<TARGET_FILE:MultiMaterialMeshing>")
set(data_dir "${PROJECT_SOURCE_DIR}/Testing/Data")
set(here "${CMAKE_CURRENT_SOURCE_DIR}")
set(xvfb_display 87)
set(xvfb_pid "${CMAKE_CURRENT_BINARY_DIR}/xvfb.pid")

find_program(MM_XVFB Xvfb)
find_program(MM_MPIEXEC NAMES mpiexec mpirun)
find_program(MM_PARAVIEW paraview)

add_test(NAME Python.TestPvpython
  COMMAND ParaView::pvpython --force-offscreen-rendering "${here}/TestPvpython.py" "${plugin_file}" "${data_dir}")
set_tests_properties(Python.TestPvpython PROPERTIES TIMEOUT 300)
add_test(NAME Python.TestSimplexPvpython
  COMMAND ParaView::pvpython --force-offscreen-rendering "${here}/TestSimplexPvpython.py" "${plugin_file}" "${data_dir}")
set_tests_properties(Python.TestSimplexPvpython PROPERTIES TIMEOUT 300)

# Bad and edge-case input through every proxy, each case in its own process (a crash or hang
# fails that case only); 3 cases under mpirun -np 2 pvbatch.
set(bad_input_mpi)
if (MM_MPIEXEC)
  set(bad_input_mpi --mpiexec "${MM_MPIEXEC}" --pvbatch "$<TARGET_FILE:ParaView::pvbatch>")
endif ()
add_test(NAME Filters.TestBadInput
  COMMAND ParaView::pvpython "${here}/TestBadInput.py" "${plugin_file}" "${data_dir}" --jobs 2
          --pvpython "$<TARGET_FILE:ParaView::pvpython>" ${bad_input_mpi})
set_tests_properties(Filters.TestBadInput PROPERTIES TIMEOUT 900 RESOURCE_LOCK mpi)
if (TARGET MultiMaterialMeshing::Tet)
  set_tests_properties(Filters.TestBadInput PROPERTIES ENVIRONMENT MM_HAVE_TETRAHEDRA=1)
endif ()

# Every output through the common VTK/ParaView filters and writers, serially and at 2 ranks.
add_test(NAME Python.TestDownstream
  COMMAND ParaView::pvpython "${here}/TestDownstream.py" "${plugin_file}" "${data_dir}"
          "${CMAKE_BINARY_DIR}/downstream-work")
set_tests_properties(Python.TestDownstream PROPERTIES TIMEOUT 300
  PASS_REGULAR_EXPRESSION "DOWNSTREAM PASS" FAIL_REGULAR_EXPRESSION "DOWNSTREAM FAIL;ERR\\|;Traceback")
if (MM_MPIEXEC)
  add_test(NAME MPI.TestDownstream.np2
    COMMAND "${MM_MPIEXEC}" --allow-run-as-root -np 2 $<TARGET_FILE:ParaView::pvbatch>
            "${here}/TestDownstream.py" "${plugin_file}" "${data_dir}" "${CMAKE_BINARY_DIR}/downstream-work")
  set_tests_properties(MPI.TestDownstream.np2 PROPERTIES TIMEOUT 300 RESOURCE_LOCK mpi
    PASS_REGULAR_EXPRESSION "DOWNSTREAM PASS" FAIL_REGULAR_EXPRESSION "DOWNSTREAM FAIL;ERR\\|;Traceback")
endif ()

# Every proxy and property documented (and, with the Qt parts, present in the built Help).
set(help_dir)
if (TARGET ParaView::pqComponents)
  set(help_dir "${CMAKE_BINARY_DIR}/Plugin/paraview_help")
endif ()
add_test(NAME Python.TestXMLDocumentation
  COMMAND ParaView::pvpython "${here}/TestXMLDocumentation.py" "${PROJECT_SOURCE_DIR}/XML" ${help_dir})

if (MM_XVFB)
  add_test(NAME Xvfb.Start COMMAND "${here}/xvfb_ctl.sh" start ${xvfb_display} "${xvfb_pid}")
  add_test(NAME Xvfb.Stop COMMAND "${here}/xvfb_ctl.sh" stop ${xvfb_display} "${xvfb_pid}")
  set_tests_properties(Xvfb.Start PROPERTIES FIXTURES_SETUP xvfb)
  set_tests_properties(Xvfb.Stop PROPERTIES FIXTURES_CLEANUP xvfb)

  # The README's main job, screenshot included.
  add_test(NAME Python.RunSample
    COMMAND ParaView::pvpython --force-offscreen-rendering "${here}/RunSample.py" "${plugin_file}"
            "${data_dir}" "${CMAKE_BINARY_DIR}/sample-output")
  set_tests_properties(Python.RunSample PROPERTIES FIXTURES_REQUIRED xvfb RESOURCE_LOCK xvfb
    ENVIRONMENT "DISPLAY=:${xvfb_display}" TIMEOUT 300)

  # Every python snippet of the README, as written, from the clone (writes output/).
  add_test(NAME Python.TestReadme
    COMMAND ParaView::pvpython "${here}/TestReadme.py" "${PROJECT_SOURCE_DIR}/README.md"
            "${plugin_file}" "$<TARGET_FILE:ParaView::pvpython>")
  set_tests_properties(Python.TestReadme PROPERTIES FIXTURES_REQUIRED xvfb RESOURCE_LOCK xvfb
    ENVIRONMENT "DISPLAY=:${xvfb_display}" TIMEOUT 900)

  # The examples: the whole pipeline (pictures under Xvfb), then its outputs and the state.
  set(examples_out "${CMAKE_BINARY_DIR}/examples-output")
  add_test(NAME Examples.AtlasToDeformation
    COMMAND ParaView::pvpython --force-offscreen-rendering
            "${PROJECT_SOURCE_DIR}/Examples/atlas_to_deformation.py" "${plugin_file}" "${data_dir}"
            "${examples_out}")
  set_tests_properties(Examples.AtlasToDeformation PROPERTIES FIXTURES_REQUIRED xvfb
    FIXTURES_SETUP examples RESOURCE_LOCK xvfb ENVIRONMENT "DISPLAY=:${xvfb_display}" TIMEOUT 300)
  add_test(NAME Examples.Check
    COMMAND ParaView::pvpython --force-offscreen-rendering "${here}/TestExamples.py"
            "${plugin_file}" "${data_dir}" "${examples_out}" 100
            "${PROJECT_SOURCE_DIR}/Examples/atlas_pipeline.py")
  set_tests_properties(Examples.Check PROPERTIES FIXTURES_REQUIRED "examples;xvfb"
    RESOURCE_LOCK xvfb ENVIRONMENT "DISPLAY=:${xvfb_display}" TIMEOUT 300)

  if (MM_PARAVIEW)
    add_test(NAME GUI.TestGUI COMMAND "${MM_PARAVIEW}" --dr "--script=${here}/TestGUI.py")
    set_tests_properties(GUI.TestGUI PROPERTIES FIXTURES_REQUIRED xvfb RESOURCE_LOCK xvfb TIMEOUT 180
      ENVIRONMENT "DISPLAY=:${xvfb_display};PV_PLUGIN_PATH=$<TARGET_FILE_DIR:MultiMaterialMeshing>;MM_TEST_DATA=${data_dir};MM_TEST_OUTPUT=${CMAKE_BINARY_DIR}/gui-screenshot.png")
    add_test(NAME GUI.TestGUIAtlas COMMAND "${MM_PARAVIEW}" --dr "--script=${here}/TestGUIAtlas.py")
    set_tests_properties(GUI.TestGUIAtlas PROPERTIES FIXTURES_REQUIRED xvfb RESOURCE_LOCK xvfb TIMEOUT 180
      PASS_REGULAR_EXPRESSION "GUI atlas: .* 0 failure"
      ENVIRONMENT "DISPLAY=:${xvfb_display};PV_PLUGIN_PATH=$<TARGET_FILE_DIR:MultiMaterialMeshing>;MM_TEST_DATA=${data_dir};MM_TEST_OUTPUT=${CMAKE_BINARY_DIR}/gui-atlas.png")
    add_test(NAME GUI.TestGUIDeformation COMMAND "${MM_PARAVIEW}" --dr "--script=${here}/TestGUIDeformation.py")
    set_tests_properties(GUI.TestGUIDeformation PROPERTIES FIXTURES_REQUIRED xvfb RESOURCE_LOCK xvfb
      TIMEOUT 180
      ENVIRONMENT "DISPLAY=:${xvfb_display};PV_PLUGIN_PATH=$<TARGET_FILE_DIR:MultiMaterialMeshing>;MM_TEST_DATA=${data_dir};MM_TEST_OUTPUT=${CMAKE_BINARY_DIR}/deformation-frame")
    # Atlas colours and names with no user action.
    add_test(NAME GUI.TestGUIColors COMMAND "${MM_PARAVIEW}" --dr "--script=${here}/TestGUIColors.py")
    set_tests_properties(GUI.TestGUIColors PROPERTIES FIXTURES_REQUIRED xvfb RESOURCE_LOCK xvfb
      TIMEOUT 180
      ENVIRONMENT "DISPLAY=:${xvfb_display};PV_PLUGIN_PATH=$<TARGET_FILE_DIR:MultiMaterialMeshing>;MM_TEST_DATA=${data_dir};MM_TEST_OUTPUT=${CMAKE_BINARY_DIR}/gui-colors.png")
    # Every labelled mesh output in its atlas colours with the legend of its structures.
    add_test(NAME GUI.TestGUILegends COMMAND "${MM_PARAVIEW}" --dr "--script=${here}/TestGUILegends.py")
    set_tests_properties(GUI.TestGUILegends PROPERTIES FIXTURES_REQUIRED xvfb RESOURCE_LOCK xvfb
      TIMEOUT 180 PASS_REGULAR_EXPRESSION "GUI legends: .* 0 failure"
      ENVIRONMENT "DISPLAY=:${xvfb_display};PV_PLUGIN_PATH=$<TARGET_FILE_DIR:MultiMaterialMeshing>;MM_TEST_DATA=${data_dir};MM_TEST_OUTPUT=${CMAKE_BINARY_DIR}/gui-legend")
    # The convergence chart readable with 32 structures (and 116, AAL, with ../shared/data).
    add_test(NAME GUI.TestGUIChart COMMAND "${MM_PARAVIEW}" --dr "--script=${here}/TestGUIChart.py")
    set_tests_properties(GUI.TestGUIChart PROPERTIES FIXTURES_REQUIRED xvfb RESOURCE_LOCK xvfb
      TIMEOUT 300 PASS_REGULAR_EXPRESSION "GUI chart: .* 0 failure"
      ENVIRONMENT "DISPLAY=:${xvfb_display};PV_PLUGIN_PATH=$<TARGET_FILE_DIR:MultiMaterialMeshing>;MM_TEST_DATA=${data_dir};MM_TEST_OUTPUT=${CMAKE_BINARY_DIR}/gui-chart")
    # The example state opens into its layout: the render view and the convergence chart.
    add_test(NAME GUI.TestGUIState COMMAND "${MM_PARAVIEW}" --dr "--script=${here}/TestGUIState.py")
    set_tests_properties(GUI.TestGUIState PROPERTIES FIXTURES_REQUIRED xvfb RESOURCE_LOCK xvfb
      TIMEOUT 180
      ENVIRONMENT "DISPLAY=:${xvfb_display};PV_PLUGIN_PATH=$<TARGET_FILE_DIR:MultiMaterialMeshing>;MM_TEST_DATA=${data_dir};MM_TEST_STATE=${PROJECT_SOURCE_DIR}/Examples/atlas_pipeline.py;MM_TEST_OUTPUT=${CMAKE_BINARY_DIR}/gui-state.png")
    # paraview --state=Examples/atlas_pipeline.py from the clone, from Examples/ and from elsewhere.
    add_test(NAME GUI.TestGUIStateFolders
      COMMAND ParaView::pvpython "${here}/TestGUIStateFolders.py" "${MM_PARAVIEW}"
              "${PROJECT_SOURCE_DIR}" "${CMAKE_BINARY_DIR}/state-folders")
    set_tests_properties(GUI.TestGUIStateFolders PROPERTIES FIXTURES_REQUIRED xvfb RESOURCE_LOCK xvfb
      TIMEOUT 300 PASS_REGULAR_EXPRESSION "STATE FOLDERS PASS"
      ENVIRONMENT "DISPLAY=:${xvfb_display}")
    add_test(NAME GUI.TestGUISimplex COMMAND "${MM_PARAVIEW}" --dr "--script=${here}/TestGUISimplex.py")
    set_tests_properties(GUI.TestGUISimplex PROPERTIES FIXTURES_REQUIRED xvfb RESOURCE_LOCK xvfb
      TIMEOUT 180 PASS_REGULAR_EXPRESSION "GUI TO2 on the picked cell"
      ENVIRONMENT "DISPLAY=:${xvfb_display};PV_PLUGIN_PATH=$<TARGET_FILE_DIR:MultiMaterialMeshing>;MM_TEST_DATA=${data_dir}")
  endif ()
endif ()

# The serial reference of every filter, for the MPI comparisons.
set(mpi_ref "${CMAKE_BINARY_DIR}/mpi-reference")
add_test(NAME Python.MPIReference
  COMMAND ParaView::pvpython "${here}/MPIReference.py" "${plugin_file}" "${data_dir}" "${mpi_ref}")
set_tests_properties(Python.MPIReference PROPERTIES FIXTURES_SETUP mpiref TIMEOUT 300)

if (MM_MPIEXEC)
  foreach (np 2 3)
    add_test(NAME MPI.TestMPIFilters.np${np}
      COMMAND "${MM_MPIEXEC}" --allow-run-as-root --oversubscribe -np ${np}
              $<TARGET_FILE:ParaView::pvbatch> "${here}/TestMPIFilters.py" "${plugin_file}" "${data_dir}"
              "${mpi_ref}" "${CMAKE_BINARY_DIR}/mpi-work-np${np}")
    set_tests_properties(MPI.TestMPIFilters.np${np} PROPERTIES FIXTURES_REQUIRED mpiref
      PASS_REGULAR_EXPRESSION "MPI FILTERS PASS" FAIL_REGULAR_EXPRESSION "MPI FILTERS FAIL;Traceback"
      TIMEOUT 600 RESOURCE_LOCK mpi)
  endforeach ()
endif ()

if (MM_MPIEXEC)
  # The README's client/server set-up: a pvpython client against mpirun -np 2 pvserver.
  add_test(NAME MPI.TestClientServer
    COMMAND ParaView::pvpython "${here}/TestClientServer.py" "${plugin_file}" "${data_dir}"
            "${mpi_ref}" "${CMAKE_BINARY_DIR}/client-server-work" "$<TARGET_FILE:ParaView::pvserver>"
            "${MM_MPIEXEC}" "$<TARGET_FILE:ParaView::pvpython>")
  set_tests_properties(MPI.TestClientServer PROPERTIES FIXTURES_REQUIRED mpiref
    PASS_REGULAR_EXPRESSION "CLIENT SERVER PASS" FAIL_REGULAR_EXPRESSION "CLIENT SERVER FAIL;Traceback"
    TIMEOUT 300 RESOURCE_LOCK mpi)
endif ()

if (MM_MPIEXEC)
  foreach (np 2 3)
    add_test(NAME MPI.TestMPI.np${np}
      COMMAND "${MM_MPIEXEC}" --allow-run-as-root --oversubscribe -np ${np}
              $<TARGET_FILE:ParaView::pvbatch> "${here}/TestMPI.py" "${plugin_file}" "${data_dir}")
    set_tests_properties(MPI.TestMPI.np${np} PROPERTIES PASS_REGULAR_EXPRESSION "MPI PASS"
      FAIL_REGULAR_EXPRESSION "MPI FAIL;Traceback" TIMEOUT 300 RESOURCE_LOCK mpi)
  endforeach ()
endif ()

# Multi-Material Tetrahedral Mesh (built with TetGen): the pipeline to .vtu and .msh, then at 2
# ranks against that serial result.
if (TARGET MultiMaterialMeshing::Tet)
  set(tet_work "${CMAKE_BINARY_DIR}/tetrahedral-pipeline")
  add_test(NAME Python.TestTetrahedralPipeline
    COMMAND ParaView::pvpython "${here}/TestTetrahedralPipeline.py" "${plugin_file}" "${data_dir}" "${tet_work}")
  set_tests_properties(Python.TestTetrahedralPipeline PROPERTIES TIMEOUT 600 FIXTURES_SETUP tetref
    PASS_REGULAR_EXPRESSION "TETRAHEDRAL PIPELINE PASS" FAIL_REGULAR_EXPRESSION "FAIL;Traceback")
  if (MM_MPIEXEC)
    add_test(NAME MPI.TestTetrahedralPipeline.np2
      COMMAND "${MM_MPIEXEC}" --allow-run-as-root -np 2 $<TARGET_FILE:ParaView::pvbatch>
              "${here}/TestTetrahedralPipeline.py" "${plugin_file}" "${data_dir}" "${tet_work}")
    set_tests_properties(MPI.TestTetrahedralPipeline.np2 PROPERTIES FIXTURES_REQUIRED tetref
      TIMEOUT 600 RESOURCE_LOCK mpi
      PASS_REGULAR_EXPRESSION "TETRAHEDRAL PIPELINE PASS" FAIL_REGULAR_EXPRESSION "FAIL;Traceback")
  endif ()
endif ()
