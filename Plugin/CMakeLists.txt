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
  ../XML/NIfTIWorldReader.xml)
paraview_add_plugin(MultiMaterialMeshing
  REQUIRED_ON_SERVER
  VERSION "${PROJECT_VERSION}"
  XML_DOCUMENTATION OFF
  MODULES MultiMaterialMeshing::Filters
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/../Filters/vtk.module"
  SERVER_MANAGER_XML ${xmls})
