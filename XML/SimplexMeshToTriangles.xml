<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <!-- ==================================================================== -->
    <SourceProxy name="SimplexMeshToTriangles" class="vtkSimplexMeshToTriangles"
                 label="Simplex Mesh To Triangles">
      <Documentation
        long_help="Converts a (multi-material) 2-simplex mesh back into its dual labelled triangle mesh, keeping the original point ids."
        short_help="Multi-material 2-simplex mesh to triangle mesh.">
        Converts a multi-material 2-simplex mesh back to a triangle mesh (the dual), every label closed
        and 2-manifold.

        Input: a simplex mesh from Triangles To Simplex Mesh (possibly deformed, or edited by Simplex
        Topology Operator or Simplex Resolution Control): polygons, the point array BoundaryLabels, the
        cell arrays FaceLabels and SourcePointIds (derived from the faces when missing, where the
        junctions allow).

        Output: one triangle per simplex vertex (same index), with the cell array BoundaryLabels (the
        vertex's label pair; the normal points from the region of component 0 into that of component 1),
        and one point per triangle-mesh vertex, numbered by SourcePointIds.
        - Converting an unedited simplex mesh back gives the original triangles with the original point ids.
        - Point ids that no face refers to any more (removed by topology operators) are dropped, keeping
        the order of the others.
        - The result is again a valid multi-material mesh (every label closed and 2-manifold).

        Key properties:
        - Vertex Placement: where each triangle-mesh vertex goes. Automatic (default): Centroid for a
        guarded deformation's output (kept free of crossings), Shape Preserving for every other mesh.

        Typical pipeline: Multi-Material Simplex Deformation → Simplex Mesh To Triangles → Material Mesh
        Check or TetGen PLC Writer.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="2"/>
        <Documentation>A simplex mesh with the point array BoundaryLabels.</Documentation>
      </InputProperty>
      <IntVectorProperty name="VertexPlacement" command="SetVertexPlacement"
                         number_of_elements="1" default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Centroid"/>
          <Entry value="1" text="Shape Preserving"/>
          <Entry value="2" text="Automatic"/>
        </EnumerationDomain>
        <Documentation>Where each triangle vertex goes. Shape Preserving: the average of its
        faces' centroid and the point nearest to the tangent planes at the faces' vertices
        (the plane through each vertex's three neighbours), then two corrections so that
        converting the triangles again reproduces the simplex vertices. Centroid: the centroid
        of its faces' vertices (shrinks curved shapes). Automatic (default): Centroid for the
        output of Multi-Material Simplex Deformation with its collision guard on (the geometry
        the guard keeps free of crossings; its field array GuardedPlacement says so), Shape
        Preserving for every other mesh.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="BackgroundLabel" command="SetBackgroundLabel"
                            number_of_elements="1" default_values="0"
                            panel_visibility="advanced">
        <Documentation>The background label (default 0): the value of the space around the structures in BoundaryLabels; it has no sub-mesh of its own.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Multi-Material Meshing"/>
      </Hints>
    </SourceProxy>
    <!-- End SimplexMeshToTriangles -->
  </ProxyGroup>
</ServerManagerConfiguration>
