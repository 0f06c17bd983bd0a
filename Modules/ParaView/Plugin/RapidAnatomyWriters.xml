<ServerManagerConfiguration>
  <!-- Writers that never leave a half-written file: they write to a temporary name and rename. -->
  <ProxyGroup name="writers">
    <WriterProxy name="RAMeshWriter" class="vtkRAMeshWriter" label="RA Mesh Writer">
      <Documentation short_help="Writes a mesh as .vtp, .stl, .ply or .obj, atomically.">
        Writes a surface by the file name's extension (.vtp, .stl, .ply, .obj) to a temporary
        name beside the target, then renames it, so a failed write leaves nothing behind.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" panel_visibility="never">
        <DataTypeDomain name="input_type" composite_data_supported="0">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>The mesh to write.</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
                            panel_visibility="never">
        <Documentation>The output file; its extension picks the format.</Documentation>
      </StringVectorProperty>
      <Hints>
        <WriterFactory extensions="vtp stl ply obj" file_description="RapidAnatomy mesh" />
      </Hints>
    </WriterProxy>

    <WriterProxy name="RAMedicalImageWriter" class="vtkRAMedicalImageWriter"
                 label="RA Medical Image Writer">
      <Documentation short_help="Writes an image as NIfTI, NRRD or MetaImage in LPS mm, atomically.">
        Writes an image (a label map or a CT) with its spacing, origin and direction matrix by
        the file name's extension (.nii.gz, .nii, .nrrd, .mha), through a temporary name.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" panel_visibility="never">
        <DataTypeDomain name="input_type" composite_data_supported="0">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <Documentation>The image to write.</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
                            panel_visibility="never">
        <Documentation>The output file; its extension picks the format.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="UseCompression" command="SetUseCompression" number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Compress the voxels (NRRD and MetaImage; .nii.gz always is).</Documentation>
      </IntVectorProperty>
      <Hints>
        <WriterFactory extensions="nii.gz nii nrrd mha" file_description="RapidAnatomy medical image" />
      </Hints>
    </WriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
