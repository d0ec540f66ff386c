<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <!-- ==================================================================== -->
    <SourceProxy name="MultiMaterialDualContouring"
                 class="vtkMultiMaterialDualContouring"
                 label="Multi-Material Dual Contouring">
      <Documentation
        long_help="Turns a label image into one triangle mesh in which every label's surface is closed, 2-manifold and outward oriented, and every interface is a single set of shared triangles."
        short_help="Watertight, manifold multi-label surfaces.">
        Turns a label image into one triangle mesh: every label's surface is closed, 2-manifold and
        outward, and the interface between two labels is one set of shared triangles. Unlike Contour
        or discrete marching cubes, interfaces are not duplicated and no surface has gaps.

        Input: an image (vtkImageData) with an integer label array, as point data (one label per
        voxel centre) or cell data (one label per voxel), with any origin, spacing and direction.
        A scalar image (for example CT) can be contoured instead with Contour Mode "Iso-Value":
        inside is value &gt;= Iso Value.

        Output: triangles in world coordinates.
        - Cell array BoundaryLabels (2 components): the two labels each triangle separates. The
        background is always component 1, otherwise the smaller label is component 0; the normal
        points from the region of component 0 into that of component 1.
        - The triangles whose BoundaryLabels hold a label L (flipped where L is component 1) form L's
        closed outward surface.
        - Cell array LabelRGB: the atlas colour of each triangle's structure (with label names), shown
        by default with Map Scalars off.
        - Point array NodeTypes: how many labels meet at each vertex (2 on an interface, 3 on a
        junction curve, 4 or more at a junction point).

        Key properties:
        - Labels: the structures to mesh (empty: every label in the image). The label picker lists each
        label's name, voxel count and volume in mm³.
        - Background Label: the label outside every structure.
        - Pad Boundary: closes structures that touch the image border.
        - Label Names File: names and colours for the labels (usually set on the reader).

        Method: dual contouring in which every grid cube that one dual vertex cannot represent
        manifoldly is split into 12 tetrahedra (Rashid, Sultana and Audette, "Watertight and
        2-Manifold Surface Meshes Using Dual Contouring With Tetrahedral Decomposition of Grid
        Cubes", IMR 2016). Material Mesh Check confirms the result: boundary and non-manifold edges
        are always 0.

        Threads and MPI: set VTK_SMP_BACKEND_IN_USE=STDThread before starting ParaView to use all
        cores; the result does not depend on the number of threads. Under mpirun pvbatch the filter
        requests ghost layers and its pieces join without seams: the point array GlobalPointIds and
        the cell array GlobalCellIds (computed from global cube indices) name each vertex and
        triangle the same way in every split, ascending in the one-process order, and the other
        filters of this plugin gather by them.

        Typical pipeline: NIfTI World Reader (the label map, with its Label Names File) → Multi-Material
        Dual Contouring → Multi-Material Surface Smoothing → Material Mesh Check, or Extract Material
        Surfaces for one block per structure.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="any-except-field" number_of_components="1"/>
        <Documentation>An image with a one-component label (or scalar) array.</Documentation>
      </InputProperty>
      <StringVectorProperty name="Scalars" label="Label Array"
                            command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2"
                            animateable="0">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The array to contour: labels (integers; floating-point arrays must
        hold whole numbers) in Labels mode, any scalar in Iso-Value mode. Point data is
        taken as one value per voxel centre, cell data as one value per voxel.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="ContourMode" command="SetContourMode"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Labels"/>
          <Entry value="1" text="Iso-Value"/>
        </EnumerationDomain>
        <Documentation>Labels (default): the array is a label map and every label gets its
        own closed surface. Iso-Value: the array is a scalar field (for example CT in HU) and
        the surface encloses the voxels whose value is at least Iso Value; crossings are
        interpolated linearly, and the output labels are 1 (inside) and 0 (outside).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="IsoValue" command="SetIsoValue"
                            number_of_elements="1" default_values="0">
        <ArrayRangeDomain name="range">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
            <Property name="Scalars" function="ArraySelection"/>
          </RequiredProperties>
        </ArrayRangeDomain>
        <Documentation>In Iso-Value mode, the value (in the array's units) that separates
        inside (value &gt;= Iso Value) from outside.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="ContourMode" value="1"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Labels" command="SetLabel"
                            set_number_command="SetNumberOfLabels"
                            number_of_elements="0" number_of_elements_per_command="1"
                            repeatable="1" use_index="1" panel_widget="mm_label_picker">
        <Documentation>The labels to extract, picked from the list of the input's labels
        (value, name and colour from the label names, voxel count; a search box filters by
        name or value; All / None; Refresh lists the labels again after the input changed).
        Leave empty (the default) to extract every label except the background. Labels not in a non-empty list are treated as
        background, so their neighbours' surfaces still close. Labels that do not occur in
        the image give a warning.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="ContourMode" value="0"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BackgroundLabel" command="SetBackgroundLabel"
                            number_of_elements="1" default_values="0">
        <Documentation>The label of the space around the structures (default 0). It gets no
        surface; triangles between a structure and the background carry it as component 1
        of BoundaryLabels.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="ContourMode" value="0"/>
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="JoinDiagonals" label="Join Diagonal Contacts"
                         command="SetJoinDiagonals" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Decides the ambiguous cases, where voxels of one structure touch only
        along a voxel edge or at a corner. On (default): they are joined into one piece (a thin
        vessel or nucleus drawn with diagonal steps stays connected). Off: they stay separate
        pieces wherever the neighbouring labels allow (face contacts only). Either way every
        surface is closed and 2-manifold; only which voxels connect changes. Labels mode only;
        in Iso-Value mode the interpolated field decides.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="ContourMode" value="0"/>
        </Hints>
      </IntVectorProperty>
      <IntVectorProperty name="PadBoundary" command="SetPadBoundary"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>On (default): the image is treated as surrounded by background, so
        structures touching the image border get closed surfaces there. Off: nothing is
        generated on the border and such surfaces stay open.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="VertexPlacement" command="SetVertexPlacement"
                         number_of_elements="1" default_values="0"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Mass Point"/>
          <Entry value="1" text="QEF (clamped)"/>
        </EnumerationDomain>
        <Documentation>Where each grid cube's vertex goes. Mass Point (default): the mean of
        the points where the cube's edges cross a label boundary. QEF: the point that best
        fits the tangent planes at those crossings (Ju et al. 2002), replaced by the mass
        point when it falls outside the cube. Tetrahedra of split cubes always use their mass
        point. Only positions change, never the topology.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="BoundarySmoothing" command="SetBoundarySmoothing"
                         number_of_elements="1" default_values="0"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Moves the edge crossings off the voxel mid-points according to a
        3x3x3 Gaussian-blurred indicator of each label (Feng's boundary function), which
        softens the staircase a little. Topology, manifoldness and shared interfaces are
        unaffected. Labels mode only. Off by default.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="ContourMode" value="0"/>
        </Hints>
      </IntVectorProperty>
      <StringVectorProperty name="LabelInventory" command="GetLabelInventory"
                            information_only="1">
        <SimpleStringInformationHelper/>
        <Documentation>The input's labels for the label picker: one line per label, value,
        voxel count, name and colour.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="LabelNamesFile" command="SetLabelNamesFile"
                            number_of_elements="1" default_values="" animateable="0">
        <FileListDomain name="files"/>
        <Hints>
          <FileChooser extensions="tsv txt ctbl lut" file_description="Label names (TSV, ITK-SNAP, Slicer colour table, FreeSurfer LUT)"/>
        </Hints>
        <Documentation>Optional label names and colours for the output (empty = pass on those
        of the input, e.g. from the NIfTI World Reader). Formats, recognised from the text: a
        TSV (value, name[, r, g, b]; an optional header row naming the columns), an ITK-SNAP
        label description, a 3D Slicer colour table or a FreeSurfer LUT. They become the field
        arrays LabelValues, LabelNames and LabelColors, passed on by every filter of this
        plugin: Extract Material Surfaces names its blocks by them, Material Mesh Check fills
        its Name column. A file that cannot be parsed is an error naming the
        line.</Documentation>
      </StringVectorProperty>
      <PropertyGroup label="Labels">
        <Property name="Scalars"/>
        <Property name="ContourMode"/>
        <Property name="IsoValue"/>
        <Property name="Labels"/>
        <Property name="BackgroundLabel"/>
        <Property name="JoinDiagonals"/>
        <Property name="LabelNamesFile"/>
      </PropertyGroup>
      <PropertyGroup label="Surface">
        <Property name="PadBoundary"/>
        <Property name="VertexPlacement"/>
        <Property name="BoundarySmoothing"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Multi-Material Meshing"/>
        <!-- A filter made in Python before its input ran gets the array the GUI would pick. -->
        <InitializationHelper class="vtkSMInputArrayInitializationHelper" property="Scalars"/>
        <!-- The Help page's picture (doc/), written by Plugin/HelpPages.py. -->
        <HelpPicture file="cit168.png"
                     caption="The CIT168 sample's 16 deep-brain structures, contoured and smoothed, in their atlas colours."/>
        <RepresentationType view="RenderView" type="Surface With Edges"/>
      </Hints>
    </SourceProxy>
    <!-- End MultiMaterialDualContouring -->
  </ProxyGroup>
</ServerManagerConfiguration>
