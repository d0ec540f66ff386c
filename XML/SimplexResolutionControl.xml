<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <!-- ==================================================================== -->
    <SourceProxy name="SimplexResolutionControl" class="vtkSimplexResolutionControl"
                 label="Simplex Resolution Control">
      <Documentation
        long_help="Refines or coarsens a (multi-material) 2-simplex mesh toward a target cell size or count with TO1/TO2, keeping its topology, making cells uniform and mostly hexagonal."
        short_help="Automatic TO1/TO2 toward a target cell size.">
        Refines or coarsens a simplex mesh toward a target cell size with Delingette's topology operators,
        keeping every material's topology.

        Input: a simplex mesh.

        Method: each pass splits cells larger than 1.5 times the target area (TO2, the most even cut),
        merges adjacent cells whose areas sum to less than 1.2 times the target (TO1, smallest first,
        preferring merged cells near 6 sides) and exchanges edges where that brings the four cells around
        them closer to 6 sides; it stops when a pass changes nothing or after Maximum Passes. The count is
        then trimmed to within 1 % of the target (in Cell Area mode, the count the area implies). When
        the operators refuse too many changes to come within 2 % (they never break a junction or a
        sub-mesh), a warning gives the count reached and the most frequent reasons. The topology (every material's Euler characteristic) is kept,
        every sub-mesh stays a pure 2-simplex mesh, shared cells stay shared.

        Never folds: every operation is checked before it commits against the triangles of the
        mesh's triangle dual with Centroid placement (each triangle vertex at the centroid of its
        cells' vertices); one that would make a triangle it changes cross another, degenerate, or put
        a vertex on another is refused (counted under "it would make triangles of the triangle dual
        cross or degenerate" in the warning). The output is marked (field array GuardedPlacement = 0)
        so that Simplex Mesh To Triangles (placement Automatic) converts it with that placement: a
        crossing-free input gives a crossing-free round trip (exact check).

        Output: port 0 is the mesh; port 1 is a table with rows Before and After: Cells, Vertices, TotalArea,
        MeanCellArea, CellAreaCV (standard deviation over mean), HexagonFraction, MeanSides, MinSides,
        MaxSides, and the numbers of TO1, TO2, exchanges and refused operations, the passes and the
        target cell area used.

        Key properties:
        - Target Mode: by cell count (default) or by cell area.
        - Target Cell Count / Target Cell Area: the target, at most 64 times the input's cells; 0 (the
          default) keeps the input's resolution and makes the cells uniform.

        Typical pipeline: Triangles To Simplex Mesh → Simplex Resolution Control → Multi-Material Simplex
        Deformation.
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
      <IntVectorProperty name="TargetMode" command="SetTargetMode" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Cell Count"/>
          <Entry value="1" text="Cell Area"/>
        </EnumerationDomain>
        <Documentation>Cell Count (default): aim at Target Cell Count cells (shared cells
        counted once). Cell Area: aim at Target Cell Area (a Target Cell Area set in Cell Count
        mode is ignored, with a warning).</Documentation>
      </IntVectorProperty>
      <IdTypeVectorProperty name="TargetCellCount" command="SetTargetCellCount"
                            number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>The number of cells to aim at (Cell Count mode), at most 64 times the
        input's cells (a larger target is refused, so that the work and memory stay bounded);
        0 (default) keeps the input's count: the cells become uniform at the current
        resolution.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="TargetMode" value="0"/>
        </Hints>
      </IdTypeVectorProperty>
      <DoubleVectorProperty name="TargetCellArea" command="SetTargetCellArea"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>The cell area to aim at, in world units squared (Cell Area mode; an area
        that asks for more than 64 times the input's cells is refused); 0
        (default) means the input's mean cell area: the cells become uniform at the current
        resolution.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="TargetMode" value="1"/>
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumPasses" command="SetMaximumPasses" number_of_elements="1"
                         default_values="10">
        <IntRangeDomain name="range" min="1" max="1000"/>
        <Documentation>At most this many refinement or decimation passes (default 10); each pass changes every face that is out of range once.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="BackgroundLabel" command="SetBackgroundLabel"
                            number_of_elements="1" default_values="0"
                            panel_visibility="advanced">
        <Documentation>The background label (default 0): the value of the space around the structures in BoundaryLabels; it has no sub-mesh of its own.</Documentation>
      </DoubleVectorProperty>
      <OutputPort name="Mesh" index="0"/>
      <OutputPort name="Statistics" index="1"/>
      <Hints>
        <ShowInMenu category="Multi-Material Meshing"/>
      </Hints>
    </SourceProxy>
    <!-- End SimplexResolutionControl -->
  </ProxyGroup>
</ServerManagerConfiguration>
