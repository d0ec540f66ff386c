set(xmls
  ../XML/MultiMaterialDualContouring.xml
  ../XML/MaterialMeshCheck.xml
  ../XML/ExtractMaterialSurfaces.xml
  ../XML/TrianglesToSimplexMesh.xml
  ../XML/SimplexMeshToTriangles.xml
  ../XML/SimplexTopologyOperator.xml
  ../XML/SimplexResolutionControl.xml
  ../XML/ImageEdgeMap.xml
  ../XML/MultiMaterialSimplexDeformation.xml
  ../XML/MultiMaterialSurfaceSmoothing.xml
  ../XML/NIfTIWorldReader.xml
  ../XML/TetGenReader.xml
  ../XML/TetGenWriter.xml
  ../XML/GmshMeshWriter.xml)
if (TARGET MultiMaterialMeshing::Tet)
  list(APPEND xmls ../XML/MultiMaterialTetrahedralMesh.xml)
endif ()
set(interfaces)
set(sources)
set(documentation OFF)
set(documentation_args)
if (TARGET ParaView::pqComponents)
  # The label picker for the "Labels" properties (panel_widget="mm_label_picker").
  paraview_plugin_add_property_widget(
    KIND WIDGET
    TYPE "mm_label_picker"
    CLASS_NAME pqLabelPickerWidget
    INTERFACES picker_interfaces
    SOURCES picker_sources)
  list(APPEND interfaces ${picker_interfaces})
  list(APPEND sources ${picker_sources} pqLabelPickerWidget.cxx pqLabelPickerWidget.h
    pqLabelInventory.h)
  # Labelled meshes show in their atlas colours (LabelRGB, Map Scalars off) when shown.
  paraview_plugin_add_auto_start(
    CLASS_NAME pqLabelColorsBehavior
    INTERFACES colors_interfaces
    SOURCES colors_sources)
  list(APPEND interfaces ${colors_interfaces})
  list(APPEND sources ${colors_sources} pqLabelColorsBehavior.cxx pqLabelColorsBehavior.h)
  # Every <Documentation> of the XML becomes the plugin's Help (.qch) in the GUI. HelpPages.py
  # writes the pages (paragraphs, restrictions in words, pictures); they replace the ones
  # ParaView's converter makes from the same XML when the Help is compiled.
  set(documentation ON)
  set(help_pages_dir "${CMAKE_CURRENT_BINARY_DIR}/mm_help_pages")
  set(help_pictures cit168.png convergence.png)
  list(TRANSFORM help_pictures PREPEND "${CMAKE_CURRENT_SOURCE_DIR}/../doc/")
  add_custom_command(
    OUTPUT "${help_pages_dir}/index.html"
    COMMAND ParaView::pvpython "${CMAKE_CURRENT_SOURCE_DIR}/HelpPages.py" "${help_pages_dir}"
            "${CMAKE_CURRENT_SOURCE_DIR}/../doc" ${xmls}
    DEPENDS HelpPages.py ${xmls} ${help_pictures}
    WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}"
    COMMENT "Writing the Multi-Material Meshing help pages")
  add_custom_target(MultiMaterialMeshing_help_pages DEPENDS "${help_pages_dir}/index.html")
  set(documentation_args
    DOCUMENTATION_DIR "${help_pages_dir}"
    # The file as well as the target: the Help is then recompiled whenever the pages change
    # (ParaView's own pages are only rewritten when the list of XML files changes).
    DOCUMENTATION_DEPENDENCIES MultiMaterialMeshing_help_pages "${help_pages_dir}/index.html")
else ()
  message(STATUS "ParaView's Qt components not found: no label picker widget, no Help (.qch)")
endif ()
paraview_add_plugin(MultiMaterialMeshing
  REQUIRED_ON_SERVER
  VERSION "${PROJECT_VERSION}"
  XML_DOCUMENTATION ${documentation}
  ${documentation_args}
  UI_INTERFACES ${interfaces}
  SOURCES ${sources}
  MODULES MultiMaterialMeshing::Filters MultiMaterialMeshing::ServerManager
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/../Filters/vtk.module"
               "${CMAKE_CURRENT_SOURCE_DIR}/../ServerManager/vtk.module"
  SERVER_MANAGER_XML ${xmls})
