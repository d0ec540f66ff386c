<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <!-- ==================================================================== -->
    <SourceProxy name="MultiMaterialSurfaceSmoothing" class="vtkMultiMaterialSurfaceSmoothing"
                 label="Multi-Material Surface Smoothing">
      <Documentation
        long_help="Removes the staircase of a multi-material contour: interfaces stay shared, junction curves stay curves, every material keeps its volume, nothing crosses and no vertex moves more than a voxel."
        short_help="Staircase smoothing that keeps interfaces, junctions and volumes.">
        Smooths the staircase of a contoured label image while every material's surface stays closed,
        2-manifold, oriented and free of crossings, its volume is kept, and interfaces and junctions
        stay shared.

        Input: the output of Multi-Material Dual Contouring (or any closed triangle mesh, with or
        without the cell array BoundaryLabels).

        Output: the same triangles and arrays with new point positions. Added arrays: point
        SmoothingDisplacement (distance moved); field SmoothingLabels, SmoothingVolumeBefore,
        SmoothingVolumeAfter (per label), SmoothingHeldBackVertices (vertices the guard did not let move
        all the way).

        Method, four steps:
        - (1) A windowed-sinc low-pass filter (Taubin, Zhang and Golub 1996) of degree Number Of
        Iterations and pass band Pass Band (defaults 10 and 0.01; 3D Slicer uses 20 and 0.01). An
        interface vertex averages its neighbours; a vertex on a junction curve (where three or more
        materials meet) averages only its neighbours along the curves, so a curve is smoothed as a
        curve; where a curve ends or labels touch at a single vertex, the vertex averages all its
        neighbours. On a voxelized sphere of radius 17.3 mm (voxels 1 x 0.9 x 1.4 mm) the RMS
        distance to the sphere falls from 0.17 to 0.09 mm (Slicer: 0.07 mm; 20 iterations: 0.05 mm).
        - (2) Preserve Volume: each material's enclosed volume is restored exactly by moving its surface
        along the normals (one pressure per material; the first steps spread each step's displacement
        over the neighbours, so a surface inflates evenly). A voxelized cylinder of radius 1.2 voxels
        keeps its volume exactly, where Slicer's smoothing removes 97 %.
        - (3) Constraint (default Voxel Distance): no vertex goes farther than Max Voxel Distance (1)
        voxels from its input position, measured in the label grid (from the field array DualCellGrid
        the contouring writes), so the surface stays within a voxel of the contour. Dual Cell clamps
        every vertex to the cube between the 8 label samples that held it (the surface never leaves
        the voxels it came from, but the clamps leave creases); Distance to a ball of Max Distance world
        units.
        - (4) Prevent Intersections (default on): each vertex goes only as far along its move as keeps
        the mesh valid: no two triangles cross, no two vertices coincide, no triangle's radius ratio falls
        below Min Radius Ratio (or its input ratio, if lower); the others then restore the volumes again.

        A contouring output therefore stays free of crossings (checked with CGAL's exact predicates on
        CIT168, TotalSegmentator, AAL and the frog: 214 to 2,784 crossing pairs without it, 0 with it),
        and TetGen can mesh the smoothed surfaces as one domain. Prevent Intersections costs 3 to 5
        times the smoothing alone (0.24 s for 64,000 triangles, 15 s for 1.9 million, one thread).

        How smooth, as the crease fraction of Material Mesh Check (the share of a structure's edges
        inside one interface patch whose triangles' normals differ by more than 40 degrees; median over
        the structures of 200 voxels or more), raw contour / these defaults / the previous defaults
        (Dual Cell, 40 iterations) / VTK's windowed sinc run on each structure alone (Slicer's defaults,
        which overlap neighbours and shrink the structures): CIT168 9.3 / 2.0 / 13.9 / 1.0 %,
        TotalSegmentator 12.0 / 3.2 / 10.8 / 0.5 %, AAL 9.7 / 0.9 / - / 0.6 %. Every
        vertex stays within 1 voxel of its contour position (0.74 to 0.97 voxels at most).

        Key properties:
        - Number Of Iterations and Pass Band: how smooth (more iterations or a lower pass band smooth
        longer waves; on touching structures the guard then holds more vertices back, and the creases
        at junction curves grow: 10 gives the fewest on the atlases).
        - Preserve Volume, Constraint and Prevent Intersections: keep all three on for a mesh that goes
        to simulation.

        Typical pipeline: Multi-Material Dual Contouring → Multi-Material Surface Smoothing → Material
        Mesh Check (crossings 0) → TetGen PLC Writer.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A closed triangle mesh, typically Multi-Material Dual Contouring's
        output (cell array BoundaryLabels, field array DualCellGrid).</Documentation>
      </InputProperty>
      <IntVectorProperty name="NumberOfIterations" command="SetNumberOfIterations"
                         number_of_elements="1" default_values="10">
        <IntRangeDomain name="range" min="1" max="200"/>
        <Documentation>Degree of the low-pass filter (default 10): each iteration costs one
        pass over the vertices; more iterations give a sharper cut-off (a large smooth organ
        gets rounder; touching structures get more creases where they meet).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="PassBand" command="SetPassBand" number_of_elements="1"
                            default_values="0.01">
        <DoubleRangeDomain name="range" min="0.001" max="1.0"/>
        <Documentation>Pass band of the filter, in (0, 2) (default 0.01, as in 3D Slicer):
        smaller removes longer stair steps, larger keeps more detail. 0.01 to 0.1 are
        typical.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="PreserveVolume" command="SetPreserveVolume"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Restore every closed material's volume exactly after filtering
        (default on). Off: the low-pass filter alone, which shrinks thin and curved
        structures.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="VolumeTarget" command="SetVolumeTarget" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Input Mesh"/>
          <Entry value="1" text="Label Voxels"/>
        </EnumerationDomain>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="PreserveVolume" value="1"/>
        </Hints>
        <Documentation>The volume each material keeps. Input Mesh (default): the input
        surface's own volume, so smoothing neither shrinks nor grows any structure. Label
        Voxels: the label's voxel count times the voxel volume (field arrays written by
        Multi-Material Dual Contouring). Mass-point dual contouring cuts the corners of the
        voxel staircase, so its surfaces enclose slightly less than their voxels (0.2 to 0.55
        % for a ball of radius 17 voxels, a third for a cylinder of radius 1.2 voxels); Label
        Voxels removes that bias for large smooth structures (within 0.2 % of a true sphere)
        but grows thin ones to their voxel volume.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Constraint" command="SetConstraint" number_of_elements="1"
                         default_values="3">
        <EnumerationDomain name="enum">
          <Entry value="0" text="None"/>
          <Entry value="1" text="Dual Cell"/>
          <Entry value="2" text="Distance"/>
          <Entry value="3" text="Voxel Distance"/>
        </EnumerationDomain>
        <Documentation>Where a vertex may move. Voxel Distance (default): within Max Voxel
        Distance voxels of its input position, measured in the label grid's index space (needs
        the field array DualCellGrid of Multi-Material Dual Contouring; exact for any origin,
        spacing and direction), which bounds the distance to the raw contour. Dual Cell:
        within the grid cube that held it (the surface never leaves its voxels; rougher).
        Distance: within Max Distance world units of its input position. None:
        anywhere.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MaxVoxelDistance" command="SetMaxVoxelDistance"
                            number_of_elements="1" default_values="1.0">
        <DoubleRangeDomain name="range" min="0"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="Constraint" value="3"/>
        </Hints>
        <Documentation>Radius of the Voxel Distance constraint, in voxels (default
        1).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaxDistance" command="SetMaxDistance" number_of_elements="1"
                            default_values="0.5">
        <DoubleRangeDomain name="range" min="0"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="Constraint" value="2"/>
        </Hints>
        <Documentation>Radius of the Distance constraint, in world units (default
        0.5).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SmoothJunctionCurves" command="SetSmoothJunctionCurves"
                         number_of_elements="1" default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Smooth the curves where three or more materials meet along
        themselves, and the points where curves meet, end or labels touch (default on). Off
        keeps every such vertex where it is.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PreventIntersections" command="SetPreventIntersections"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Hold vertices back where their move would make two triangles cross,
        two vertices coincide or a triangle's radius ratio fall below Min Radius Ratio
        (default on). Off: 4 to 9 times faster, but the staircase's thin parts fold:
        thousands of crossing triangle pairs on a real atlas, which volume meshers such as
        TetGen refuse.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MinRadiusRatio" command="SetMinRadiusRatio"
                            number_of_elements="1" default_values="0.1"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="0.5"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="PreventIntersections" value="1"/>
        </Hints>
        <Documentation>The radius ratio 2 r_in / r_circ (1 for an equilateral triangle) that
        no triangle falls below with Prevent Intersections (default 0.1; 0 to 0.5). A
        triangle already below it in the input keeps at least its input ratio.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BackgroundLabel" command="SetBackgroundLabel"
                            number_of_elements="1" default_values="0"
                            panel_visibility="advanced">
        <Documentation>The background label (default 0): its volume is not
        constrained.</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Filter">
        <Property name="NumberOfIterations"/>
        <Property name="PassBand"/>
      </PropertyGroup>
      <PropertyGroup label="Constraints">
        <Property name="PreserveVolume"/>
        <Property name="VolumeTarget"/>
        <Property name="Constraint"/>
        <Property name="MaxDistance"/>
        <Property name="MaxVoxelDistance"/>
        <Property name="PreventIntersections"/>
        <Property name="MinRadiusRatio"/>
        <Property name="SmoothJunctionCurves"/>
        <Property name="BackgroundLabel"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Multi-Material Meshing"/>
      </Hints>
    </SourceProxy>
    <!-- End MultiMaterialSurfaceSmoothing -->
  </ProxyGroup>
</ServerManagerConfiguration>
