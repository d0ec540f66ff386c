<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <!-- ==================================================================== -->
    <SourceProxy name="TrianglesToSimplexMesh" class="vtkTrianglesToSimplexMesh"
                 label="Triangles To Simplex Mesh">
      <Documentation
        long_help="Converts a closed (multi-material) triangle mesh into its dual 2-simplex mesh: every vertex has exactly 3 neighbours in each material's sub-mesh, interface faces are shared."
        short_help="Triangle mesh to multi-material 2-simplex mesh.">
        Converts a closed multi-material triangle mesh into its dual multi-material 2-simplex mesh, the
        model the deformation and the topology operators work on.

        Input: a closed triangle mesh. Multi-material: the 2-component cell array BoundaryLabels (for
        example the output of Multi-Material Dual Contouring), every label's surface closed and
        2-manifold. One material: no BoundaryLabels; the mesh is label 1 against background 0 and must be
        closed and 2-manifold.

        Output: polygons.
        - One simplex vertex per triangle (same index; point array BoundaryLabels = the triangle's label
        pair).
        - One face per triangle-mesh vertex and material: the cycle of that material's triangles around the
        vertex, wound counter-clockwise seen from outside the material; a face on an interface between two
        materials is stored once.
        - Cell arrays FaceLabels ((m, n) for a face shared by materials m and n, (m, 0) for a face of m
        alone) and SourcePointIds (the triangle-mesh vertex each face is dual to, used by Simplex Mesh To
        Triangles).
        Each material's sub-mesh is a pure 2-simplex mesh with as many vertices as the material's surface
        has triangles, as many faces as it has points, as many edges as it has edges, and the same Euler
        characteristic. At a junction of three or more materials each material has its own face, so a
        simplex vertex next to a junction curve has 3 neighbours in each of its sub-meshes.

        Key properties:
        - Vertex Placement: Shape Preserving (default) keeps a round trip within 3.3 % of the edge length;
        Centroid shrinks curved shapes.

        Typical pipeline: Multi-Material Dual Contouring → Triangles To Simplex Mesh → Simplex Resolution
        Control or Multi-Material Simplex Deformation → Simplex Mesh To Triangles.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A closed triangle mesh, with or without the cell array
        BoundaryLabels.</Documentation>
      </InputProperty>
      <IntVectorProperty name="VertexPlacement" command="SetVertexPlacement"
                         number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Centroid"/>
          <Entry value="1" text="Shape Preserving"/>
        </EnumerationDomain>
        <Documentation>Where each simplex vertex goes. Shape Preserving (default): the
        average of the triangle's centroid and the point nearest to the tangent planes at its
        three corners (Galdames and Jaillet 2012, regularised toward the centroid); the
        centroid lies inside a curved surface and the tangent-plane point as far outside, so
        their average stays on it, and a round trip through Simplex Mesh To Triangles (also
        Shape Preserving) moves the vertices of a sphere by under 3.3 % of the mean edge
        length. Centroid: the triangle's centroid, as in ITK and the original method; a round
        trip shrinks the shape (on a sphere by up to 10 % of the edge length).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="BackgroundLabel" command="SetBackgroundLabel"
                            number_of_elements="1" default_values="0"
                            panel_visibility="advanced">
        <Documentation>The background label (default 0): it has no sub-mesh.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Multi-Material Meshing"/>
      </Hints>
    </SourceProxy>
    <!-- End TrianglesToSimplexMesh -->
  </ProxyGroup>
</ServerManagerConfiguration>
