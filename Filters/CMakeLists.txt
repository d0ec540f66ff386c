set(classes
  vtkExtractMaterialSurfaces
  vtkGmshMeshWriter
  vtkImageEdgeMap
  vtkMaterialMeshCheck
  vtkMultiMaterialDualContouring
  vtkMultiMaterialSimplexDeformation
  vtkMultiMaterialSurfaceSmoothing
  vtkNIfTIWorldReader
  vtkSimplexMeshToTriangles
  vtkSimplexResolutionControl
  vtkSimplexTopologyOperator
  vtkTetGenReader
  vtkTetGenWriter
  vtkTrianglesToSimplexMesh)
# With TetGen (Filters/Core/CMakeLists.txt), the labelled tetrahedra.
if (TARGET MultiMaterialMeshing::Tet)
  list(APPEND classes vtkMultiMaterialTetrahedralMesh)
endif ()
# The VTK glue between the filters and the core (mmvtk:: functions, not VTK classes): input
# checks, the labelled mesh and the simplex mesh in and out of vtkPolyData, label tables and
# colours, array order, and the distributed gather.
set(glue
  mmvtkArrays
  mmvtkBlockOwnership
  mmvtkFilterOpening
  mmvtkInputChecks
  mmvtkLabelTable
  mmvtkMeshInput
  mmvtkMPI
  mmvtkSimplexMeshIO
  mmvtkVoxelInventory)
set(glue_sources ${glue})
list(TRANSFORM glue_sources APPEND ".cxx")
set(glue_headers ${glue})
list(TRANSFORM glue_headers APPEND ".h")
vtk_module_add_module(MultiMaterialMeshing::Filters
  CLASSES ${classes}
  SOURCES ${glue_sources}
  PRIVATE_HEADERS ${glue_headers} mmvtkLabelList.h)
# The algorithms: the pure core (Filters/Core), its own library.
vtk_module_link(MultiMaterialMeshing::Filters PRIVATE MultiMaterialMeshing::Core)
if (TARGET MultiMaterialMeshing::Tet)
  vtk_module_link(MultiMaterialMeshing::Filters PRIVATE MultiMaterialMeshing::Tet)
endif ()
