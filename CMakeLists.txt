cmake_minimum_required(VERSION 3.12)
# C is required: ParaView's FindMPI(C) fails without it.
project(MultiMaterialMeshing VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

# Naming the components keeps the third-party packages ParaView's config looks for to the
# four -dev packages listed in README.md.
# pqComponents (Qt) gives the GUI parts: the label picker widget and the Help (.qch); without
# the Qt -dev packages the plugin is built without them.
find_package(ParaView 5.11 REQUIRED
  COMPONENTS RemotingCore RemotingServerManager RemotingClientServerStream
             WrapClientServer ProcessXML VTKExtensionsCore
  OPTIONAL_COMPONENTS pqComponents pqApplicationComponents pqCore)
if (TARGET ParaView::pqComponents)
  # pqComponents links these VTK modules; naming them makes VTK look for their third-party
  # packages (Qt5 OpenGL, X11, GLEW, HDF5, NetCDF, libxml2, Boost).
  find_package(VTK REQUIRED
    COMPONENTS GUISupportQt RenderingOpenGL2 RenderingUI glew hdf5 libxml2 netcdf xdmf2)
  find_package(Boost REQUIRED) # for VTK::vtkxdmfcore
endif ()
find_package(VTK REQUIRED
  COMPONENTS CommonCore CommonDataModel CommonExecutionModel CommonSystem
             FiltersCore FiltersExtraction FiltersGeneral ImagingCore ImagingGeneral ParallelCore IOImage IOXML IOLegacy IOPLY)

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
option(BUILD_SHARED_LIBS "Build shared libraries" ON)
option(MM_ENABLE_SANITIZERS "Build the core's unit tests with -fsanitize=address,undefined" OFF)
set(MM_SHARED_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data" CACHE PATH
  "Folder of the optional real-data sets (tests skip cleanly when it is absent)")

include(CTest)

# The pure core first: the plugin's VTK module links it.
add_subdirectory(Filters/Core)

paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS plugins
  ENABLE_BY_DEFAULT ON
  HIDE_PLUGINS_FROM_CACHE ON)
paraview_plugin_build(
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "${PARAVIEW_PLUGIN_SUBDIR}"
  PLUGINS ${plugins}
  AUTOLOAD ${plugins}
  TARGET MultiMaterialMeshing::plugins)

if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
