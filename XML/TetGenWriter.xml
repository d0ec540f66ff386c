<ServerManagerConfiguration>
  <ProxyGroup name="writers">
    <!-- ==================================================================== -->
    <WriterProxy name="TetGenWriter" class="vtkTetGenWriter" label="TetGen PLC Writer">
      <Documentation
        long_help="Writes a closed multi-material triangle mesh as TetGen's piecewise linear complex (.smesh or .poly) with one region point per piece of every label, ready for tetgen -pq1.4AY."
        short_help="TetGen .smesh / .poly for volume meshing.">
        Writes a multi-material surface mesh as a TetGen piecewise linear complex (.smesh or .poly) that
        TetGen meshes as one domain, a region per label.

        Input: a closed multi-material triangle mesh with the cell array BoundaryLabels (Multi-Material
        Dual Contouring, Multi-Material Surface Smoothing with Prevent Intersections on, or Simplex Mesh To
        Triangles after a deformation). Not for distributed meshes: under mpirun, write from a single
        process.

        Output: a file (.smesh or .poly, by its extension) with the mesh's points as nodes; every triangle once
        as a facet whose boundary marker is the index of its label pair (the pairs are listed in the file's
        comments); no holes; and one region point strictly inside every connected piece of every label
        (and inside every enclosed pocket of the background) with the label value as its attribute.

        Meshing: with TetGen 1.5 (Debian: apt-get install tetgen), tetgen -pq1.4AY mesh.smesh.
        - -p reads the complex, -q1.4 bounds the radius-edge ratio, -A gives each tetrahedron its
        region's attribute (the label), -Y keeps the surface triangles unsplit, so neighbouring labels
        share their interface.
        - TetGen writes mesh.1.node and mesh.1.ele; open mesh.1.ele with the TetGen Mesh Reader.
        - Tested with TetGen 1.5 on the CIT168, TotalSegmentator, AAL and frog atlases, raw, smoothed and
        deformed: every label's tetrahedra add up to its surface volume (relative difference below 1e-13).

        Key properties:
        - Check Intersections (default on): TetGen refuses a mesh with crossing triangles ("two facets
        intersect"); the writer checks first, with exact predicates, and warns.
        - Background Label: the label outside every structure.

        Typical pipeline: Multi-Material Dual Contouring → Multi-Material Surface Smoothing → TetGen PLC
        Writer (File, Save Data, .smesh) → tetgen → TetGen Mesh Reader.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type" composite_data_supported="0">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A closed triangle mesh with the cell array BoundaryLabels.</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1">
        <FileListDomain name="files"/>
        <Documentation>The file to write: name.smesh or name.poly.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="BackgroundLabel" command="SetBackgroundLabel"
                            number_of_elements="1" default_values="0">
        <Documentation>The background label (default 0): no region point, except inside
        enclosed pockets, which TetGen then meshes with this label.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="CheckIntersections" command="SetCheckIntersections"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Search the mesh for crossing triangles, zero-area triangles and
        coincident vertices first, and warn if there are any (default on).</Documentation>
      </IntVectorProperty>
      <Hints>
        <Property name="Input" show="0"/>
        <Property name="FileName" show="0"/>
        <WriterFactory extensions="smesh poly"
                       file_description="TetGen piecewise linear complex (MultiMaterialMeshing)"/>
      </Hints>
    </WriterProxy>
    <!-- End TetGenWriter -->
  </ProxyGroup>
</ServerManagerConfiguration>
