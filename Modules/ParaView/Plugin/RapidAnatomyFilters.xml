<ServerManagerConfiguration>
  <!-- The pipeline's filters, in the paper's order: segmentation (section 3), contours and
       surface (section 4), simplification, remeshing and quality (section 5). Defaults are the
       classes' own, except where a class leaves the choice to its caller (said below). -->
  <ProxyGroup name="filters">

    <!-- ============================ Segmentation (section 3) ============================ -->
    <SourceProxy name="RAMixtureOfGaussiansSegmentation"
                 class="vtkRAMixtureOfGaussiansSegmentation"
                 label="RA Mixture Of Gaussians Segmentation">
      <Documentation long_help="Initial organ segmentation from a CT and a seed point."
                     short_help="CT + seed to an initial organ label map.">
        Fits a mixture of Gaussians to the intensities around the seed, keeps the voxels whose
        posterior for the seed's component is at least MinimumPosterior inside the intensity
        window, keeps the part connected to the seed, and cleans it with an opening (grown while
        the result exceeds MaximumVolume, which cuts leaks into neighbours), a closing and hole
        filling. Output: a uint8 label map on the CT's grid (1 = organ). The defaults suit a
        contrast-enhanced liver; the preset table (Resources/organ-presets.json) lists the
        values for other organs.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="1" />
        <Documentation>The CT, in Hounsfield units.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="SeedPoint" command="SetSeedPoint" number_of_elements="3"
                            default_values="0 0 0">
        <Documentation>A point inside the organ, patient LPS mm.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LowerIntensity" command="SetLowerIntensity"
                            number_of_elements="1" default_values="-60">
        <Documentation>Lowest organ intensity, HU.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="UpperIntensity" command="SetUpperIntensity"
                            number_of_elements="1" default_values="250">
        <Documentation>Highest organ intensity, HU.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SmoothingSigma" command="SetSmoothingSigma"
                            number_of_elements="1" default_values="1.5">
        <DoubleRangeDomain name="range" min="0" max="20" />
        <Documentation>Gaussian smoothing of the CT before the fit, mm.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SamplingRadius" command="SetSamplingRadius"
                            number_of_elements="1" default_values="50">
        <DoubleRangeDomain name="range" min="1" max="1000" />
        <Documentation>Radius of the ball around the seed whose intensities are fitted, mm.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfComponents" command="SetNumberOfComponents"
                         number_of_elements="1" default_values="3">
        <IntRangeDomain name="range" min="2" max="8" />
        <Documentation>Gaussians in the mixture.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MinimumPosterior" command="SetMinimumPosterior"
                            number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>Posterior of the organ's component a voxel needs to be kept.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="OpeningRadius" command="SetOpeningRadius"
                            number_of_elements="1" default_values="4">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>Radius of the opening, mm (grown up to 3 times against leaks).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ClosingRadius" command="SetClosingRadius"
                            number_of_elements="1" default_values="4">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>Radius of the closing, mm.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumVolume" command="SetMaximumVolume"
                            number_of_elements="1" default_values="5000">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Largest plausible organ volume, ml; bounds the working box too.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SegmentedVolume" command="GetSegmentedVolume"
                            information_only="1">
        <SimpleDoubleInformationHelper />
        <Documentation>After an update: the organ's volume, ml.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="OrganMean" command="GetOrganMean" information_only="1">
        <SimpleDoubleInformationHelper />
        <Documentation>After an update: mean of the organ's Gaussian, HU.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="RapidAnatomy" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="RAPropagationLearningSegmentation"
                 class="vtkRAPropagationLearningSegmentation"
                 label="RA Propagation Learning Segmentation">
      <Documentation long_help="Slice-by-slice SVM segmentation with propagation learning."
                     short_help="CT + initial segmentation to organ labels and contours.">
        Paper section 3, first method. On the seed's slice an SVM (RBF kernel) learns the organ
        from the initial segmentation's region (intensity, local mean and deviation, gradient
        magnitude); every other slice takes its neighbour's result as region of interest and
        sampling zone, is re-sampled, re-trained and classified, outward both ways until a
        slice's region is smaller than MinimumSliceArea. Edited contours (optional third input)
        replace their slices and propagation restarts from them. Outputs: the label map (uint8,
        1 = organ) and its planar contours.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <Documentation>The CT, in Hounsfield units.</Documentation>
      </InputProperty>
      <InputProperty name="InitialSegmentation" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <Documentation>
          A label map on the CT's grid (e.g. RA Mixture Of Gaussians Segmentation): its part
          holding the seed on the seed's slice starts the propagation.
        </Documentation>
      </InputProperty>
      <InputProperty name="EditedContours" command="SetInputConnection" port_index="2">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>Optional: closed planar contours (patient mm) that replace their slices.</Documentation>
        <Hints>
          <Optional />
        </Hints>
      </InputProperty>
      <DoubleVectorProperty name="SeedPoint" command="SetSeedPoint" number_of_elements="3"
                            default_values="0 0 0">
        <Documentation>A point inside the organ, patient LPS mm: its slice starts.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LowerIntensity" command="SetLowerIntensity"
                            number_of_elements="1" default_values="-60">
        <Documentation>Lowest organ intensity, HU.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="UpperIntensity" command="SetUpperIntensity"
                            number_of_elements="1" default_values="250">
        <Documentation>Highest organ intensity, HU.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SmoothingSigma" command="SetSmoothingSigma"
                            number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0" max="20" />
        <Documentation>Gaussian smoothing of each slice before classification, mm.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumBoundaryShift" command="SetMaximumBoundaryShift"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1000" />
        <Documentation>
          How far the boundary may move from one slice to the next, mm; 0 (default): the slice
          gap times the tangent of MaximumWallTilt.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumWallTilt" command="SetMaximumWallTilt"
                            number_of_elements="1" default_values="60">
        <DoubleRangeDomain name="range" min="1" max="89" />
        <Documentation>
          How far from the scan axis the organ's walls may lean, degrees (the liver preset: 80).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumSliceArea" command="SetMinimumSliceArea"
                            number_of_elements="1" default_values="20">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Stopping rule: the organ ends at the first slice with less area, mm².</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumSamplesPerClass" command="SetMaximumSamplesPerClass"
                         number_of_elements="1" default_values="400">
        <IntRangeDomain name="range" min="10" max="100000" />
        <Documentation>Training voxels per class and slice.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SVMC" command="SetSVMC" number_of_elements="1"
                            default_values="2" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1e-6" max="1e6" />
        <Documentation>The SVM's C.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SVMGamma" command="SetSVMGamma" number_of_elements="1"
                            default_values="0.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1e-6" max="1e6" />
        <Documentation>The RBF kernel's gamma (features in units of the organ's spread).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumSeedAgreement" command="SetMinimumSeedAgreement"
                            number_of_elements="1" default_values="0.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>A part of a slice's region is kept only if the seed slice's SVM takes at least this fraction of it for organ (stops drift into a neighbour that looks like the organ's edge); 0 keeps every part.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SmoothAcrossSlices" command="SetSmoothAcrossSlices"
                         number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Smooth the label map by a one-voxel Gaussian after propagation (each slice is decided on its own, so its boundary jitters from slice to slice); edited slices stay as drawn.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="FirstSlice" command="GetFirstSlice" information_only="1">
        <SimpleIntInformationHelper />
        <Documentation>After an update: the first slice with organ.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="LastSlice" command="GetLastSlice" information_only="1">
        <SimpleIntInformationHelper />
        <Documentation>After an update: the last slice with organ.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SegmentedVolume" command="GetSegmentedVolume"
                            information_only="1">
        <SimpleDoubleInformationHelper />
        <Documentation>After an update: the organ's volume, ml.</Documentation>
      </DoubleVectorProperty>
      <OutputPort name="Labels" index="0" />
      <OutputPort name="Contours" index="1" />
      <Hints>
        <ShowInMenu category="RapidAnatomy" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="RAFlippingFreeDeformationSegmentation"
                 class="vtkRAFlippingFreeDeformationSegmentation"
                 label="RA Flipping Free Deformation Segmentation">
      <Documentation long_help="Laplacian mesh deformation toward the organ boundary, without flips."
                     short_help="CT + initial segmentation to a deformed closed surface and labels.">
        Paper section 3, second method. The initial segmentation's surface is deformed toward the
        organ boundary found along its normals, minimising Stiffness |L x|² plus the distance to
        the targets (sparse LDLᵀ); moves that would turn a triangle over are halved and
        intersecting regions held, so the surface never flips or self-intersects. Outputs: the
        label map (uint8, 1 = organ) and the closed surface.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <Documentation>The CT, in Hounsfield units.</Documentation>
      </InputProperty>
      <InputProperty name="InitialSegmentation" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <Documentation>The start: a label map on the CT's grid (mixture of Gaussians).</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="SmoothingSigma" command="SetSmoothingSigma"
                            number_of_elements="1" default_values="2">
        <DoubleRangeDomain name="range" min="0" max="20" />
        <Documentation>Gaussian smoothing of the CT before the boundary search, mm.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TargetEdgeLength" command="SetTargetEdgeLength"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>Mean edge length of the deformed mesh, mm; 0: twice the largest voxel size.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SearchDistance" command="SetSearchDistance"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>How far along its normal a vertex looks for the boundary, mm; 0: twice the largest voxel size.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="IntensityTolerance" command="SetIntensityTolerance"
                            number_of_elements="1" default_values="3.5">
        <DoubleRangeDomain name="range" min="0.1" max="10" />
        <Documentation>Organ voxels lie within this many robust deviations of its mean.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Stiffness" command="SetStiffness" number_of_elements="1"
                            default_values="64">
        <DoubleRangeDomain name="range" min="0" max="1000" />
        <Documentation>Weight of the Laplacian smoothness term.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumIterations" command="SetMaximumIterations"
                         number_of_elements="1" default_values="60">
        <IntRangeDomain name="range" min="0" max="10000" />
        <Documentation>Deformation steps at most.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="LowerIntensity" command="SetLowerIntensity"
                            number_of_elements="1" default_values="-60">
        <Documentation>Lowest organ intensity, HU.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="UpperIntensity" command="SetUpperIntensity"
                            number_of_elements="1" default_values="250">
        <Documentation>Highest organ intensity, HU.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Iterations" command="GetIterations" information_only="1">
        <SimpleIntInformationHelper />
        <Documentation>After an update: the steps taken.</Documentation>
      </IntVectorProperty>
      <IdTypeVectorProperty name="AvoidedFlips" command="GetAvoidedFlips" information_only="1">
        <SimpleIdTypeInformationHelper />
        <Documentation>After an update: vertex moves reduced to keep triangles from turning over.</Documentation>
      </IdTypeVectorProperty>
      <DoubleVectorProperty name="SegmentedVolume" command="GetSegmentedVolume"
                            information_only="1">
        <SimpleDoubleInformationHelper />
        <Documentation>After an update: the organ's volume, ml.</Documentation>
      </DoubleVectorProperty>
      <OutputPort name="Labels" index="0" />
      <OutputPort name="Surface" index="1" />
      <Hints>
        <ShowInMenu category="RapidAnatomy" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="RAContoursToLabelMap" class="vtkRAContoursToLabelMap"
                 label="RA Contours To Label Map">
      <Documentation long_help="Planar contours back into a label map on an image's grid."
                     short_help="Contours + reference image to a label map.">
        Every slice a contour lies on loses its voxels of Label and gets Label where a voxel's
        centre is inside an odd number of that slice's loops (holes stay holes); slices listed
        in the contours' field data "ClearedSlices" lose their voxels of Label. The correction
        step of contour editing (paper section 3).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <Documentation>The label map to correct: its grid, other slices and other labels are kept.</Documentation>
      </InputProperty>
      <InputProperty name="Contours" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>Closed planar contours, patient mm.</Documentation>
      </InputProperty>
      <IntVectorProperty name="Label" command="SetLabel" number_of_elements="1"
                         default_values="1">
        <Documentation>Value written inside the contours.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="RapidAnatomy" />
      </Hints>
    </SourceProxy>

    <!-- ==================== Contours and surface reconstruction (section 4) =================== -->
    <SourceProxy name="RALabelMapToContours" class="vtkRALabelMapToContours"
                 label="RA Label Map To Contours">
      <Documentation long_help="One label of a label map to the closed planar contours of every slice."
                     short_help="Label map to planar contours.">
        For every slice along the image's third axis: the label's mask, smoothed by
        SmoothingSigma pixels so that contours are sub-voxel, and its 0.5 iso-line by oriented
        marching squares. Output: closed polylines in patient mm (outer loops counter-clockwise,
        holes clockwise, seen from the field data "SliceNormal") with cell data "SliceIndex" and
        "SlicePosition". An empty label map, or a label that does not occur, is an error.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <Documentation>An integer label map (its active scalars).</Documentation>
      </InputProperty>
      <IntVectorProperty name="Label" command="SetLabel" number_of_elements="1"
                         default_values="1">
        <Documentation>The label whose contours are extracted.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SmoothingSigma" command="SetSmoothingSigma"
                            number_of_elements="1" default_values="0.7">
        <DoubleRangeDomain name="range" min="0" max="5" />
        <Documentation>In-plane Gaussian smoothing of the mask, pixels (0: staircase contours).</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="RapidAnatomy" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="RAPlanarContoursToSurface" class="vtkRAPlanarContoursToSurface"
                 label="RA Planar Contours To Surface">
      <Documentation long_help="Closed planar contours on parallel slices to one watertight surface."
                     short_help="Planar contours to a watertight surface.">
        Paper section 4: nesting and orientation, re-spacing to PointSpacing, pruning of spikes
        and noise, contact points between slices, proximity matching by votes and scores,
        advancing-rule stitching, constrained Delaunay triangulation of the remaining regions
        with chordal-axis points and elevation, caps. The output is closed, 2-manifold,
        outward-oriented and free of self-intersections; each slice's cross-section is its input
        contour.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>Closed polylines slice by slice, patient mm (label-map contours or an RTSTRUCT ROI).</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="PointSpacing" command="SetPointSpacing" number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>Distance between re-spaced contour points, mm; 0: the contours' median edge length.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SliceTolerance" command="SetSliceTolerance"
                            number_of_elements="1" default_values="0.01"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1e-6" max="10" />
        <Documentation>Contours closer than this along the normal are one slice, mm.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SpikeAngle" command="SetSpikeAngle" number_of_elements="1"
                            default_values="12">
        <DoubleRangeDomain name="range" min="0" max="60" />
        <Documentation>Pruning: vertices with a sharper interior angle are spikes, degrees.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumContourArea" command="SetMinimumContourArea"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1e6" />
        <Documentation>Pruning: smaller contours are noise, mm²; 0: PointSpacing² / 4.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SingleSliceThickness" command="SetSingleSliceThickness"
                            number_of_elements="1" default_values="0"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>Slab thickness of a single-slice input, mm; 0: twice PointSpacing.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MatchDistanceFactor" command="SetMatchDistanceFactor"
                            number_of_elements="1" default_values="3"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>T_dist: a pair of points votes within this many PointSpacings.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MatchAngle" command="SetMatchAngle" number_of_elements="1"
                            default_values="45" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="180" />
        <Documentation>T_angle: largest edge-direction difference of a voting pair, degrees.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MinimumVotes" command="SetMinimumVotes" number_of_elements="1"
                         default_values="4" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="1000" />
        <Documentation>V_min: votes a point needs to be matched.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MinimumScore" command="SetMinimumScore" number_of_elements="1"
                            default_values="20" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1e9" />
        <Documentation>S_min: score (sum of 1 / (d + 0.01)) a point needs to be matched.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="AdvancingRule" command="SetAdvancingRule" number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Stitch matched regions with the advancing rule (off: every region by CDT).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="StitchedRegions" command="GetStitchedRegions"
                         information_only="1">
        <SimpleIntInformationHelper />
        <Documentation>After an update: slice-pair regions stitched by the advancing rule.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="OtherRegions" command="GetOtherRegions" information_only="1">
        <SimpleIntInformationHelper />
        <Documentation>After an update: regions triangulated by CDT, chordal axis and elevation.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="RapidAnatomy" />
      </Hints>
    </SourceProxy>

    <!-- ========================== Mesh processing (section 5) ========================== -->
    <SourceProxy name="RAQuadricSimplification" class="vtkRAQuadricSimplification"
                 label="RA Quadric Simplification">
      <Documentation long_help="Quadric-error edge collapse that keeps the mesh 2-manifold and unfolded."
                     short_help="Manifold-preserving quadric simplification.">
        Paper section 5.1 (Garland and Heckbert): edges collapsed cheapest first to the point of
        least quadric error, only when the link condition holds (2-manifold, genus kept), no
        normal turns by more than MaximumNormalChange and no triangle starts to intersect
        another. Stops at TargetNumberOfFaces, TargetReduction or MaximumError, whichever comes
        first. ParaView's default asks for a 90% reduction (the class leaves the target to its
        caller).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>A manifold, consistently oriented triangle mesh.</Documentation>
      </InputProperty>
      <IdTypeVectorProperty name="TargetNumberOfFaces" command="SetTargetNumberOfFaces"
                            number_of_elements="1" default_values="0">
        <Documentation>Faces to stop at; 0: not used.</Documentation>
      </IdTypeVectorProperty>
      <DoubleVectorProperty name="TargetReduction" command="SetTargetReduction"
                            number_of_elements="1" default_values="0.9">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>Fraction of the input's faces to remove; 0: not used.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumError" command="SetMaximumError" number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Error bound, mm (RMS distance of a new vertex to its planes); 0: not used.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumNormalChange" command="SetMaximumNormalChange"
                            number_of_elements="1" default_values="60"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1" max="179" />
        <Documentation>Largest turn of a triangle's normal a collapse may cause, degrees.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="PreventSelfIntersections" command="SetPreventSelfIntersections"
                         number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Refuse collapses whose triangles would intersect others.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PreserveBoundary" command="SetPreserveBoundary"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Hold the boundary edges of open meshes.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PreserveFeatures" command="SetPreserveFeatures"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Hold edges sharper than FeatureAngle.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="FeatureAngle" command="SetFeatureAngle" number_of_elements="1"
                            default_values="60">
        <DoubleRangeDomain name="range" min="0" max="180" />
        <Documentation>Dihedral angle above which an edge is a feature, degrees.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="PreserveFeatures" value="1" />
        </Hints>
      </DoubleVectorProperty>
      <IdTypeVectorProperty name="NumberOfOutputFaces" command="GetNumberOfOutputFaces"
                            information_only="1">
        <SimpleIdTypeInformationHelper />
        <Documentation>After an update: the output's faces.</Documentation>
      </IdTypeVectorProperty>
      <DoubleVectorProperty name="LargestError" command="GetLargestError" information_only="1">
        <SimpleDoubleInformationHelper />
        <Documentation>After an update: the largest error of a kept collapse, mm.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="RapidAnatomy" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="RAAdvancingFrontRemeshing" class="vtkRAAdvancingFrontRemeshing"
                 label="RA Advancing Front Remeshing">
      <Documentation long_help="Advancing-front remeshing over a Bézier virtual geometry."
                     short_help="Closed surface to well-shaped triangles of a target size.">
        Paper section 5.2: one quartic Bézier patch per input triangle makes a smooth virtual
        geometry; an advancing front grows triangles of TargetEdgeLength with every new point
        on it; edge splits, collapses, flips and tangential smoothing on the virtual geometry
        then work toward every angle within [MinimumAngle, MaximumAngle].
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>A closed, 2-manifold, consistently oriented triangle mesh.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="TargetEdgeLength" command="SetTargetEdgeLength"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Edge length to aim at, mm; 0: from TargetNumberOfFaces, else the input's mean edge.</Documentation>
      </DoubleVectorProperty>
      <IdTypeVectorProperty name="TargetNumberOfFaces" command="SetTargetNumberOfFaces"
                            number_of_elements="1" default_values="0">
        <Documentation>Face count to aim at when TargetEdgeLength is 0; 0: not used.</Documentation>
      </IdTypeVectorProperty>
      <DoubleVectorProperty name="MinimumAngle" command="SetMinimumAngle" number_of_elements="1"
                            default_values="30">
        <DoubleRangeDomain name="range" min="0" max="60" />
        <Documentation>Smallest triangle angle the improvement works toward, degrees.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumAngle" command="SetMaximumAngle" number_of_elements="1"
                            default_values="120">
        <DoubleRangeDomain name="range" min="60" max="180" />
        <Documentation>Largest triangle angle the improvement works toward, degrees.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="GradeByCurvature" command="SetGradeByCurvature"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Shorter edges where the surface curves (down to MinimumEdgeLengthRatio of the target), so tubes, fins and rims thinner than an edge are gone round rather than cut across; a part whose graded mesh falls short of the angle bounds is remeshed with uniform edges instead.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MaximumEdgeTurn" command="SetMaximumEdgeTurn"
                            number_of_elements="1" default_values="45" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1" max="90" />
        <Documentation>With GradeByCurvature: how far the surface's normal may turn along one edge, degrees.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumEdgeLengthRatio" command="SetMinimumEdgeLengthRatio"
                            number_of_elements="1" default_values="0.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.05" max="1" />
        <Documentation>With GradeByCurvature: the shortest edge asked, as a fraction of the target edge length.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ImprovementIterations" command="SetImprovementIterations"
                         number_of_elements="1" default_values="6" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="100" />
        <Documentation>Rounds of length, valence and smoothing improvement.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="EffectiveEdgeLength" command="GetEffectiveEdgeLength"
                            information_only="1">
        <SimpleDoubleInformationHelper />
        <Documentation>After an update: the edge length used, mm.</Documentation>
      </DoubleVectorProperty>
      <IdTypeVectorProperty name="RemainingBadTriangles" command="GetRemainingBadTriangles"
                            information_only="1">
        <SimpleIdTypeInformationHelper />
        <Documentation>After an update: triangles left outside the angle bounds.</Documentation>
      </IdTypeVectorProperty>
      <IdTypeVectorProperty name="RemainingSelfIntersections"
                            command="GetRemainingSelfIntersections" information_only="1">
        <SimpleIdTypeInformationHelper />
        <Documentation>After an update: pairs of output triangles that cut through each other (0 unless the input had some).</Documentation>
      </IdTypeVectorProperty>
      <IntVectorProperty name="FinerParts" command="GetFinerParts" information_only="1">
        <SimpleIntInformationHelper />
        <Documentation>After an update: parts whose fronts failed and whose mesh comes from a try at half the edge length (more faces than asked).</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="RapidAnatomy" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="RASurfaceFairing" class="vtkRASurfaceFairing" label="RA Surface Fairing">
      <Documentation long_help="Fairs a closed mesh within a distance bound, keeping its angles: no slice terraces."
                     short_help="Bounded fairing that removes slice terraces.">
        Taubin's lambda|mu smoothing with every vertex kept within MaximumDisplacement of where it
        started (half the slice gap removes the terraces of surfaces built from contours without
        leaving the data), no move that takes a triangle outside [MinimumAngle, MaximumAngle] or
        folds it, the volume restored, and vertices around triangles that came to cross put back.
        With the label map the surface came from, vertices next to other organs hold still.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>A closed, manifold, oriented triangle mesh (RA Advancing Front Remeshing's).</Documentation>
      </InputProperty>
      <InputProperty name="LabelMap" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <Documentation>Optional: the label map the surface was built from.</Documentation>
        <Hints>
          <Optional />
        </Hints>
      </InputProperty>
      <IntVectorProperty name="Label" command="SetLabel" number_of_elements="1" default_values="1">
        <Documentation>The surface's own label in the label map.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MaximumDisplacement" command="SetMaximumDisplacement"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>How far a vertex may end from where it started, mm (half the slice gap); 0: no fairing.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfIterations" command="SetNumberOfIterations"
                         number_of_elements="1" default_values="40">
        <IntRangeDomain name="range" min="0" max="10000" />
        <Documentation>Pairs of lambda|mu steps.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MinimumAngle" command="SetMinimumAngle" number_of_elements="1"
                            default_values="30" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="60" />
        <Documentation>No move may take a triangle's smallest angle below this, degrees.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumAngle" command="SetMaximumAngle" number_of_elements="1"
                            default_values="120" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="60" max="180" />
        <Documentation>No move may take a triangle's largest angle above this, degrees.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="PreserveVolume" command="SetPreserveVolume" number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Restore the enclosed volume after smoothing.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="HoldContacts" command="SetHoldContacts" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>With the label map: vertices near another organ's voxels keep their place,
          rather than only never moving into those voxels.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="RoughnessBefore" command="GetRoughnessBefore" information_only="1">
        <SimpleDoubleInformationHelper />
        <Documentation>After an update: mean angle between neighbouring faces' normals before, degrees.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RoughnessAfter" command="GetRoughnessAfter" information_only="1">
        <SimpleDoubleInformationHelper />
        <Documentation>After an update: the same, after fairing.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LargestDisplacement" command="GetLargestDisplacement"
                            information_only="1">
        <SimpleDoubleInformationHelper />
        <Documentation>After an update: the largest distance a vertex moved, mm.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="RapidAnatomy" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="RAMeshQuality" class="vtkRAMeshQuality" label="RA Mesh Quality">
      <Documentation long_help="Angles, validity and distance of a triangle mesh (paper Table 1)."
                     short_help="Triangle angles, watertightness, self-intersections, distance.">
        The input with cell data MinAngle, MaxAngle and AspectRatio, and as field data the
        summary: angle range and histogram, watertight, manifold, consistently oriented,
        self-intersections (CGAL), components, genus, volume, area, and with a Reference mesh the
        symmetric mean and Hausdorff distances (mm).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>A triangle mesh.</Documentation>
      </InputProperty>
      <InputProperty name="Reference" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>Optional: a mesh to measure the distance to.</Documentation>
        <Hints>
          <Optional />
        </Hints>
      </InputProperty>
      <IntVectorProperty name="ComputeSelfIntersections" command="SetComputeSelfIntersections"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Count self-intersecting face pairs (the costly part).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SelfIntersectionTest" command="SetSelfIntersectionTest"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="CGAL" />
          <Entry value="1" text="Grid (the mesh-processing kernel's exact test)" />
        </EnumerationDomain>
        <Documentation>How self-intersections are counted: CGAL's Polygon_mesh_processing, or the kernel's exact grid test (the same pairs, faster on reconstructions).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MinimumAngle" command="GetMinimumAngle" information_only="1">
        <SimpleDoubleInformationHelper />
        <Documentation>After an update: the smallest triangle angle, degrees.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumAngle" command="GetMaximumAngle" information_only="1">
        <SimpleDoubleInformationHelper />
        <Documentation>After an update: the largest triangle angle, degrees.</Documentation>
      </DoubleVectorProperty>
      <IdTypeVectorProperty name="BoundaryEdges" command="GetBoundaryEdges" information_only="1">
        <SimpleIdTypeInformationHelper />
        <Documentation>After an update: edges with one face (0 when watertight).</Documentation>
      </IdTypeVectorProperty>
      <IdTypeVectorProperty name="NonManifoldEdges" command="GetNonManifoldEdges"
                            information_only="1">
        <SimpleIdTypeInformationHelper />
        <Documentation>After an update: edges with more than two faces.</Documentation>
      </IdTypeVectorProperty>
      <IdTypeVectorProperty name="SelfIntersections" command="GetSelfIntersections"
                            information_only="1">
        <SimpleIdTypeInformationHelper />
        <Documentation>After an update: intersecting face pairs (-1: not computed).</Documentation>
      </IdTypeVectorProperty>
      <IntVectorProperty name="Genus" command="GetGenus" information_only="1">
        <SimpleIntInformationHelper />
        <Documentation>After an update: the genus (0 for a sphere-like organ).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Volume" command="GetVolume" information_only="1">
        <SimpleDoubleInformationHelper />
        <Documentation>After an update: the enclosed volume, mm³.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="RapidAnatomy" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="RALabelMapIslands" class="vtkRALabelMapIslands"
                 label="RA Label Map Islands">
      <Documentation long_help="Removes the specks and pinholes of a label map."
                     short_help="Drop label islands below a volume.">
        Every island of a label (26-connected voxels of one value) smaller than
        MinimumIslandVolume becomes the value most of its face neighbours hold; background counts
        as a label, so pinholes inside an organ are filled. Each label's largest island always
        stays.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <Documentation>An integer label map (its active scalars).</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="MinimumIslandVolume" command="SetMinimumIslandVolume"
                            number_of_elements="1" default_values="0.1">
        <DoubleRangeDomain name="range" min="0" max="1000000" />
        <Documentation>Islands below this volume (ml) are dropped; 0 keeps every island.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="RapidAnatomy" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="RAOrganContacts" class="vtkRAOrganContacts" label="RA Organ Contacts">
      <Documentation long_help="Makes the organs of one patient touch without interpenetrating."
                     short_help="Separate touching organs; measure their contacts.">
        Input: a multiblock of closed organ surfaces (Group Datasets), one block per organ. The
        vertices of each organ inside another move out of it to the Clearance beyond its surface,
        the two meeting halfway; triangles bent out of [30, 120] degrees are relaxed. Output 0:
        the organs, moved; output 1: a table with a row per pair of organs whose boxes meet
        (crossing triangle pairs, vertices inside, depth, before and after; with the label map on
        the second input and an int field array "Label" per block, the gap at their shared
        boundary).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkMultiBlockDataSet" />
        </DataTypeDomain>
        <Documentation>The organs' closed surfaces, one block each.</Documentation>
      </InputProperty>
      <InputProperty name="Labels" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <Documentation>Optional: the label map the organs were built from.</Documentation>
        <Hints>
          <Optional />
        </Hints>
      </InputProperty>
      <IntVectorProperty name="Separate" command="SetSeparate" number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Move vertices until the organs are apart; off, only measure.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Clearance" command="SetClearance" number_of_elements="1"
                            default_values="0.05">
        <DoubleRangeDomain name="range" min="0.0001" max="1" />
        <Documentation>How far apart touching organs end, mm.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumRounds" command="SetMaximumRounds" number_of_elements="1"
                         default_values="30">
        <IntRangeDomain name="range" min="1" max="1000" />
        <Documentation>Rounds of pushes before giving up with a warning.</Documentation>
      </IntVectorProperty>
      <OutputPort name="Organs" index="0" />
      <OutputPort name="Contacts" index="1" />
      <Hints>
        <ShowInMenu category="RapidAnatomy" />
      </Hints>
    </SourceProxy>

  </ProxyGroup>
</ServerManagerConfiguration>
