add_subdirectory(Benchmarks)

# Command-line tests: the tool run as users run it, with its exit status, messages and files.
set(ra "$<TARGET_FILE:rapid-anatomy>")
set(check "${CMAKE_CURRENT_SOURCE_DIR}/cli-test.sh")
set(work "${CMAKE_BINARY_DIR}/Testing/Temporary/cli")
set(data "${RAPIDANATOMY_DATA_DIR}")

function (ra_cli_test name)
  add_test(NAME "CLI.${name}" COMMAND ${check} ${ARGN})
  set_tests_properties("CLI.${name}" PROPERTIES LABELS cli)
endfunction ()

ra_cli_test(Help --stdout "info" --stdout "contours" -- ${ra} --help)
foreach (sub IN ITEMS info segment edit view report contours phantom surface build demo simplify remesh)
  ra_cli_test(Help.${sub} --stdout "Usage|OPTIONS" -- ${ra} ${sub} --help)
endforeach ()
ra_cli_test(NoSubcommand --fail -- ${ra})
ra_cli_test(Phantom
  --present "${work}/phantom/ct.nii.gz" --present "${work}/phantom/labels.nii.gz"
  -- ${ra} phantom --output "${work}/phantom" --size 64 --slices 12 --spacing 5)
# Thin slices (1.2 mm, under the 2 mm pixels): neighbouring contours coincide over long
# stretches, and the reconstruction must share their vertices rather than multiply them where
# they cross; the model within the same bounds as any other.
ra_cli_test(PhantomThinSlices
  --present "${work}/phantom-thin/labels.nii.gz"
  -- ${ra} phantom --output "${work}/phantom-thin" --size 128 --pixel-spacing 2 --slices 150 --spacing 1.2)
set_tests_properties(CLI.PhantomThinSlices PROPERTIES FIXTURES_SETUP phantom_thin)
foreach (organ IN ITEMS "Liver;1" "Gallbladder;2")
  list(GET organ 0 name)
  list(GET organ 1 label)
  ra_cli_test(BuildThinSlice${name}
    --json "d['stages'][1]['watertight'] and d['stages'][1]['self_intersections'] == 0 and d['stages'][1]['vertices'] <= 1.5 * d['stages'][0]['vertices'] and d['stages'][3]['watertight'] and d['stages'][3]['manifold'] and d['stages'][3]['genus'] == d['stages'][1]['genus'] and abs(d['stages'][3]['volume_ml'] / d['stages'][1]['volume_ml'] - 1) < 0.01 and d['stages'][3]['mean_distance_to_previous_mm'] <= 0.3 and d['stages'][3]['hausdorff_to_previous_mm'] <= 1.5 + d['stages'][3]['fairing']['bound_mm'] and d['stages'][3]['fairing']['largest_displacement_mm'] <= d['stages'][3]['fairing']['bound_mm'] + 1e-9 and d['stages'][3]['roughness_deg'] < d['stages'][3]['fairing']['roughness_before_deg'] and d['stages'][3]['min_angle'] >= 30 and d['stages'][3]['max_angle'] <= 120 and d['stages'][3]['self_intersections'] == 0"
    -- ${ra} build --labels "${work}/phantom-thin/labels.nii.gz" --label ${label} --output "${work}/build-thin-${label}")
  set_tests_properties(CLI.BuildThinSlice${name} PROPERTIES FIXTURES_REQUIRED phantom_thin)
endforeach ()
ra_cli_test(InfoPhantom
  --json "d['dimensions'] == [64, 64, 12] and d['spacing'][2] == 5.0 and d['coordinate_system'] == 'LPS'"
  -- ${ra} info "${work}/phantom/ct.nii.gz")
set_tests_properties(CLI.InfoPhantom PROPERTIES DEPENDS CLI.Phantom)
ra_cli_test(Demo
  --stdout "Demo outputs"
  --present "${work}/demo/liver/model.vtp" --present "${work}/demo/gallbladder/model.stl"
  --present "${work}/demo/liver/contours.vtp" --present "${work}/demo/gallbladder/contours.vtp"
  --present "${work}/demo/report.json"
  --present "${work}/demo/liver/labels.nii.gz" --present "${work}/demo/gallbladder/labels.nii.gz"
  --present "${work}/demo/liver/model.glb" --present "${work}/demo/liver/model.mtl"
  --present "${work}/demo/liver/liver_normal.png" --present "${work}/demo/gallbladder/index.html"
  -- ${ra} demo --output "${work}/demo")
# Engines take the textured glTF: Debian's gltfpack reads and repacks it.
find_program(RA_GLTFPACK gltfpack)
if (RA_GLTFPACK)
  ra_cli_test(GltfpackAcceptsDemo --stdout "output: 1 nodes, 1 meshes"
    --present "${work}/demo-liver-packed.glb"
    -- ${RA_GLTFPACK} -v -i "${work}/demo/liver/model.glb" -o "${work}/demo-liver-packed.glb")
  set_tests_properties(CLI.GltfpackAcceptsDemo PROPERTIES DEPENDS CLI.Demo)
endif ()
find_program(RA_XVFB_RUN xvfb-run)
# The viewer: a screenshot per shading mode and a timed orbit under Xvfb; clear errors
# without a display and for the shadow modes still to come.
ra_cli_test(Bad.ViewWithoutDisplay --fail --stderr "no X display.*xvfb-run"
  -- env -u DISPLAY ${ra} view "${work}/demo/liver/model.vtp" --screenshot "${work}/view-none.png")
ra_cli_test(Bad.ReportNotABuild --fail --stderr "no such file .*build folder" --absent "${work}/bad-report.html"
  -- ${ra} report "${work}/phantom" --output "${work}/bad-report.html")
set_tests_properties(CLI.Bad.ReportNotABuild PROPERTIES DEPENDS CLI.Phantom)
ra_cli_test(Bad.ViewEmptyMesh --fail --stderr "no such file|no triangles"
  -- ${ra} view "${work}/no-such-mesh.vtp" --screenshot "${work}/view-none.png")
set_tests_properties(CLI.Bad.ViewWithoutDisplay PROPERTIES DEPENDS CLI.Demo)
if (RA_XVFB_RUN)
  foreach (mode IN ITEMS gouraud phong bump)
    ra_cli_test(ViewScreenshot.${mode} --present "${work}/view-${mode}.png"
      -- ${RA_XVFB_RUN} -a -n 160 -s "-screen 0 1280x1024x24 -noreset" ${ra} view "${work}/demo/liver/model.vtp"
         "${work}/demo/gallbladder/model.vtp" --shading ${mode} --texture --size 640 480
         --screenshot "${work}/view-${mode}.png")
    set_tests_properties(CLI.ViewScreenshot.${mode} PROPERTIES DEPENDS CLI.Demo)
  endforeach ()
  foreach (shadows IN ITEMS hard box jittered)
    ra_cli_test(ViewShadows.${shadows} --present "${work}/view-shadows-${shadows}.png"
      -- ${RA_XVFB_RUN} -a -n 170 -s "-screen 0 1280x1024x24 -noreset" ${ra} view "${work}/demo/liver/model.vtp"
         "${work}/demo/gallbladder/model.vtp" --shadows ${shadows} --size 640 480
         --screenshot "${work}/view-shadows-${shadows}.png")
    set_tests_properties(CLI.ViewShadows.${shadows} PROPERTIES DEPENDS CLI.Demo)
  endforeach ()
  # The report: one self-contained page; its table has a row per stage, its images
  # decode (checked by Testing/check-report.py).
  ra_cli_test(ReportDemo --json "d['rows'] == 12 and d['pictures']"
    --present "${work}/demo-report.html"
    -- ${RA_XVFB_RUN} -a -n 180 -s "-screen 0 1280x1024x24 -noreset" ${ra} report "${work}/demo/liver"
       "${work}/demo/gallbladder" --output "${work}/demo-report.html")
  set_tests_properties(CLI.ReportDemo PROPERTIES DEPENDS CLI.Demo)
  add_test(NAME CLI.ReportDemoReads
    COMMAND python3 "${CMAKE_CURRENT_SOURCE_DIR}/check-report.py" "${work}/demo-report.html" 12 4)
  set_tests_properties(CLI.ReportDemoReads PROPERTIES DEPENDS CLI.ReportDemo LABELS cli)
  find_program(RA_CHROMIUM NAMES chromium chromium-browser)
  if (RA_CHROMIUM)
    add_test(NAME CLI.ReportOpensInChromium
      COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/chromium-check.sh" "${RA_CHROMIUM}"
        "${work}/demo-report.html" 12 4)
    set_tests_properties(CLI.ReportOpensInChromium PROPERTIES DEPENDS CLI.ReportDemo LABELS cli)
  endif ()
  ra_cli_test(ViewFrames --json "d['frames'] == 12 and d['fps'] > 0 and d['shading'] == 'bump' and d['texture'] and d['shadows'] == 'jittered'"
    -- ${RA_XVFB_RUN} -a -n 190 -s "-screen 0 1280x1024x24 -noreset" ${ra} view "${work}/demo/liver/model.vtp"
       --max-detail --size 320 240 --frames 12)
  set_tests_properties(CLI.ViewFrames PROPERTIES DEPENDS CLI.Demo)
endif ()
# The demo segments both organs from the phantom's CT before building them.
ra_cli_test(DemoSegmentsFromTheCT
  --json "[o['stages'][0]['name'] for o in d['organs']] == ['segmentation'] * 2 and [o['stages'][0]['method'] for o in d['organs']] == ['deformation', 'propagation'] and all(o['stages'][0]['dice_vs_phantom_labels'] >= 0.85 for o in d['organs'])"
  -- cat "${work}/demo/report.json")
set_tests_properties(CLI.DemoSegmentsFromTheCT PROPERTIES DEPENDS CLI.Demo)
ra_cli_test(Bad.SeedSyntax --fail --stderr "not three numbers"
  -- ${ra} segment --ct "${work}/demo/phantom/ct.nii.gz" --organ liver --seed=1,2 -o "${work}/x.nii.gz")
ra_cli_test(Bad.SeedInAir --fail --stderr "ct.nii.gz: Cannot segment: the seed's intensity is .* air or fat" --absent "${work}/air.nii.gz"
  -- ${ra} segment --ct "${work}/demo/phantom/ct.nii.gz" --organ liver --seed=0,-180,0 -o "${work}/air.nii.gz")
ra_cli_test(Bad.SeedOutside --fail --stderr "outside the volume" --absent "${work}/out.nii.gz"
  -- ${ra} segment --ct "${work}/demo/phantom/ct.nii.gz" --organ gallbladder --seed=0,0,900 -o "${work}/out.nii.gz")
ra_cli_test(Bad.EditsNeedPropagation --fail --stderr "use --method propagation"
  -- ${ra} segment --ct "${work}/demo/phantom/ct.nii.gz" --organ liver --seed=-85,-15,10 --method deformation --edits "${work}/demo/liver/contours.vtp" -o "${work}/e.nii.gz")
# The contour editor: no display is a clear error; a recorded session plays back under
# Xvfb (the drag itself is tested in Rendering/ContourEditing).
ra_cli_test(Bad.EditWithoutDisplay --fail --stderr "no X display" --absent "${work}/edits.vtp"
  -- env -u DISPLAY ${ra} edit --ct "${work}/demo/phantom/ct.nii.gz" --labels "${work}/demo/phantom/labels.nii.gz" --label 2 --contours "${work}/edits.vtp" --corrected-labels "${work}/corrected.nii.gz")
if (RA_XVFB_RUN)
  ra_cli_test(EditPlayback
    --json "d['slice'] == 7 and d['edited_slices'] == 0"
    --present "${work}/edits.vtp" --present "${work}/corrected.nii.gz"
    -- ${RA_XVFB_RUN} -a -n 200 -s "-screen 0 1024x768x24 -noreset" ${ra} edit --ct "${work}/demo/phantom/ct.nii.gz" --labels "${work}/demo/phantom/labels.nii.gz" --label 2 --slice 5 --contours "${work}/edits.vtp" --corrected-labels "${work}/corrected.nii.gz" --playback "${CMAKE_CURRENT_SOURCE_DIR}/edit-two-slices-up.log")
  set_tests_properties(CLI.EditPlayback PROPERTIES DEPENDS "CLI.Demo;CLI.Bad.EditWithoutDisplay")
endif ()
set_tests_properties(CLI.Bad.EditWithoutDisplay CLI.Bad.SeedSyntax CLI.Bad.SeedInAir CLI.Bad.SeedOutside CLI.Bad.EditsNeedPropagation
  PROPERTIES DEPENDS CLI.Demo)
# Mesh processing on the demo's reconstructions (paper section 5).
ra_cli_test(SimplifyDemoLiver
  --json "d['name'] == 'simplification' and d['faces'] <= 5200 and d['watertight'] and d['manifold'] and d['self_intersections'] == 0 and d['genus'] == 0 and d['hausdorff_to_previous_mm'] < 1.5"
  --present "${work}/demo-liver-simplified.vtp"
  -- ${ra} simplify --input "${work}/demo/liver/surface_initial.vtp" --ratio 0.1 --output "${work}/demo-liver-simplified.vtp")
ra_cli_test(RemeshDemoGallbladder
  --json "d['name'] == 'remeshing' and d['min_angle'] >= 30 and d['max_angle'] <= 120 and d['watertight'] and d['self_intersections'] == 0 and d['genus'] == 0"
  --present "${work}/demo-gallbladder-remeshed.stl"
  -- ${ra} remesh --input "${work}/demo/gallbladder/surface_initial.vtp" --edge-length 1.5 --output "${work}/demo-gallbladder-remeshed.stl")
ra_cli_test(SimplifyNeedsOneTarget --fail --stderr "exactly one of"
  --absent "${work}/no-target.vtp"
  -- ${ra} simplify --input "${work}/demo/liver/surface_initial.vtp" --output "${work}/no-target.vtp")
ra_cli_test(SimplifyTooFewFaces --fail --stderr "at least 4"
  --absent "${work}/three.vtp"
  -- ${ra} simplify --input "${work}/demo/liver/surface_initial.vtp" --target-faces 3 --output "${work}/three.vtp")
ra_cli_test(RemeshTooCoarse --fail --stderr "too large"
  --absent "${work}/coarse.vtp"
  -- ${ra} remesh --input "${work}/demo/gallbladder/surface_initial.vtp" --edge-length 500 --output "${work}/coarse.vtp")
# A tetrahedral mesher must accept the final models: Debian's tetgen, -pq1.4.
find_program(TETGEN tetgen)
if (TETGEN)
  foreach (organ IN ITEMS liver gallbladder)
    add_test(NAME CLI.TetgenAcceptsDemo.${organ}
      COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/tetgen-check.sh" "${work}/demo/${organ}/model.vtp"
        "${work}/tetgen-demo-${organ}")
    set_tests_properties(CLI.TetgenAcceptsDemo.${organ} PROPERTIES DEPENDS CLI.Demo LABELS cli)
  endforeach ()
endif ()
set_tests_properties(CLI.SimplifyDemoLiver CLI.RemeshDemoGallbladder CLI.SimplifyNeedsOneTarget
  CLI.SimplifyTooFewFaces CLI.RemeshTooCoarse PROPERTIES DEPENDS CLI.Demo)
ra_cli_test(MissingPath --fail --stderr "no-such-file.nii.gz: no such file"
  --absent "${work}/missing.vtp"
  -- ${ra} contours --labels "${work}/no-such-file.nii.gz" --label 1 --output "${work}/missing.vtp")
ra_cli_test(OutputFolderMissing --fail --stderr "does not exist"
  -- ${ra} contours --labels "${work}/phantom/labels.nii.gz" --output "${work}/nowhere/c.vtp")
set_tests_properties(CLI.OutputFolderMissing PROPERTIES DEPENDS CLI.Phantom)

if (RAPIDANATOMY_HAVE_DATA)
  set(bad "${work}/bad")
  add_test(NAME CLI.MakeBadInputs COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/make-bad-inputs.sh" "${bad}" "${data}")
  set_tests_properties(CLI.MakeBadInputs PROPERTIES FIXTURES_SETUP bad_inputs LABELS cli)
  set(res "${bad}/results")

  # The bad inputs, each through the command a user would run; none may leave a file.
  function (ra_bad_contours name message)
    ra_cli_test(Bad.${name} --fail --stderr "${message}" --absent "${res}/${name}.vtp"
      -- ${ra} contours ${ARGN} --output "${res}/${name}.vtp")
    set_tests_properties(CLI.Bad.${name} PROPERTIES FIXTURES_REQUIRED bad_inputs)
  endfunction ()
  ra_bad_contours(EmptyFolder "no DICOM" --labels "${bad}/empty-folder")
  ra_bad_contours(TruncatedNifti "truncated NIfTI" --labels "${bad}/truncated.nii.gz")
  ra_bad_contours(TextFileAsNifti "not a readable image" --labels "${bad}/text.nii.gz")
  ra_bad_contours(OneSliceSeries "only one slice" --labels "${bad}/one-slice")
  ra_bad_contours(ZeroSpacing "not positive" --labels "${bad}/zero-spacing.mhd")
  ra_bad_contours(NegativeSpacing "not positive" --labels "${bad}/negative-spacing.mhd")
  ra_bad_contours(EmptyLabelMap "label map is empty" --labels "${bad}/empty.mhd")
  ra_bad_contours(AbsentLabel "Label 9 is absent.*labels present: 1"
    --labels "${data}/totalseg-abdomen-3mm/liver.nii.gz" --label 9)
  ra_bad_contours(ROIWithoutContours "'Areola' has no closed planar contours"
    --rtstruct "${data}/dicompyler-breast-rtss/rtss.dcm" --roi Areola)
  ra_bad_contours(UnknownROI "no ROI named 'Pancreas'"
    --rtstruct "${data}/rtstruct-pancreas-ct-cb-001/rtstruct.dcm" --roi Pancreas)
  # Hostile files: refused at the reader, before anything is allocated by their headers, in one
  # line naming the file and the problem (never a crash, never a silent 1 mm spacing).
  foreach (case IN ITEMS
      "NanSpacing:nan-spacing.nii:voxel spacing nan x 1 x 1 mm is not a finite number"
      "NanSpacingWithOrientation:nan-spacing-qform.nii:is not a finite number"
      "InfiniteSpacing:inf-spacing.nii:voxel spacing 1 x inf x 1 mm is not a finite number"
      "InfiniteSpacingGzip:inf-spacing-qform.nii.gz:is not a finite number"
      "HugeSpacing:huge-spacing.nii:is absurd"
      "TinySpacing:tiny-spacing.nii:is absurd"
      "HugeSpacingMeta:huge-spacing.mhd:is absurd"
      "NanSpacingNrrd:nan-spacing.nrrd:is not a finite number"
      "HugeDimensionsNifti:huge-dims.nii:truncated NIfTI"
      "HugeDimensionsMeta:huge.mhd:the header claims 1000000000000000 bytes of voxel data"
      "HugeDimensionsNrrd:huge.nrrd:the header claims 1000000000000000 bytes of voxel data"
      "MissingDataFile:missing-data.mhd:voxel data file .*not-there.raw is missing"
      "GarbageGzipNrrd:garbage-gzip.nrrd:corrupt NRRD voxel data"
      "UnknownVoxelType:bad-type.nii:voxel type code 1234 is not one NIfTI defines"
      "FourD:four-d.nii:4-D image series"
      "ControlCharacterMeta:control-char.mha:not a MetaImage header .byte 0 of the header is not text."
      "FilePatternMeta:pattern.mhd:is a numbered file pattern, which is not read"
      "SecondNDimsMeta:second-ndims.mha:line 3 of the header gives NDims again"
      "ExponentNDimsMeta:exponent-ndims.mha:NDims is '3e30', not a number of dimensions from 1 to 4"
      "RandomBytes:random.nii.gz:not a readable image")
    string(REPLACE ":" ";" parts "${case}")
    list(GET parts 0 name)
    list(GET parts 1 file)
    list(GET parts 2 message)
    ra_bad_contours(Hostile.${name} "${file}: .*${message}" --labels "${bad}/hostile/${file}")
  endforeach ()
  # Hostile DICOM: refused before GDCM reads them (it allocates what an element claims, then
  # aborts); a series names the slice at fault.
  foreach (case IN ITEMS
      "HugeElementDicom:dicom-huge-element:slice2:data element .0029,1010. claims 2952790016 bytes, but 148 remain"
      "HugePixelDataDicom:dicom-huge-pixels:slice2:data element .7FE0,0010. claims 4294967280 bytes"
      "DeepSequencesDicom:dicom-deep-sequences:slice2:sequences nest more than 32 deep"
      "UndefinedTextLengthDicom:dicom-undefined-text:slice2:data element .0008,2111. of VR UT has an undefined length"
      "TruncatedDicom:dicom-truncated.dcm::data element .7FE0,0010. claims 128 bytes, but 88 remain"
      "MetaGroupOnlyDicom:dicom-meta-only.dcm::the file holds its file meta group only, no data set"
      "GarbageDeflatedDicom:dicom-deflated-garbage:slice2:the deflated data set is not a deflate stream"
      "StrayTagDicom:dicom-stray-tag.dcm::the file ends inside a data element's header"
      "MarkOnlyDicom:dicom-mark-only.dcm::the file ends after its DICOM mark, with no data element")
    string(REPLACE ":" ";" parts "${case}")
    list(GET parts 0 name)
    list(GET parts 1 input)
    list(GET parts 2 slice)
    list(GET parts 3 message)
    set(named "${input}")
    if (slice)
      set(named "${input}/${slice}")
    endif ()
    ra_bad_contours(Hostile.${name} "${named}: not a readable DICOM file .${message}"
      --labels "${bad}/hostile/${input}")
  endforeach ()
  ra_cli_test(HostileDicomControl --json "d['dimensions'] == [8, 8, 3]"
    -- ${ra} info "${bad}/hostile/dicom-ok")
  ra_cli_test(DicomFolderWithATextFile --json "d['dimensions'] == [8, 8, 3]"
    -- ${ra} info "${bad}/hostile/dicom-with-readme")
  # Read as an RT Structure Set (any file is; an image needs the DICOM mark).
  ra_bad_contours(Hostile.MetaInDataSetRTStruct
    "dicom-meta-in-data-set.dcm: not a readable DICOM file .file meta element .0002,0012. stands among the data set's elements"
    --rtstruct "${bad}/hostile/dicom-meta-in-data-set.dcm" --roi GTV)
  ra_cli_test(DicomWithStrayBytes --json "d['dimensions'] == [8, 8, 3]"
    -- ${ra} info "${bad}/hostile/dicom-stray-bytes")
  ra_cli_test(DeflatedDicomSeries --json "d['dimensions'] == [8, 8, 3]"
    -- ${ra} info "${bad}/hostile/dicom-deflated")
  set_tests_properties(CLI.HostileDicomControl CLI.DicomFolderWithATextFile
    CLI.DeflatedDicomSeries CLI.DicomWithStrayBytes PROPERTIES FIXTURES_REQUIRED bad_inputs)
  # Bad contours, through the surface command.
  foreach (case IN ITEMS "open-mesh:the mesh is open" "nonmanifold-mesh:the edge between points 0 and 1 is used twice")
    string(REPLACE ":" ";" parts "${case}")
    list(GET parts 0 name)
    list(GET parts 1 message)
    ra_cli_test(Bad.Remesh.${name} --fail --stderr "${name}.vtk: Cannot remesh: ${message}"
      --absent "${res}/${name}-remeshed.vtp"
      -- ${ra} remesh --input "${bad}/${name}.vtk" --output "${res}/${name}-remeshed.vtp")
    set_tests_properties(CLI.Bad.Remesh.${name} PROPERTIES FIXTURES_REQUIRED bad_inputs)
  endforeach ()
  ra_cli_test(Bad.Simplify.NonManifold --fail --stderr "nonmanifold-mesh.vtk: Cannot simplify"
    --absent "${res}/nonmanifold-simplified.vtp"
    -- ${ra} simplify --input "${bad}/nonmanifold-mesh.vtk" --ratio 0.5 --output "${res}/nonmanifold-simplified.vtp")
  set_tests_properties(CLI.Bad.Simplify.NonManifold PROPERTIES FIXTURES_REQUIRED bad_inputs)
  ra_cli_test(SelfCrossingContourRepaired --stderr "contours repaired on 1 slices"
    --json "d['watertight'] and d['self_intersections'] == 0 and d['contour_repairs'] >= 1"
    --present "${res}/figure8.vtp"
    -- ${ra} surface --contours "${bad}/figure8.vtk" --output "${res}/figure8.vtp")
  ra_cli_test(SingleSliceSlab --json "d['watertight'] and d['self_intersections'] == 0"
    --present "${res}/single.vtp" -- ${ra} surface --contours "${bad}/single.vtk" --output "${res}/single.vtp")
  ra_cli_test(OpenAndShortContours --stderr "not closed.*closed|fewer than 3 points"
    --json "d['watertight'] and d['self_intersections'] == 0"
    -- ${ra} surface --contours "${bad}/open.vtk" --output "${res}/open.vtp")
  ra_cli_test(Bad.SurfaceMissingInput --fail --stderr "no such file" --absent "${res}/none.vtp"
    -- ${ra} surface --contours "${bad}/none.vtp" --output "${res}/none.vtp")
  foreach (t IN ITEMS SelfCrossingContourRepaired SingleSliceSlab OpenAndShortContours Bad.SurfaceMissingInput)
    set_tests_properties(CLI.${t} PROPERTIES FIXTURES_REQUIRED bad_inputs)
  endforeach ()

  ra_cli_test(Bad.InfoMissing --fail --stderr "no such file" -- ${ra} info "${bad}/nothing-here")
  set_tests_properties(CLI.Bad.InfoMissing PROPERTIES FIXTURES_REQUIRED bad_inputs)

  ra_cli_test(InfoDicomSeries
    --json "d['kind'] == 'dicom-series' and d['spacing'][2] == 2.0 and d['dimensions'] == [512, 512, 20] and abs(d['origin'][2] + 804.5) < 1e-3 and d['value_range'][0] == -1024"
    -- ${ra} info "${data}/totalseg-abdomen-dicom/series")
  ra_cli_test(InfoNifti
    --json "d['format'] == 'NIfTI' and d['direction'][0] == -1.0 and d['direction'][4] == -1.0 and d['scalar_type'] == 'unsigned char'"
    -- ${ra} info "${data}/totalseg-abdomen-3mm/liver.nii.gz")
  ra_cli_test(InfoRTStruct
    --json "[(r['name'], r['contours'], r['slices']) for r in d['rois'] if r['name'] == 'Bowel_sm_planCT'] == [('Bowel_sm_planCT', 98, 36)]"
    -- ${ra} info "${data}/rtstruct-pancreas-ct-cb-001/rtstruct.dcm")
  # Segmentation of the real CT: the gallbladder by propagation, the liver built from
  # the CT by deformation; a seed far from its organ is segmented with a volume warning.
  ra_cli_test(SegmentGallbladder
    --json "d['method'] == 'propagation' and 20 <= d['volume_ml'] <= 60 and 'warning' not in d"
    --present "${work}/gallbladder-seg.nii.gz"
    -- ${ra} segment --ct "${data}/totalseg-abdomen-3mm/ct.nii.gz" --organ gallbladder --seed=-65,-210.8,364.3 -o "${work}/gallbladder-seg.nii.gz")
  ra_cli_test(BuildLiverFromCT
    --json "[s['name'] for s in d['stages']] == ['segmentation', 'contours', 'reconstruction', 'simplification', 'remeshing', 'export'] and d['stages'][0]['method'] == 'deformation' and 800 <= d['stages'][0]['volume_ml'] <= 1400 and d['stages'][4]['watertight'] and d['stages'][4]['self_intersections'] == 0 and d['stages'][4]['min_angle'] >= 30 and d['stages'][4]['max_angle'] <= 120"
    --present "${work}/build-liver-ct/labels.nii.gz" --present "${work}/build-liver-ct/model.vtp"
    -- ${ra} build --ct "${data}/totalseg-abdomen-3mm/ct.nii.gz" --organ liver --seed=-65,-185.3,391.3 --output "${work}/build-liver-ct")
  ra_cli_test(SegmentWrongTissueWarns
    --stderr "warning: .*outside the 600-3500 ml expected"
    --json "'warning' in d"
    -- ${ra} segment --ct "${data}/totalseg-abdomen-3mm/ct.nii.gz" --organ liver --seed=-65,-210.8,364.3 -o "${work}/not-liver.nii.gz")
  # Every export's texture: stretched over 2x on at most 5% of the area, texel density within 2x.
  set(ra_texture_ok "d['stages'][-1]['texture']['area_stretched_over_2x'] <= 0.05 and d['stages'][-1]['texture']['texel_density_ratio'] <= 2")
  ra_cli_test(BuildLiver
    --json "d['coordinate_system'] == 'LPS' and d['organ'] == 'liver' and [s['name'] for s in d['stages']] == ['contours', 'reconstruction', 'simplification', 'remeshing', 'export'] and d['stages'][1]['watertight'] and d['stages'][1]['self_intersections'] == 0 and all(k in d['stages'][1] for k in ('seconds', 'vertices', 'faces', 'min_angle', 'max_angle')) and d['stages'][3]['watertight'] and d['stages'][3]['manifold'] and d['stages'][3]['genus'] == d['stages'][1]['genus'] and abs(d['stages'][3]['volume_ml'] / d['stages'][1]['volume_ml'] - 1) < 0.01 and d['stages'][3]['mean_distance_to_previous_mm'] <= 0.3 and d['stages'][3]['hausdorff_to_previous_mm'] <= 1.5 + d['stages'][3]['fairing']['bound_mm'] and d['stages'][3]['fairing']['largest_displacement_mm'] <= d['stages'][3]['fairing']['bound_mm'] + 1e-9 and d['stages'][3]['roughness_deg'] < d['stages'][3]['fairing']['roughness_before_deg'] and d['stages'][3]['min_angle'] >= 30 and d['stages'][3]['max_angle'] <= 120 and d['stages'][3]['self_intersections'] == 0 and ${ra_texture_ok}"
    --present "${work}/build-liver/contours.vtp" --present "${work}/build-liver/surface_initial.vtp"
    --present "${work}/build-liver/surface_simplified.vtp"
    --present "${work}/build-liver/model.vtp" --present "${work}/build-liver/model.stl"
    --present "${work}/build-liver/model.obj" --present "${work}/build-liver/model.ply"
    --present "${work}/build-liver/model.glb" --present "${work}/build-liver/model.mtl"
    --present "${work}/build-liver/report.json"
    -- ${ra} build --labels "${data}/totalseg-abdomen-3mm/liver.nii.gz" --label 1 --output "${work}/build-liver")
  if (TETGEN)
    add_test(NAME CLI.TetgenAcceptsLiver
      COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/tetgen-check.sh" "${work}/build-liver/model.vtp"
        "${work}/tetgen-liver")
    set_tests_properties(CLI.TetgenAcceptsLiver PROPERTIES DEPENDS CLI.BuildLiver LABELS cli)
    add_test(NAME CLI.TetgenAcceptsLiverFromCT
      COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/tetgen-check.sh" "${work}/build-liver-ct/model.vtp"
        "${work}/tetgen-liver-ct")
    set_tests_properties(CLI.TetgenAcceptsLiverFromCT
      PROPERTIES DEPENDS CLI.BuildLiverFromCT LABELS cli)
  endif ()
  # Every mesh stage closed and free of self-intersections: the small bowel's loops come closer
  # than the model's edge length, where advancing fronts can meet folded.
  # The clinicians' small bowel (up to 7 contours a slice) and stomach (a knife-edge rim where a
  # contour stands out beyond both neighbours) within the angle bounds.
  foreach (case IN ITEMS "Bowel;Bowel_sm_planCT;bowel" "Stomach;Stomach_duo_planCT;stomach")
    list(GET case 0 name)
    list(GET case 1 roi)
    list(GET case 2 folder)
    ra_cli_test(Build${name}
      --json "all(s['watertight'] and s['self_intersections'] == 0 for s in d['stages'] if 'self_intersections' in s) and [s['name'] for s in d['stages'] if 'self_intersections' in s] == ['reconstruction', 'simplification', 'remeshing'] and d['stages'][3]['min_angle'] >= 30 and d['stages'][3]['max_angle'] <= 120 and d['stages'][3]['genus'] == d['stages'][1]['genus'] and d['stages'][3]['components'] == d['stages'][1]['components'] and ${ra_texture_ok}"
      -- ${ra} build --rtstruct "${data}/rtstruct-pancreas-ct-cb-001/rtstruct.dcm" --roi ${roi} --output "${work}/build-${folder}")
  endforeach ()
  # Smooth and faithful at once: every model of the shared cases and the phantom faired within
  # half the slice gap, smoother than unfaired (on the real scans' organs, than the Slicer recipe
  # at the same face count), within the angle bounds, its volume and Dice kept.
  add_test(NAME CLI.SmoothAndFaithful COMMAND ra-benchmark-smoothness --check "${data}")
  set_tests_properties(CLI.SmoothAndFaithful PROPERTIES LABELS cli)
  # A real organ whose contours meet the next slice's at a sharp tip, a lattice pitch apart (the
  # right iliopsoas of the TotalSegmentator map): the contact is shared once, and the model built.
  ra_cli_test(BuildSharpTipContact
    --json "d['stages'][1]['watertight'] and d['stages'][3]['watertight'] and d['stages'][3]['self_intersections'] == 0 and d['stages'][3]['min_angle'] >= 30 and d['stages'][3]['max_angle'] <= 120"
    -- ${ra} build --labels "${data}/totalseg-abdomen-3mm-small/labels.nii.gz" --label 89 --output "${work}/build-sharp-tip")
  # Graded edges on the stomach: its graded fronts close over the knife-edge rim into
  # non-manifold vertices, so the uniform mesh is kept, within the bounds all the same.
  ra_cli_test(BuildStomachGraded
    --json "d['stages'][3]['name'] == 'remeshing' and d['stages'][3]['watertight'] and d['stages'][3]['self_intersections'] == 0 and d['stages'][3]['min_angle'] >= 30 and d['stages'][3]['max_angle'] <= 120 and d['stages'][3]['genus'] == d['stages'][1]['genus']"
    -- ${ra} build --rtstruct "${data}/rtstruct-pancreas-ct-cb-001/rtstruct.dcm" --roi Stomach_duo_planCT --grade-by-curvature --output "${work}/build-stomach-graded")
  # Every organ of the shared cases, each within the angle bounds, of its reconstruction's
  # topology and within 1% of its volume. The hard ones exercise one part of the remesher each:
  # meshes clean at one edge length and not at the next (the pancreas case's left lung, frog
  # organs 2 and 11), fronts that close across tunnels (the breast case's body), strips one slice
  # thick (frog organs 4 and 8), the larger shakes and one-slice wafers (frog organs 3 and 10, the
  # breast case's lung), the randomised search on creases and thin strands (frog organs 12 and
  # 15), and the local fall-back with its off-surface repairs and fills on high-genus parts whose
  # fronts fail (frog organ 13, genus 181 in 189 parts).
  set(ra_built_models "")
  foreach (case IN ITEMS "FrogOrgan13;--labels;${data}/frog-tissue/frogtissue.mhd;--label;13"
      "FrogOrgan2;--labels;${data}/frog-tissue/frogtissue.mhd;--label;2"
      "FrogOrgan12;--labels;${data}/frog-tissue/frogtissue.mhd;--label;12"
      "FrogOrgan15;--labels;${data}/frog-tissue/frogtissue.mhd;--label;15"
      "FrogOrgan3;--labels;${data}/frog-tissue/frogtissue.mhd;--label;3"
      "FrogOrgan10;--labels;${data}/frog-tissue/frogtissue.mhd;--label;10"
      "FrogOrgan11;--labels;${data}/frog-tissue/frogtissue.mhd;--label;11"
      "FrogOrgan4;--labels;${data}/frog-tissue/frogtissue.mhd;--label;4"
      "FrogOrgan8;--labels;${data}/frog-tissue/frogtissue.mhd;--label;8"
      "LeftLung;--rtstruct;${data}/rtstruct-pancreas-ct-cb-001/rtstruct.dcm;--roi;LUNG_L"
      "BreastBody;--rtstruct;${data}/dicompyler-breast-rtss/rtss.dcm;--roi;BODY"
      "BreastLung;--rtstruct;${data}/dicompyler-breast-rtss/rtss.dcm;--roi;Lt Lung"
      # The other cases of ../shared/data, held clean by a test each.
      "Gallbladder;--labels;${data}/totalseg-abdomen-3mm/gallbladder.nii.gz;--label;1"
      "RightLung;--rtstruct;${data}/rtstruct-pancreas-ct-cb-001/rtstruct.dcm;--roi;LUNG_R"
      "PancreasROI;--rtstruct;${data}/rtstruct-pancreas-ct-cb-001/rtstruct.dcm;--roi;ROI"
      "BreastHeart;--rtstruct;${data}/dicompyler-breast-rtss/rtss.dcm;--roi;Heart"
      "Breast;--rtstruct;${data}/dicompyler-breast-rtss/rtss.dcm;--roi;Breast"
      "BreastNodes;--rtstruct;${data}/dicompyler-breast-rtss/rtss.dcm;--roi;Nodes"
      "BreastScar;--rtstruct;${data}/dicompyler-breast-rtss/rtss.dcm;--roi;Scar"
      "FrogOrgan5;--labels;${data}/frog-tissue/frogtissue.mhd;--label;5"
      "FrogOrgan6;--labels;${data}/frog-tissue/frogtissue.mhd;--label;6"
      "FrogOrgan7;--labels;${data}/frog-tissue/frogtissue.mhd;--label;7"
      "FrogOrgan9;--labels;${data}/frog-tissue/frogtissue.mhd;--label;9"
      "FrogOrgan14;--labels;${data}/frog-tissue/frogtissue.mhd;--label;14")
    list(POP_FRONT case name)
    list(APPEND ra_built_models ${name})
    ra_cli_test(Build${name}
      --json "all(s['watertight'] and s['manifold'] and s['self_intersections'] == 0 for s in d['stages'] if 'self_intersections' in s) and d['stages'][3]['name'] == 'remeshing' and d['stages'][3]['genus'] == d['stages'][1]['genus'] and d['stages'][3]['components'] == d['stages'][1]['components'] and d['stages'][3]['min_angle'] >= 30 and d['stages'][3]['max_angle'] <= 120 and abs(d['stages'][3]['volume_ml'] / d['stages'][1]['volume_ml'] - 1) < 0.01 and ${ra_texture_ok}"
      -- ${ra} build ${case} --output "${work}/build-${name}")
  endforeach ()
  # Fronts that touch themselves at a vertex close round it without pinching it (frog organ 13's
  # largest parts did: their fronts were thrown away as non-manifold).
  set_tests_properties(CLI.BuildFrogOrgan13 PROPERTIES FAIL_REGULAR_EXPRESSION "non-manifold vertex")
  # 160 parts, some of which no single front covers (a front that meets itself across a neck
  # would cut a piece off): each part is remeshed on its own, none left uncovered, within the
  # angle bounds.
  ra_cli_test(BuildFrogOrgan1CoversEveryPart
    --json "d['stages'][3]['name'] == 'remeshing' and d['stages'][3]['components'] == d['stages'][1]['components'] and d['stages'][3]['genus'] == d['stages'][1]['genus'] and d['stages'][3]['self_intersections'] == 0 and d['stages'][3]['hausdorff_to_previous_mm'] < 4 and d['stages'][3]['watertight'] and d['stages'][3]['manifold'] and d['stages'][3]['min_angle'] >= 30 and d['stages'][3]['max_angle'] <= 120 and abs(d['stages'][3]['volume_ml'] / d['stages'][1]['volume_ml'] - 1) < 0.01"
    -- ${ra} build --labels "${data}/frog-tissue/frogtissue.mhd" --label 1 --output "${work}/build-frog1")
  if (TETGEN)
    foreach (name IN ITEMS Bowel Stomach)
      string(TOLOWER "${name}" folder)
      add_test(NAME CLI.TetgenAccepts${name}
        COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/tetgen-check.sh" "${work}/build-${folder}/model.vtp"
          "${work}/tetgen-${folder}")
      set_tests_properties(CLI.TetgenAccepts${name} PROPERTIES DEPENDS CLI.Build${name} LABELS cli)
    endforeach ()
    # Every other built model too (tetgen accepts every final mesh). Frog organ 13's
    # takes tetgen about three minutes, frog organ 15's one and a half.
    foreach (name IN LISTS ra_built_models)
      add_test(NAME CLI.TetgenAccepts${name}
        COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/tetgen-check.sh" "${work}/build-${name}/model.vtp"
          "${work}/tetgen-${name}")
      set_tests_properties(CLI.TetgenAccepts${name} PROPERTIES DEPENDS CLI.Build${name} LABELS cli)
    endforeach ()
    add_test(NAME CLI.TetgenAcceptsFrogOrgan1
      COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/tetgen-check.sh" "${work}/build-frog1/model.vtp"
        "${work}/tetgen-frog1")
    set_tests_properties(CLI.TetgenAcceptsFrogOrgan1
      PROPERTIES DEPENDS CLI.BuildFrogOrgan1CoversEveryPart LABELS cli)
  endif ()
  ra_cli_test(ContoursLiver --stderr "wrote 66 contours" --present "${work}/liver-contours.vtp"
    -- ${ra} contours --labels "${data}/totalseg-abdomen-3mm/liver.nii.gz" --label 1 --output "${work}/liver-contours.vtp")
  ra_cli_test(ContoursBowel --stderr "wrote 98 contours" --present "${work}/bowel-contours.vtp"
    -- ${ra} contours --rtstruct "${data}/rtstruct-pancreas-ct-cb-001/rtstruct.dcm" --roi Bowel_sm_planCT --output "${work}/bowel-contours.vtp")
endif ()

# Python: the rapidanatomy package composed by hand, with the interpreter that has VTK.
if (RAPIDANATOMY_HAVE_PYTHON)
  set(ra_python "")
  foreach (candidate IN ITEMS "${Python3_EXECUTABLE}" /usr/bin/python3)
    if (candidate AND NOT ra_python)
      execute_process(COMMAND "${candidate}" -c "import vtkmodules"
        RESULT_VARIABLE ra_python_result OUTPUT_QUIET ERROR_QUIET)
      if (ra_python_result EQUAL 0)
        set(ra_python "${candidate}")
      endif ()
    endif ()
  endforeach ()
  if (ra_python)
    add_test(NAME Python.Pipeline
      COMMAND "${ra_python}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_pipeline.py")
    set_tests_properties(Python.Pipeline PROPERTIES LABELS python
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${RAPIDANATOMY_PYTHON_DESTINATION};RA_TEST_DATA_DIR=${RAPIDANATOMY_DATA_DIR}")
    include("${CMAKE_CURRENT_SOURCE_DIR}/SceneTests.cmake")
    include("${CMAKE_CURRENT_SOURCE_DIR}/ReliabilityTests.cmake")
    # Slice spacings the data folder does not have: the frog's label map with every second and
    # every third slice (3 and 4.5 mm), its hardest organ built from each. Thicker slices make
    # wafers whose crumples leave pinched regions (EditableMesh::Unpinched) and parts offset into
    # each other (UndoOffsetsThatMeet).
    if (RAPIDANATOMY_HAVE_DATA)
      add_test(NAME CLI.MakeThickerSlices
        COMMAND sh -c "mkdir -p '${work}' && '${ra_python}' '${CMAKE_CURRENT_SOURCE_DIR}/subsample-slices.py' '${data}/frog-tissue/frogtissue.mhd' '${work}/frog-3mm.mha' 2 && '${ra_python}' '${CMAKE_CURRENT_SOURCE_DIR}/subsample-slices.py' '${data}/frog-tissue/frogtissue.mhd' '${work}/frog-4.5mm.mha' 3")
      set_tests_properties(CLI.MakeThickerSlices PROPERTIES FIXTURES_SETUP thicker_slices LABELS cli)
      foreach (slices IN ITEMS 3mm 4.5mm)
        string(REPLACE "." "_" name "FrogOrgan13At${slices}Slices")
        ra_cli_test(Build${name}
          --json "all(s['watertight'] and s['manifold'] and s['self_intersections'] == 0 for s in d['stages'] if 'self_intersections' in s) and d['stages'][3]['name'] == 'remeshing' and d['stages'][3]['genus'] == d['stages'][1]['genus'] and d['stages'][3]['components'] == d['stages'][1]['components'] and d['stages'][3]['min_angle'] >= 30 and d['stages'][3]['max_angle'] <= 120 and abs(d['stages'][3]['volume_ml'] / d['stages'][1]['volume_ml'] - 1) < 0.01"
          -- ${ra} build --labels "${work}/frog-${slices}.mha" --label 13 --output "${work}/build-${name}")
        set_tests_properties(CLI.Build${name} PROPERTIES FIXTURES_REQUIRED thicker_slices)
        if (TETGEN)
          add_test(NAME CLI.TetgenAccepts${name}
            COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/tetgen-check.sh" "${work}/build-${name}/model.vtp"
              "${work}/tetgen-${name}")
          set_tests_properties(CLI.TetgenAccepts${name} PROPERTIES DEPENDS CLI.Build${name} LABELS cli)
        endif ()
      endforeach ()
    endif ()
  else ()
    message(STATUS "RapidAnatomy: no Python with VTK (python3-vtk9); Python tests not registered")
  endif ()
endif ()

# ParaView: the plugin loaded by pvpython, its proxies checked against the classes, the
# chain built from them on the phantom and, with data, on the TotalSegmentator liver.
if (RAPIDANATOMY_PARAVIEW_PLUGIN)
  file(MAKE_DIRECTORY "${CMAKE_BINARY_DIR}/Testing/Temporary/paraview")
  # (No empty arguments: pvpython aborts on one it "cannot decode".)
  set(ra_paraview_data "")
  if (RAPIDANATOMY_HAVE_DATA)
    set(ra_paraview_data --data "${RAPIDANATOMY_DATA_DIR}")
  endif ()
  add_test(NAME ParaView.Pipeline
    COMMAND "${RAPIDANATOMY_PVPYTHON}"
      "${CMAKE_SOURCE_DIR}/Modules/ParaView/Testing/test_paraview_pipeline.py"
      --plugin "${RAPIDANATOMY_PARAVIEW_PLUGIN_DIR}" ${ra_paraview_data}
      --output "${CMAKE_BINARY_DIR}/Testing/Temporary/paraview")
  # ParaView reports a proxy's XML mistakes (unknown domains, commands) as logged errors only.
  set_tests_properties(ParaView.Pipeline PROPERTIES LABELS paraview
    FAIL_REGULAR_EXPRESSION "ERR\\|")
endif ()

# The source's shape: no file over 1,200 lines, no function over 200, at most three over 150
# (universal-ctags finds the functions; `make test-deps` installs it).
add_test(NAME Style.Structure
  COMMAND python3 "${CMAKE_CURRENT_SOURCE_DIR}/check-structure.py" "${PROJECT_SOURCE_DIR}")
set_tests_properties(Style.Structure PROPERTIES LABELS unit)
