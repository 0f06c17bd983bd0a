<ServerManagerConfiguration>
  <!-- Readers and sources: where a RapidAnatomy pipeline starts (paper Fig. 1). -->
  <ProxyGroup name="sources">
    <SourceProxy name="RAMedicalImageReader" class="vtkRAMedicalImageReader"
                 label="RA Medical Image Reader">
      <Documentation long_help="Reads a CT/MR volume or a label map in patient LPS millimetres."
                     short_help="CT or label map (DICOM folder, NIfTI, NRRD, MetaImage).">
        Reads a DICOM series folder, NIfTI (.nii, .nii.gz), NRRD or MetaImage (.mha, .mhd) into
        image data in patient LPS millimetres, with spacing, origin and direction matrix kept.
        DICOM slices are ordered by Image Position Patient and rescaled to Hounsfield units.
        Truncated, non-image or single-slice files and non-positive spacing are refused with an
        error naming the file.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
                            animateable="0" panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>The image file, or a folder holding a DICOM series.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="SeriesInstanceUID" command="SetSeriesInstanceUID"
                            number_of_elements="1" default_values="" panel_visibility="advanced">
        <Documentation>
          DICOM folders with several series: the series to read. Empty (default): the one with
          the most slices.
        </Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="nii nii.gz nrrd nhdr mha mhd"
                       file_description="RapidAnatomy medical image (LPS mm)" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="RARTStructReader" class="vtkRARTStructReader"
                 label="RA RT Structure Set Reader">
      <Documentation long_help="Reads one ROI of a DICOM RT Structure Set as closed planar contours."
                     short_help="RTSTRUCT ROI to planar contours.">
        Reads one region of interest of a DICOM RT Structure Set into closed planar polylines in
        patient millimetres: the input of surface reconstruction (paper section 4). The ROI is
        picked by ROINumber, or by ROIName when ROINumber is -1; with neither, the error lists
        the file's ROIs. An ROI without contours is an error.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
                            animateable="0" panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>The RT Structure Set file.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="ROIName" command="SetROIName" number_of_elements="1"
                            default_values="">
        <Documentation>Name of the ROI to read (exact), used when ROINumber is -1.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="ROINumber" command="SetROINumber" number_of_elements="1"
                         default_values="-1">
        <Documentation>ROI Number (3006,0022) to read; -1 (default): select by ROIName.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ReaderFactory extensions="dcm" file_description="RapidAnatomy RT Structure Set" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="RAAbdominalPhantom" class="vtkRAAbdominalPhantomSource"
                 label="RA Abdominal Phantom">
      <Documentation long_help="A synthetic abdominal CT (HU) with its label map."
                     short_help="Synthetic abdominal CT and labels.">
        The project's embedded default input: a synthetic abdominal CT in Hounsfield units
        (output CT: liver of two lobes, gallbladder, kidneys, spleen, aorta, lungs, spine, with
        partial volume and Gaussian noise) and its label map (output Labels: 1 liver,
        2 gallbladder, 3 right kidney, 4 left kidney, 5 spleen, 6 spine, 7 aorta, 8 lungs).
        Patient LPS millimetres, centred on the origin.
      </Documentation>
      <OutputPort name="CT" index="0" />
      <OutputPort name="Labels" index="1" />
      <IntVectorProperty name="Dimensions" command="SetDimensions" number_of_elements="2"
                         default_values="256 256">
        <IntRangeDomain name="range" min="16 16" max="4096 4096" />
        <Documentation>In-plane size of each slice, pixels.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfSlices" command="SetNumberOfSlices" number_of_elements="1"
                         default_values="60">
        <IntRangeDomain name="range" min="2" max="4096" />
        <Documentation>Number of axial slices.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="PixelSpacing" command="SetPixelSpacing" number_of_elements="1"
                            default_values="1.5">
        <DoubleRangeDomain name="range" min="0.05" max="20" />
        <Documentation>In-plane pixel spacing, mm.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SliceSpacing" command="SetSliceSpacing" number_of_elements="1"
                            default_values="3">
        <DoubleRangeDomain name="range" min="0.05" max="20" />
        <Documentation>Distance between slices, mm.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="NoiseStandardDeviation" command="SetNoiseStandardDeviation"
                            number_of_elements="1" default_values="12">
        <DoubleRangeDomain name="range" min="0" max="500" />
        <Documentation>Standard deviation of the added noise, HU.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Seed" command="SetSeed" number_of_elements="1" default_values="1">
        <Documentation>Seed of the noise: the same seed gives the same volume.</Documentation>
      </IntVectorProperty>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
