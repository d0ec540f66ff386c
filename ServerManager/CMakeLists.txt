# Client-side (server-manager) helpers of the plugin's proxies; no pipeline code.
vtk_module_add_module(MultiMaterialMeshing::ServerManager
  CLASSES vtkSMInputArrayInitializationHelper)
