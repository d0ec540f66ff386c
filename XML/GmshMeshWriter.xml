<ServerManagerConfiguration>
  <ProxyGroup name="writers">
    <!-- ==================================================================== -->
    <WriterProxy name="GmshMeshWriter" class="vtkGmshMeshWriter" label="Gmsh Mesh Writer">
      <Documentation
        long_help="Writes labelled tetrahedra as a Gmsh mesh (.msh, format 2.2) with one physical volume per label, for finite-element programs."
        short_help="Gmsh .msh with the labels as physical groups.">
        Writes labelled tetrahedra as a Gmsh mesh file (.msh, format 2.2 ASCII): one physical volume
        per label, named after the label (from the label names, else "Label N"), each tetrahedron
        tagged with its label.

        Input: tetrahedra with the cell array Label (Multi-Material Tetrahedral Mesh, or the TetGen
        Mesh Reader). Labels must be positive integers: leave the background's pockets empty, or
        relabel them. Not for distributed meshes: under mpirun, gather first (Merge Blocks, or write
        .pvtu instead).

        Output: the file name.msh: $MeshFormat 2.2, $PhysicalNames (one volume per label), $Nodes
        (the points, numbered from 1) and $Elements (one tetrahedron, type 4, per cell, its physical
        and elementary tags the label).

        Key properties:
        - File Name: the .msh file to write (File, Save Data asks for it; the extension picks this
        writer).

        Reading it: gmsh mesh.msh; in Python, meshio.read("mesh.msh") gives the tetrahedra and
        cell_data["gmsh:physical"] (the labels); DOLFINx reads it with dolfinx.io.gmshio; Elmer with
        ElmerGrid 14 2 mesh.msh.

        Typical pipeline: Multi-Material Dual Contouring → Multi-Material Surface Smoothing →
        Multi-Material Tetrahedral Mesh → File, Save Data, and a file name ending in .msh.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type" composite_data_supported="0">
          <DataType value="vtkUnstructuredGrid"/>
        </DataTypeDomain>
        <Documentation>Tetrahedra with the cell array Label (positive integer labels).</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1">
        <FileListDomain name="files"/>
        <Documentation>The file to write: name.msh (Gmsh format 2.2, ASCII).</Documentation>
      </StringVectorProperty>
      <Hints>
        <Property name="Input" show="0"/>
        <Property name="FileName" show="0"/>
        <WriterFactory extensions="msh"
                       file_description="Gmsh mesh, physical groups = labels (MultiMaterialMeshing)"/>
      </Hints>
    </WriterProxy>
    <!-- End GmshMeshWriter -->
  </ProxyGroup>
</ServerManagerConfiguration>
