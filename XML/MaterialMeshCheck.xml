<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <!-- ==================================================================== -->
    <SourceProxy name="MaterialMeshCheck" class="vtkMaterialMeshCheck" label="Material Mesh Check">
      <Documentation
        long_help="Tabulates, per label, whether its surface is closed, 2-manifold and oriented, with its topology, volume, area and triangle quality."
        short_help="Per-label topology and quality table.">
        Input: a triangle mesh with the 2-component cell array BoundaryLabels (the output of
        Multi-Material Dual Contouring, or any mesh in the same convention: each triangle's
        normal points from the region of component 0 into that of component 1). The surface
        of a label L is every triangle whose BoundaryLabels hold L, flipped where L is
        component 1. Output: a table with one row per label other than the background:
        Label; Name (when the input carries label names); Triangles; Points; BoundaryEdges
        (edges used once: holes); NonManifoldEdges (edges used 3 or more times);
        NonManifoldVertices (vertices whose surrounding triangles do not form one fan);
        Oriented (1 when every edge is traversed once in each direction and, for a closed
        surface, the normals point outward: a positive Volume); Components;
        EulerCharacteristic (V - E + F); Genus ((2 Components - EulerCharacteristic) / 2);
        Volume (enclosed, positive for an outward surface, in world units cubed); Area;
        MinRadiusRatio and PoorTriangles (radius ratio 2 r_in / r_circ, 1 for an equilateral
        triangle; poor below 0.2); RadiusRatioP05 and MedianRadiusRatio (its 5th percentile and
        median); MinDihedralAngle, DihedralAngleP05 and MaxDihedralAngle (the interior angle
        between neighbouring triangles in degrees: 180 where flat, below at convex and above
        at concave edges; the quality a volume mesher sees at the surface). With Check Intersections (default on), four more columns
        from an exact search of the whole mesh (exact orientation predicates, the rules of
        CGAL's self_intersections on a soup; it agrees with CGAL pair for pair):
        SelfCrossingPairs (pairs of the label's own triangles that meet other than at a
        shared edge or corner), CrossingPairsWithOthers (pairs of one of its triangles and a
        triangle of another label's surface), ZeroAreaTriangles (collinear corners) and
        CoincidentVertices (vertices at exactly the position of another vertex); the whole
        mesh's totals are the table's field arrays CrossingPairs, ZeroAreaTriangles and
        CoincidentVertices. A mesh that a volume mesher such as TetGen accepts has all of
        them 0. The search takes 0.1 to 0.2 s for 64,000 triangles and 4 to 9 s for 1.9
        million (one thread; a raw staircase is the slow case). A watertight, manifold label has zero boundary and
        non-manifold counts and Oriented 1. Show the table in a Spreadsheet view.
        A simplex mesh (BoundaryLabels per point, from Triangles To Simplex Mesh) gets one
        row per label's sub-mesh instead: Vertices, Edges, Faces; VerticesNotDegree3
        (vertices without exactly 3 neighbours in the sub-mesh); NonSimpleFaces (faces that
        are not simple cycles of at least 3 of the label's vertices); EdgesNotInTwoFaces;
        Components; EulerCharacteristic; Genus; Area; Valid (1 when the sub-mesh is a pure
        2-simplex mesh). The table's field array SimplexMeshValidation names the first broken
        invariant of the whole multi-material mesh, or says it is valid.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="any" number_of_components="2"/>
        <Documentation>A triangle mesh with the cell array BoundaryLabels, or a simplex mesh with the point array BoundaryLabels.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="BackgroundLabel" command="SetBackgroundLabel"
                            number_of_elements="1" default_values="0">
        <Documentation>The background label (default 0); it gets no row.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="CheckIntersections" command="SetCheckIntersections"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Search for crossing triangle pairs, zero-area triangles and
        coincident vertices with exact predicates (default on; columns SelfCrossingPairs,
        CrossingPairsWithOthers, ZeroAreaTriangles, CoincidentVertices). Off for a quicker
        table of topology and quality only.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Multi-Material Meshing"/>
        <View type="SpreadSheetView"/>
      </Hints>
    </SourceProxy>
    <!-- End MaterialMeshCheck -->
  </ProxyGroup>
</ServerManagerConfiguration>
