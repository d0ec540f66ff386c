set(classes
  vtkExtractMaterialSurfaces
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
# The pure C++ core (no pipeline code) is compiled into the module; its unit tests compile
# the same sources directly (see Testing/Cxx).
set(core_sources
  Core/mmCubeTables.cxx
  Core/mmLabelTable.cxx
  Core/mmMeshCheck.cxx
  Core/mmSimplexMesh.cxx
  Core/mmSimplexTopology.cxx
  Core/mmSimplexDeformation.cxx
  Core/mmDualGuard.cxx
  Core/mmSurfaceSmoothing.cxx
  Core/mmTriangleGuard.cxx
  Core/mmIntersections.cxx
  Core/mmRegionPoints.cxx
  Core/mmNiftiHeader.cxx)
set(core_headers
  Core/mmBoundaryFunction.h
  Core/mmCubeTables.h
  Core/mmDualContouring.h
  Core/mmDualContouring.txx
  Core/mmLabelTable.h
  Core/mmMemory.h
  Core/mmMeshCheck.h
  Core/mmSimplexMesh.h
  Core/mmSimplexTopology.h
  Core/mmSimplexDeformation.h
  Core/mmDualGuard.h
  Core/mmSurfaceSmoothing.h
  Core/mmTriangleGuard.h
  Core/mmTriangleTests.h
  Core/mmIntersections.h
  Core/mmExactPredicates.h
  Core/mmRegionPoints.h
  Core/mmNiftiHeader.h
  mmLabelList.h
  vtkArrayMemory.h
  vtkInputChecks.h
  vtkLabelTableIO.h
  vtkMaterialMeshInput.h
  vtkSimplexMeshIO.h)
vtk_module_add_module(MultiMaterialMeshing::Filters
  CLASSES ${classes}
  SOURCES ${core_sources}
  PRIVATE_HEADERS ${core_headers})
