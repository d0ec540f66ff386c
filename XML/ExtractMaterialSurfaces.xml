<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <!-- ==================================================================== -->
    <SourceProxy name="ExtractMaterialSurfaces" class="vtkExtractMaterialSurfaces"
                 label="Extract Material Surfaces">
      <Documentation
        long_help="Splits a multi-material mesh into one closed, outward-oriented surface per label, one block each."
        short_help="One closed surface per label.">
        Splits a multi-material mesh into one closed, outward surface per label, each in its own block.

        Input: a triangle mesh with the 2-component cell array BoundaryLabels (for example the output
        of Multi-Material Dual Contouring), or a simplex mesh (the output of Triangles To Simplex Mesh,
        with BoundaryLabels per point).

        Output: a multiblock dataset with one block per chosen label, named after the label ("Label
        31", or its name when the input carries label names).
        - Block L holds every triangle that borders L, flipped where needed so all normals point out of
        L; its BoundaryLabels are reordered to (L, neighbour). Shared interface triangles appear in
        both neighbours' blocks, with opposite orientations. Point arrays (such as NodeTypes) are
        carried over.
        - For a simplex mesh, block L holds the faces of L's sub-mesh, wound outward from L, with their
        FaceLabels reordered to (L, neighbour); each block is a pure 2-simplex mesh.
        - With label names, each block carries its atlas colour: the field array LabelColor and the
        cell array LabelRGB (bytes).

        Key properties:
        - Labels: the labels to extract (empty: all but the background).
        - Background Label: the label that gets no block.

        Typical pipeline: Multi-Material Dual Contouring → Extract Material Surfaces; colour by block
        (or by LabelRGB with Map Scalars off) to see each structure, and save each block as its own
        closed surface.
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
      <DoubleVectorProperty name="Labels" command="SetLabel"
                            set_number_command="SetNumberOfLabels"
                            number_of_elements="0" number_of_elements_per_command="1"
                            repeatable="1" use_index="1" panel_widget="mm_label_picker">
        <Documentation>The labels to extract, one block each, picked from the list of the
        input's labels (value, name and colour from the label names, the triangles or vertices
        of each label; search box, All / None, Refresh). Leave empty (the default) for every
        label present except the background.</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="LabelInventory" command="GetLabelInventory"
                            information_only="1">
        <SimpleStringInformationHelper/>
        <Documentation>The input's labels for the label picker: one line per label, value,
        triangle (or vertex) count, name and colour.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="BackgroundLabel" command="SetBackgroundLabel"
                            number_of_elements="1" default_values="0">
        <Documentation>The background label (default 0); it gets no block.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Multi-Material Meshing"/>
      </Hints>
    </SourceProxy>
    <!-- End ExtractMaterialSurfaces -->
  </ProxyGroup>
</ServerManagerConfiguration>
