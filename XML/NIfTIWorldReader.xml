<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <!-- ==================================================================== -->
    <SourceProxy name="NIfTIWorldReader" class="vtkNIfTIWorldReader" label="NIfTI World Reader">
      <Documentation
        long_help="Reads a NIfTI image (.nii, .nii.gz) at its true world position: origin, spacing and direction from the header's sform (else qform)."
        short_help="NIfTI image in world coordinates.">
        Reads a NIfTI image (.nii, .nii.gz, .hdr/.img) where its header places it in the world, with
        label names and colours.

        Why: ParaView's own NIfTI reader puts every image at the origin with axis-aligned axes and
        ignores the header's placement, so a cropped atlas and its template do not overlap. This reader
        applies the header's sform (when its code is non-zero), else its qform, else only the voxel sizes
        (pixdim). Label maps and images of the same subject or template therefore overlap as loaded,
        whatever their crops.

        Output: an image with the header's world origin, spacing and direction matrix, in NIfTI's RAS+
        world (+x right, +y anterior, +z superior; the file's units, usually mm).
        - The point array holds the first volume of a 4D file.
        - An sform with shear cannot be represented by an image grid: its axes are made orthogonal with
        a warning giving the largest position error.
        - With label names: the field arrays LabelValues, LabelNames and LabelColors, which every filter
        of this plugin passes on (Extract Material Surfaces names its blocks by them, Material Mesh Check
        fills its Name column, the contouring writes LabelRGB).
        - A corrupt or truncated file is refused with a message naming the bad header field.

        Key properties:
        - Label Names File: names and colours (.tsv, .txt, .ctbl, .label, .lut or a FreeSurfer LUT).
        Left empty, a file beside the image with the same stem (or FreeSurferColorLUT.txt) is used, and
        the reader says which.
        - Apply Rescale: a header scl_slope other than 0 or 1, or a non-zero scl_inter, converts the
        values to float (value = slope x stored + intercept; CT in HU).

        Typical pipeline: open CIT168_maxprob_thr25_on_T1w_grid.nii.gz (with labels.tsv) and the T1w
        template, then apply Multi-Material Dual Contouring to the label map.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
                            animateable="0" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The .nii or .nii.gz file to read (NIfTI-1 or NIfTI-2; a .hdr/.img pair also works).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="LabelNamesFile" command="SetLabelNamesFile"
                            number_of_elements="1" default_values="" animateable="0">
        <FileListDomain name="files"/>
        <Hints>
          <FileChooser extensions="tsv txt ctbl lut" file_description="Label names (TSV, ITK-SNAP, Slicer colour table, FreeSurfer LUT)"/>
        </Hints>
        <Documentation>Optional label names and colours. Empty (default): a description
        beside the image is used if there is one (the image's name with .tsv, .txt, .ctbl,
        .label or .lut instead of .nii/.nii.gz, then FreeSurferColorLUT.txt in its folder), and
        the reader says in the Output Messages which file it read. Formats, recognised
        from the text: a TSV (value, name[, r, g, b]; an optional header row naming the
        columns, other columns ignored), an ITK-SNAP label description (IDX R G B A VIS MSH
        "LABEL"), a 3D Slicer colour table or a FreeSurfer LUT (value name r g b a). Lines
        starting with # are comments. A file that cannot be parsed is an error naming the
        line, and the output is empty.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="ApplyRescale" command="SetApplyRescale" number_of_elements="1"
                         default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Apply the header's scl_slope and scl_inter (default on). When they
        change the values (slope not 0 or 1, or intercept not 0) the output is float. Label
        maps normally have slope 1 and are unaffected.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="ArrayName" command="SetArrayName" number_of_elements="1"
                            default_values="" panel_visibility="advanced">
        <Documentation>The name of the output point array. Empty (the default): Labels when
        the image has label names (a Label Names File, or one found beside the image), else
        Intensity. A scalar image shows best as a Slice with the Grayscale colour preset
        (Color Map Editor, Choose Preset).</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="nii nii.gz"
                       file_description="NIfTI image, world placement (sform/qform)"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
