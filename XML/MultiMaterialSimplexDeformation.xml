<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <!-- ==================================================================== -->
    <SourceProxy name="MultiMaterialSimplexDeformation" class="vtkMultiMaterialSimplexDeformation"
                 label="Multi-Material Simplex Deformation">
      <Documentation
        long_help="Deforms a multi-material 2-simplex mesh toward the edges of an image; each material's sub-mesh is deformed and shared vertices re-synchronised every iteration; iteration k is time step k."
        short_help="Simplex deformation toward image boundaries, one time step per iteration.">
        Deforms a multi-material simplex mesh toward the edges of an image; every iteration is a time
        step, shared vertices stay shared and surfaces never pass through each other.

        Input: a simplex mesh (Triangles To Simplex Mesh), for example an atlas's nuclei.

        Image: the image to fit (a T1w template, a CT), raw or already passed through Image Edge Map
        (its EdgeMagnitude array is then used; a raw image goes through Image Edge Map with its default
        settings). Mesh and image may have any origin, spacing and direction, but must overlap in world
        coordinates.

        Method: each iteration computes, for every vertex and every material it belongs to:
        - Delingette's internal force, by default with Shape Memory: toward the vertex's initial
        position relative to its three neighbours, so an atlas nucleus keeps its shape;
        - an external force along the normal. Image Force Region (default): toward where the intensity
        crosses the midpoint between the structure's inside and outside levels there, only where that
        contrast stands out of the structure's noise and the crossing is not already within Confirm
        Band. Edge: toward the strongest edge within Search Distance.
        The vertex moves by P(t+1) = P(t) + (1 - Gamma) (P(t) - P(t-1)) + Alpha F_int + Beta F_ext, and a
        vertex on an interface gets the average of its two materials' results, so shared vertices stay
        shared. Every step is bounded (Step Limit, cooling from Cooling Start) and guarded: a move that
        would make two triangles cross or a triangle degenerate is undone (Collision Guard). The run
        stops when the largest displacement falls below Tolerance voxels.

        Time: every iteration is a time step. Scrub or play the time toolbar to watch the evolution
        (step 0 is the input). Step k is computed from the nearest cached step at or below k
        (checkpoints every Checkpoint Interval iterations), never from scratch per frame.

        Output: the mesh with the input's topology and arrays, and the point array Displacement (from
        step 0). Two tables have one row per iteration up to the shown step:
        - Convergence: Time, then one column per structure, named by its label name, holding the mean
        displacement of its vertices;
        - Mesh Statistics: Time, MeanDisplacement, MaxDisplacement, MeanInternalForce,
        MeanExternalForce of the whole mesh.
        Shown in a Line Chart view, each draws with Time as x and one series per column.

        Key properties:
        - Iterations and Tolerance: the most time steps, and the displacement (in voxels) that ends the run.
        - Alpha, Beta: the weights of the internal and external forces.
        - Image Force: Region (default) or Edge; Search Distance: how far along the normal to look.
        - Collision Guard (default on): no crossing triangles, ever.

        Typical pipeline: Multi-Material Dual Contouring → Triangles To Simplex Mesh → Multi-Material
        Simplex Deformation (Image: the T1w template) → Simplex Mesh To Triangles → Material Mesh Check;
        the Convergence output in a Line Chart view.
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
      <InputProperty name="Image" command="SetImageConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <Documentation>The image to fit: raw intensities or an Image Edge Map output.</Documentation>
      </InputProperty>
      <IntVectorProperty name="Iterations" command="SetIterations" number_of_elements="1"
                         default_values="100">
        <IntRangeDomain name="range" min="1" max="10000"/>
        <Documentation>The largest number of iterations, i.e. of time steps after step 0
        (default 100; with the other defaults the run comes to rest, Tolerance, before
        that).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Alpha" command="SetAlpha" number_of_elements="1"
                            default_values="0.3">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Weight of the internal (smoothness) force, 0 to 1 (default 0.3).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Beta" command="SetBeta" number_of_elements="1"
                            default_values="0.5">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Weight of the external (image) force, 0 to 1 (default 0.5: each
        iteration moves half-way to the boundary found, within the Step Limit).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Rigidity" command="SetRigidity" number_of_elements="1"
                         default_values="1">
        <IntRangeDomain name="range" min="1" max="100"/>
        <Documentation>How many rings of neighbours the normal internal force averages the
        simplex angle over (default 1: the three neighbours). Larger is stiffer: the surface
        bends only at larger scales.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ShapeMemory" command="SetShapeMemory" number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Shape memory (default on): the internal force pulls each vertex back to
        its initial position relative to its three neighbours (metric parameters and height,
        Delingette; Gilles), so the model keeps the input's shape, for example an atlas
        nucleus's, while the image moves it. Off: the internal force smooths (metric 1/3,
        continuous curvature), which rounds shapes over many iterations.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Gamma" command="SetGamma" number_of_elements="1"
                            default_values="0.5">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Damping, 0 to 1 (default 0.5): the previous step's motion is kept with
        weight 1 - Gamma (1: no inertia).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SearchDistance" command="SetSearchDistance"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>How far along the normal, each way, the external force looks for the
        strongest edge, in world units (mm); 0 (default) means twice the image's mean voxel
        size.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SearchSamples" command="SetSearchSamples" number_of_elements="1"
                         default_values="20" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="1000"/>
        <Documentation>Samples each way along the normal (default 20); the peak is refined
        between samples by a parabola.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="EdgePolarity" label="Gradient Direction Test"
                         command="SetEdgePolarity" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Pull a vertex only to edges across which the intensity changes the way
        it does across its material's surface overall (default on): for a bright organ the
        intensity must fall outward, so a bone's inner cortex, or a neighbour's edge of the
        opposite contrast, does not capture the surface. The direction is measured on the
        initial mesh, per material. Needs the intensity: a raw Image, or an Image Edge Map
        output with Keep Diffused on; otherwise the test is off.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CaptureRange" command="SetCaptureRange"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>How far from its initial position (along the normal, world units) a
        vertex may be pulled; 0 (default) means no limit. With a model that starts near its
        structure (an atlas registered to the patient, a slightly eroded segmentation) a
        range of one or two voxels keeps the surface from walking on to a neighbour's
        edge.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="EdgePrior" command="SetEdgePrior" number_of_elements="1"
                            default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>Edge prior, in voxels (default 0: off; e.g. 0.8): an edge found along the
        normal counts less the farther it is from the vertex's initial position (a Gaussian of
        this width), so that a surface the image confirms is not pulled to a stronger edge
        nearby.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ImageForce" command="SetImageForce" number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Edge"/>
          <Entry value="1" text="Region"/>
        </EnumerationDomain>
        <Documentation>What the image pulls each vertex to along its normal (default
        Region). Edge: the
        strongest edge of the right direction within Search Distance (Delingette's and ITK's
        force). Region: the place where the intensity crosses the midpoint between the levels
        measured inside and outside the initial surface (medians over Region Depth / 2 to Region
        Depth on either side, averaged over the neighbourhood), weighted by that contrast over
        the structure's noise (Region Contrast); texture and weak edges do not pull, and where
        the crossing lies within Confirm Band of a vertex still at its start, the image
        confirms the surface there and it stays. Region needs the intensity: a raw image, or
        Image Edge Map with Keep Diffused (given an edge map without it, the filter warns and
        uses Edge).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="RegionDepth" command="SetRegionDepth" number_of_elements="1"
                            default_values="2" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.5" max="20"/>
        <Documentation>Region force: depth of the inside and outside level windows, in voxels
        (default 2). A window ends at this depth or half way through its region along the
        normal, whichever is nearer (a thin structure's inside level is not taken from its
        neighbour beyond it).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RegionContrast" command="SetRegionContrast"
                            number_of_elements="1" default_values="1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>Region force: where the inside and outside levels differ by less than
        this many times the structure's noise (the robust spread of its inside levels), the
        image does not pull; from twice that, fully (default 1).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ConfirmBand" command="SetConfirmBand" number_of_elements="1"
                            default_values="0.7" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="10"/>
        <Documentation>Region force: a crossing within this many voxels of a vertex that has
        not left its start confirms the surface there, which stays (default 0.7; a voxel
        staircase departs from a smooth boundary by up to half a voxel); 0 = off.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="RegionUpdate" command="SetRegionUpdate" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="10000"/>
        <Documentation>Region force: every this many iterations before cooling starts
        (default 0: the levels are measured once, at the start; e.g. 10), the inside and outside
        levels of the vertices that have moved more than half a voxel from their start are
        measured again where they now are, and kept where they show more contrast than the
        levels in force. A level window placed from a start that is off the edge straddles it,
        so its level is biased toward the other side and the surface stops short (about 0.15
        voxel from a start 1 voxel off, 0.75 from 2 voxels off, at a blur of 0.6 voxel). On
        images whose edges are where the labels are, 10 brings a surface started 1 or 2 voxels
        off the edge 70-90 % of the way back instead of 50-70 %; on a template whose edges are
        not where the atlas is, it lets the atlas move farther from itself (off by
        default).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="RegionSlide" command="SetRegionSlide" number_of_elements="1"
                            default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="10"/>
        <Documentation>Region force: how far, in voxels, the inside and outside level windows
        may slide along the normal, each way, when the levels are measured (default 0 = off;
        e.g. 1). From a start that is off the edge the windows at the vertex lie across it, so
        one level is biased toward the other side and the surface stops short; slid to the
        nearest place where they show the most contrast, they see the edge whole. The slid
        levels replace the vertex's own only where those already show more contrast than the
        structure's noise and the slid ones more still by twice the noise, so a surface on its
        edge, or a border with no contrast, keeps its own. On images whose edges are where the
        labels are, 1 brings a start 2 voxels inside 62-82 % of the way back instead of
        49-52 %; on real images (a T1w template, a CT) it roughens the surface and recovers
        less, so it is off by default.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="EdgeContrast" command="SetEdgeContrast" number_of_elements="1"
                            default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>Edge contrast (default 0: off; e.g. 2): an edge pulls only where it is
        stronger than this many times the typical edge level around the initial surfaces (the
        median of the edge map along the search lines), fully from twice that.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DeadBand" command="SetDeadBand" number_of_elements="1"
                            default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="10"/>
        <Documentation>Dead band, in voxels (default 0: off; e.g. 0.4): an edge found nearer
        than this along the normal does not pull (a voxel staircase departs from a smooth edge
        by up to half a voxel).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ForceSmoothing" command="SetForceSmoothing" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="100"/>
        <Documentation>Passes of neighbour averaging of the image force (default 0; Gilles'
        force smoothing): each vertex's pull is averaged with its three neighbours'.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Tolerance" command="SetTolerance" number_of_elements="1"
                            default_values="0.01">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Convergence (default 0.01): the run stops at the first iteration whose
        largest vertex displacement is below this many voxels of the image (its smallest
        spacing); 0 runs all Iterations. Time steps after the stop repeat the converged mesh
        (the time range stays 0..Iterations).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="StepLimit" command="SetStepLimit" number_of_elements="1"
                            default_values="0.3" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.001" max="1"/>
        <Documentation>Step bound of the image force (default 0.3): in one iteration the image
        moves a vertex by at most this fraction of its mean distance to its neighbours (or of
        the mesh's typical distance, if smaller), so the surfaces advance evenly. Whatever the
        settings, no vertex moves more than 0.8 times its mean distance to its neighbours in
        one iteration, so the model cannot explode.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="CoolingStart" command="SetCoolingStart" number_of_elements="1"
                         default_values="40" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="10000"/>
        <Documentation>Cooling (default 40): from this iteration on the step bound shrinks by 10 %
        per iteration (an annealing schedule), so that every run comes to rest, at the latest
        about 30 iterations later; 0 = never.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CollisionGuard" command="SetCollisionGuard" number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Collision and quality guard (default on): every iteration, a move that
        would make two triangles of the mesh's triangle dual (centroid placement) cross, within a
        structure or between structures, or a triangle's radius ratio fall below Min Radius
        Ratio, is undone (those vertices stay where they were for that iteration), so surfaces
        never pass through each other. Checked against CGAL's exact predicates in the
        tests.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MinRadiusRatio" command="SetMinRadiusRatio"
                            number_of_elements="1" default_values="0.1"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="0.99"/>
        <Documentation>The smallest radius ratio (2 r_in / r_circ, 1 for equilateral) the guard
        lets a triangle of the dual reach (default 0.1); a triangle already below keeps at least
        its ratio.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="CheckpointInterval" command="SetCheckpointInterval"
                         number_of_elements="1" default_values="10" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="10000"/>
        <Documentation>Keep the state every this many iterations (default 10), so that going
        back in time restarts from the nearest checkpoint; memory: about (Iterations /
        Checkpoint Interval + 2) times 48 bytes per vertex.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="BackgroundLabel" command="SetBackgroundLabel"
                            number_of_elements="1" default_values="0" panel_visibility="advanced">
        <Documentation>The background label (default 0): the value of the space around the structures in BoundaryLabels; it has no sub-mesh of its own.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TimestepValues" information_only="1" repeatable="1">
        <TimeStepsInformationHelper/>
        <Documentation>The time steps the filter offers: 0, 1, ..., Iterations (time step k is the mesh after k iterations).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TimeRange" information_only="1">
        <TimeRangeInformationHelper/>
        <Documentation>The time range the filter offers: from 0 (the input mesh) to Iterations.</Documentation>
      </DoubleVectorProperty>
      <OutputPort name="Mesh" index="0"/>
      <OutputPort name="Convergence" index="1"/>
      <OutputPort name="Mesh Statistics" index="2"/>
      <PropertyGroup label="Iterations">
        <Property name="Iterations"/>
        <Property name="Tolerance"/>
        <Property name="StepLimit"/>
        <Property name="CoolingStart"/>
        <Property name="CheckpointInterval"/>
      </PropertyGroup>
      <PropertyGroup label="Collisions">
        <Property name="CollisionGuard"/>
        <Property name="MinRadiusRatio"/>
      </PropertyGroup>
      <PropertyGroup label="Internal force">
        <Property name="Alpha"/>
        <Property name="Rigidity"/>
        <Property name="ShapeMemory"/>
        <Property name="Gamma"/>
      </PropertyGroup>
      <PropertyGroup label="Image force">
        <Property name="Beta"/>
        <Property name="SearchDistance"/>
        <Property name="SearchSamples"/>
        <Property name="EdgePolarity"/>
        <Property name="CaptureRange"/>
        <Property name="EdgePrior"/>
        <Property name="ImageForce"/>
        <Property name="RegionDepth"/>
        <Property name="RegionContrast"/>
        <Property name="ConfirmBand"/>
        <Property name="RegionUpdate"/>
        <Property name="RegionSlide"/>
        <Property name="EdgeContrast"/>
        <Property name="DeadBand"/>
        <Property name="ForceSmoothing"/>
        <Property name="BackgroundLabel"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Multi-Material Meshing"/>
        <!-- The Help page's picture (doc/), written by Plugin/HelpPages.py. -->
        <HelpPicture file="convergence.png"
                     caption="The Convergence output in a Line Chart view: one series per structure, named by its label."/>
      </Hints>
    </SourceProxy>
    <!-- End MultiMaterialSimplexDeformation -->
  </ProxyGroup>
</ServerManagerConfiguration>
