<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <!-- ==================================================================== -->
    <SourceProxy name="SimplexTopologyOperator" class="vtkSimplexTopologyOperator"
                 label="Simplex Topology Operator">
      <Documentation
        long_help="Applies one of Delingette's topology operators TO1-TO4 to picked cells of a (multi-material) 2-simplex mesh."
        short_help="Delingette's TO1-TO4 on a simplex mesh.">
        Applies one of Delingette's topology operators TO1 to TO4 to the picked cells of a simplex mesh,
        in every material that holds them.

        Input: a simplex mesh (from Triangles To Simplex Mesh or another simplex filter). Targets: the
        cells selected in the render view (select cells on the input, then apply: the selection is copied
        into the Selection input), else Cell Ids.

        Operators (vertices, edges, cells changed):
        - TO1 merges two adjacent cells: their common edge and its two vertices go (-2, -3, -1).
        - TO2 splits one cell in two: a new vertex on each of two of its edges, joined by a new edge
        (+2, +3, +1). Edge Indices choose the two edges; -1 -1 the cut that halves it most evenly.
        - TO3 removes two cells with the same number k of vertices and joins their surroundings by a tube:
        a handle on one component, or a bridge joining two (-2k, -3k, -(k+2)).
        - TO4 cuts the tube that a ring of k cells goes around (consecutive cells share one edge; any
        order of the picked cells) and caps both sides (+2k, +3k, +(k+2)).
        TO1 and TO2 keep the topology; TO3 lowers the Euler characteristic by 2 and TO4 raises it by 2.

        Output: the edited mesh; the field array TopologyOperation records what was done. On a
        multi-material mesh the operation is applied in every material's sub-mesh that holds the target,
        so shared cells and edges stay shared and every sub-mesh stays a pure 2-simplex mesh.

        Refusals: an illegal target (cells not adjacent, a cell that would fall below 3 sides, a junction
        between materials that the operation would break, unequal sizes for TO3, not a ring for TO4, a mesh
        with a vertex of degree other than 3), or an operation whose result's triangle dual (what Simplex Mesh
        To Triangles makes of it) would have a crossing pair of triangles, a zero-area triangle or
        coincident vertices that the input's had not (checked exactly), is reported in the Output Messages
        with the reason, and the output is then the input unchanged.

        MPI: on a mesh distributed over several server ranks the selection is applied to each rank's piece
        and the picked cells are found in the whole mesh; Cell Ids count the cells of the whole mesh as one
        process would.

        Key properties:
        - Operator: TO1, TO2, TO3 or TO4.
        - Cell Ids and Edge Indices: the targets when nothing is selected.

        Typical pipeline: Triangles To Simplex Mesh → select cells in the render view → Simplex Topology
        Operator → Material Mesh Check (the Valid column and the Euler characteristic).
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
      <InputProperty name="Selection" command="SetSelectionConnection">
        <DataTypeDomain name="input_type">
          <DataType value="vtkSelection"/>
        </DataTypeDomain>
        <Documentation>Optional: the picked cells (the active selection on the input when the
        filter is created; "Copy Active Selection" replaces it). When it selects cells, they
        are the targets and Cell Ids is ignored.</Documentation>
        <Hints>
          <Optional/>
          <SelectionInput/>
        </Hints>
      </InputProperty>
      <IntVectorProperty name="Operator" command="SetOperator" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="TO1 merge two cells"/>
          <Entry value="1" text="TO2 split a cell"/>
          <Entry value="2" text="TO3 handle or bridge"/>
          <Entry value="3" text="TO4 cut a tube"/>
        </EnumerationDomain>
        <Documentation>The operator. TO1: two adjacent cells. TO2: one cell. TO3: two cells
        with the same number of vertices. TO4: the ring of cells around a tube.</Documentation>
      </IntVectorProperty>
      <IdTypeVectorProperty name="CellIds" command="AddCellId" clean_command="RemoveAllCellIds"
                            repeat_command="1" number_of_elements_per_command="1"
                            number_of_elements="0">
        <Documentation>The target cell ids of the input, used when no cells are selected:
        two for TO1 and TO3, one for TO2, the ring (3 or more) for TO4.</Documentation>
      </IdTypeVectorProperty>
      <IntVectorProperty name="EdgeIndices" command="SetEdgeIndices" number_of_elements="2"
                         default_values="-1 -1">
        <IntRangeDomain name="range" min="-1 -1"/>
        <Documentation>TO2 only: the two edges of the cell to cut, edge i joining the cell's
        points i and i+1; -1 -1 (default) picks the cut that halves the cell most evenly
        (equal numbers of vertices, then the shortest cut).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="Operator" value="1"/>
        </Hints>
      </IntVectorProperty>
      <DoubleVectorProperty name="BackgroundLabel" command="SetBackgroundLabel"
                            number_of_elements="1" default_values="0"
                            panel_visibility="advanced">
        <Documentation>The background label (default 0): the value of the space around the structures in BoundaryLabels; it has no sub-mesh of its own.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Multi-Material Meshing"/>
        <InitializationHelper class="vtkSMExtractSelectionProxyInitializationHelper"/>
      </Hints>
    </SourceProxy>
    <!-- End SimplexTopologyOperator -->
  </ProxyGroup>
</ServerManagerConfiguration>
