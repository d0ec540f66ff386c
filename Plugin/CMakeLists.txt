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
  ../XML/TetGenWriter.xml)
set(interfaces)
set(sources)
set(documentation OFF)
if (TARGET ParaView::pqComponents)
  # The label picker for the "Labels" properties (panel_widget="mm_label_picker").
  paraview_plugin_add_property_widget(
    KIND WIDGET
    TYPE "mm_label_picker"
    CLASS_NAME pqLabelPickerWidget
    INTERFACES picker_interfaces
    SOURCES picker_sources)
  list(APPEND interfaces ${picker_interfaces})
  list(APPEND sources ${picker_sources} pqLabelPickerWidget.cxx pqLabelPickerWidget.h)
  # Labelled meshes show in their atlas colours (LabelRGB, Map Scalars off) when shown.
  paraview_plugin_add_auto_start(
    CLASS_NAME pqLabelColorsBehavior
    INTERFACES colors_interfaces
    SOURCES colors_sources)
  list(APPEND interfaces ${colors_interfaces})
  list(APPEND sources ${colors_sources} pqLabelColorsBehavior.cxx pqLabelColorsBehavior.h)
  # Every <Documentation> of the XML becomes the plugin's Help (.qch) in the GUI.
  set(documentation ON)
else ()
  message(STATUS "ParaView's Qt components not found: no label picker widget, no Help (.qch)")
endif ()
paraview_add_plugin(MultiMaterialMeshing
  REQUIRED_ON_SERVER
  VERSION "${PROJECT_VERSION}"
  XML_DOCUMENTATION ${documentation}
  UI_INTERFACES ${interfaces}
  SOURCES ${sources}
  MODULES MultiMaterialMeshing::Filters
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/../Filters/vtk.module"
  SERVER_MANAGER_XML ${xmls})
