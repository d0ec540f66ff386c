<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <!-- ==================================================================== -->
    <SourceProxy name="MaterialMeshCheck" class="vtkMaterialMeshCheck" label="Material Mesh Check">
      <Documentation
        long_help="Tabulates, per label, whether its surface is closed, 2-manifold and oriented, with its topology, volume, area and triangle quality."
        short_help="Per-label topology and quality table.">
        Checks a multi-material mesh, one table row per label: closed, manifold, oriented, crossings,
        topology, volume and triangle quality.

        Input: a triangle mesh with the 2-component cell array BoundaryLabels (the output of
        Multi-Material Dual Contouring, or any mesh in the same convention: each triangle's normal
        points from the region of component 0 into that of component 1). The surface of a label L is
        every triangle whose BoundaryLabels hold L, flipped where L is component 1. A simplex mesh
        (BoundaryLabels per point) is checked as one.

        Output: a table with one row per label other than the background:
        - Label; Name (when the input carries label names); Triangles; Points.
        - BoundaryEdges (edges used once: holes); NonManifoldEdges (edges used 3 or more times);
        NonManifoldVertices (vertices whose triangles do not form one fan).
        - Oriented: 1 when every edge is traversed once in each direction and, for a closed surface,
        the normals point outward (a positive Volume).
        - Components; EulerCharacteristic (V - E + F); Genus ((2 Components - EulerCharacteristic) / 2).
        - Volume (enclosed, positive for an outward surface, in world units cubed); Area.
        - MinRadiusRatio and PoorTriangles (radius ratio 2 r_in / r_circ, 1 for an equilateral triangle;
        poor below 0.2); RadiusRatioP05 and MedianRadiusRatio (its 5th percentile and median).
        - MinDihedralAngle, DihedralAngleP05 and MaxDihedralAngle: the interior angle between
        neighbouring triangles in degrees (180 where flat), the quality a volume mesher sees.
        - CreaseFraction: the share of those edges whose two triangles' normals differ by more than
        40 degrees (|180 - dihedral angle| &gt; 40): how rough the surface looks. A raw dual contour's
        staircase gives 5 to 15 %, a smoothed atlas well under 5 %.
        - With Check Intersections: SelfCrossingPairs (pairs of the label's own triangles that meet other
        than at a shared edge or corner), CrossingPairsWithOthers (with another label's triangles),
        ZeroAreaTriangles and CoincidentVertices; the whole mesh's totals are the field arrays
        CrossingPairs, ZeroAreaTriangles and CoincidentVertices.
        For a simplex mesh the row holds Vertices, Edges, Faces, VerticesNotDegree3, NonSimpleFaces,
        EdgesNotInTwoFaces, Components, EulerCharacteristic, Genus, Area and Valid (1 for a pure
        2-simplex mesh); the field array SimplexMeshValidation names the first broken invariant.

        Key properties:
        - Check Intersections (default on): an exact search of the whole mesh (exact orientation
        predicates, the rules of CGAL's self_intersections on a soup; it agrees with CGAL pair for pair).
        It takes 0.1 to 0.2 s for 64,000 triangles and 4 to 9 s for 1.9 million (one thread).
        - Background Label: the label that gets no row.

        A watertight, manifold label has zero boundary and non-manifold counts and Oriented 1; a mesh
        that a volume mesher such as TetGen accepts also has zero crossings, zero-area triangles and
        coincident vertices.

        Typical pipeline: Multi-Material Dual Contouring (or Surface Smoothing, or Simplex Mesh To
        Triangles) → Material Mesh Check, shown in a Spreadsheet view.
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
