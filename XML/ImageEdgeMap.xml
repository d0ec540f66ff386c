<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <!-- ==================================================================== -->
    <SourceProxy name="ImageEdgeMap" class="vtkImageEdgeMap" label="Image Edge Map">
      <Documentation
        long_help="Edge-preserving anisotropic diffusion of an image, then its gradient vector and magnitude in world units: the edge map that simplex deformation follows."
        short_help="Anisotropic diffusion, then gradient and its magnitude.">
        Computes the edges a deformation is pulled toward: the gradient of an edge-preserving smoothed
        copy of the image.

        Input: an image with a one-component point array (a T1w MR, a CT in HU; any origin, spacing and
        direction; NaN is refused).

        Output: the same grid with the point arrays
        - EdgeMagnitude: the gradient magnitude, in intensity units per world unit (the active scalars);
        - EdgeGradient: the 3-component gradient vector in world coordinates, toward brighter values;
        - Diffused: the smoothed image (with Keep Diffused).
        The input's arrays are passed through.

        Method: edge-preserving anisotropic diffusion (VTK's vtkImageAnisotropicDiffusion3D over the 26
        neighbours of each voxel; ParaView has no other proxy for it): at each iteration every voxel
        moves by Diffusion Factor times its differences to the neighbours whose difference is below
        Diffusion Threshold, so noise inside a structure is averaged while steps larger than the
        threshold (the edges) are kept. Then central differences (one-sided at the border) give the
        gradient, expressed in world coordinates using the image's spacing and direction matrix.

        Key properties:
        - Diffusion Threshold: differences above it are edges and are kept.
        - Diffusion Iterations and Diffusion Factor: how much the image is smoothed.

        Typical pipeline: NIfTI World Reader (the template) → Image Edge Map → the Image input of
        Multi-Material Simplex Deformation; or look at EdgeMagnitude to see what the deformation will see.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="1"/>
        <Documentation>An image with a one-component point array.</Documentation>
      </InputProperty>
      <StringVectorProperty name="Scalars" label="Image Array" command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2" animateable="0">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The intensity array to process: a one-component point array of the input image (a T1w MR, a CT in HU).</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="DiffusionFactor" command="SetDiffusionFactor"
                            number_of_elements="1" default_values="0.2">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>The fraction of each neighbour difference applied per iteration
        (default 0.2, the value of the original method). Larger is faster and, above about
        0.5, can overshoot.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DiffusionThreshold" command="SetDiffusionThreshold"
                            number_of_elements="1" default_values="50">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Intensity differences at or above this value are edges and are not
        diffused across (default 50, in the image's intensity units: for CT in HU, for MR in
        its arbitrary units; set it between the noise level and the contrast of the
        boundaries you want to keep).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="DiffusionIterations" command="SetDiffusionIterations"
                         number_of_elements="1" default_values="4">
        <IntRangeDomain name="range" min="0" max="100"/>
        <Documentation>Diffusion iterations (default 4); 0 takes the gradient of the raw
        image.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="KeepDiffused" command="SetKeepDiffused" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Also output the diffused image as the point array Diffused (default
        off; it costs 8 bytes per voxel).</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Multi-Material Meshing"/>
        <!-- A filter made in Python before its input ran gets the array the GUI would pick. -->
        <InitializationHelper class="vtkSMInputArrayInitializationHelper" property="Scalars"/>
      </Hints>
    </SourceProxy>
    <!-- End ImageEdgeMap -->
  </ProxyGroup>
</ServerManagerConfiguration>
