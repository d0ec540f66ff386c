<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <!-- ==================================================================== -->
    <SourceProxy name="MultiMaterialTetrahedralMesh"
                 class="vtkMultiMaterialTetrahedralMesh"
                 label="Multi-Material Tetrahedral Mesh">
      <Documentation
        long_help="Fills every label of a closed multi-material surface with tetrahedra that keep its triangles: labelled, positively oriented tetrahedra for finite elements, inside ParaView."
        short_help="Labelled tetrahedra conforming to the surfaces.">
        Fills every label of a closed multi-material surface with tetrahedra, for a finite-element
        program, without leaving ParaView.

        Input: a closed triangle mesh with the cell array BoundaryLabels: Multi-Material Dual
        Contouring, Multi-Material Surface Smoothing (Prevent Intersections on, the default) or
        Simplex Mesh To Triangles after a deformation.

        Output: an unstructured grid of tetrahedra.
        - Cell array Label: the label each tetrahedron lies in (the active scalars).
        - Every input triangle is a face of the output: the surfaces, and the interfaces two labels
        share, are kept exactly. Each label's tetrahedra fill exactly the volume its surface encloses.
        - Every tetrahedron is positively oriented. The input's points come first, in their order.
        - The label names and colours pass through.

        Key properties:
        - Radius-Edge Ratio: the quality bound (circumradius over shortest edge) of refined tetrahedra;
        smaller is better shaped and more tetrahedra. 0: no refinement.
        - Max Volume and Label Max Volumes: the largest tetrahedron, everywhere or per label. TetGen
        meets them except where the point that would split a tetrahedron would encroach on the kept
        surface (on the sample: 0.08 % of the tetrahedra, at most 2.7 times the bound).
        - Surface Steiner Points: let the mesher split surface triangles (off: the surface is kept).
        - Background Pockets: enclosed pockets of the background left empty, or meshed with the
        background label.

        Bad input: an open or non-manifold label surface, crossing or zero-area triangles, or
        coincident vertices are an error naming what was found (no output). A surface wound inward
        everywhere is turned outward, with a warning.

        Saving: File, Save Data as .vtu (VTK's unstructured grid) for most finite-element tools.

        Method: TetGen 1.5's constrained Delaunay refinement (Hang Si, "TetGen, a Delaunay-based
        quality tetrahedral mesh generator", ACM TOMS 2015), linked as a library, with the tetgen
        program's switches -pq(ratio), -a(volume), -Y. By default each label is meshed apart (its
        triangles, the cavities it encloses as holes), the labels on all threads at once; otherwise the
        whole surface is one complex with a region point inside every piece of every label (-A).
        TetGen is AGPL v3. It cannot be interrupted: Abort takes effect before and after it.

        MPI: under mpirun pvbatch every rank meshes the whole (gathered) surface and keeps a share of
        the tetrahedra, with point and cell GlobalIds numbering the whole mesh.

        Typical pipeline: NIfTI World Reader → Multi-Material Dual Contouring → Multi-Material Surface
        Smoothing → Multi-Material Tetrahedral Mesh → Save Data (.vtu).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type" composite_data_supported="0">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A closed multi-material triangle mesh with the cell array
        BoundaryLabels.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="RadiusEdgeRatio" label="Radius-Edge Ratio"
                            command="SetRadiusEdgeRatio" number_of_elements="1"
                            default_values="2">
        <DoubleRangeDomain name="range" min="0" max="10"/>
        <Documentation>The largest circumradius / shortest edge ratio of a refined tetrahedron
        (default 2, TetGen's own; 1.4 is finer and better shaped). 0: no quality refinement; otherwise
        at least 1.1.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaxVolume" label="Max Volume" command="SetMaxVolume"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>The largest tetrahedron volume, in the input's units cubed (mm³ for an
        atlas); 0 (default): no bound.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LabelMaxVolumes" label="Label Max Volumes"
                            command="AddLabelMaxVolume" clean_command="RemoveAllLabelMaxVolumes"
                            repeat_command="1" number_of_elements_per_command="2"
                            number_of_elements="0">
        <DoubleRangeDomain name="range"/>
        <Documentation>Pairs (label, volume): the largest tetrahedron volume inside that label,
        e.g. a finer mesh in one nucleus.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SurfaceSteinerPoints" label="Surface Steiner Points"
                         command="SetSurfaceSteinerPoints" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Let the mesher add points on the surface, splitting its triangles (default
        off: every input triangle is a face of the output).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MeshLabelsApart" label="Mesh Labels Apart"
                         command="SetMeshLabelsApart" number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Mesh each label as its own complex, the labels on all threads at once
        (default on; set VTK_SMP_BACKEND_IN_USE=STDThread), or the whole surface as one complex
        (off, as the tetgen program meshes the .smesh export). Both keep every surface triangle and
        every volume; only the interior points differ, and neither depends on the number of threads.
        With Surface Steiner Points on or pockets Labelled the surface is always one
        complex.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="BackgroundPockets" label="Background Pockets"
                         command="SetBackgroundPockets" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Empty"/>
          <Entry value="1" text="Labelled"/>
        </EnumerationDomain>
        <Documentation>Pockets of the background enclosed by structures: left empty (default) or
        meshed with the Background Label.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="BackgroundLabel" command="SetBackgroundLabel"
                            number_of_elements="1" default_values="0">
        <Documentation>The label outside every structure (default 0).</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Quality">
        <Property name="RadiusEdgeRatio"/>
        <Property name="MaxVolume"/>
        <Property name="LabelMaxVolumes"/>
        <Property name="MeshLabelsApart"/>
      </PropertyGroup>
      <PropertyGroup label="Surface and Background">
        <Property name="SurfaceSteinerPoints"/>
        <Property name="BackgroundPockets"/>
        <Property name="BackgroundLabel"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Multi-Material Meshing"/>
        <RepresentationType view="RenderView" type="Surface With Edges"/>
      </Hints>
    </SourceProxy>
    <!-- End MultiMaterialTetrahedralMesh -->
  </ProxyGroup>
</ServerManagerConfiguration>
