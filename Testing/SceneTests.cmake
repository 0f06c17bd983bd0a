# The patient scene: every organ of a label map at once, touching but never interpenetrating,
# checked anew by check-scene.py (CGAL on each pair's union, vtkSelectEnclosedPoints, Dice) and by
# the Khronos glTF validator. Included from Testing/CMakeLists.txt once ra_python is known.
set(scene "${work}/scene")
set(scene_env "PYTHONPATH=${CMAKE_BINARY_DIR}/${RAPIDANATOMY_PYTHON_DESTINATION}")
ra_cli_test(SceneInput --present "${scene}/phantom/labels.nii.gz"
  -- ${ra} phantom --output "${scene}/phantom")
set_tests_properties(CLI.SceneInput PROPERTIES FIXTURES_SETUP scene_input)
add_test(NAME CLI.SceneAwkwardInputs
  COMMAND "${ra_python}" "${CMAKE_CURRENT_SOURCE_DIR}/make-scene-inputs.py"
    "${scene}/phantom/labels.nii.gz" "${scene}/inputs")
set_tests_properties(CLI.SceneAwkwardInputs PROPERTIES FIXTURES_REQUIRED scene_input
  FIXTURES_SETUP scene_inputs ENVIRONMENT "${scene_env}" LABELS cli)

ra_cli_test(ScenePhantom
  --json "d['separated'] and not d['failures'] and [o['name'] for o in d['organs']] == ['liver', 'gallbladder', 'right kidney', 'left kidney', 'spleen', 'spine', 'aorta', 'lungs'] and all(o['status'] == 'built' and o['min_angle'] >= 30 and o['max_angle'] <= 120 for o in d['organs']) and all(c['after']['crossing_pairs'] == 0 and c['after']['vertices_inside'] == 0 for c in d['contacts']) and d['threads'] >= 1 and all(s['texture']['mapping'] == 'charts' and s['texture']['area_stretched_over_2x'] <= 0.05 and s['texture']['texel_density_ratio'] <= 2 for o in d['organs'] for s in o['stages'] if s['name'] == 'export')"
  --present "${scene}/phantom-out/scene.glb" --present "${scene}/phantom-out/scene.obj"
  --present "${scene}/phantom-out/scene.mtl" --present "${scene}/phantom-out/report.html"
  --present "${scene}/phantom-out/index.html" --absent "${scene}/phantom-out/liver/index.html"
  --present "${scene}/phantom-out/liver/model.glb" --present "${scene}/phantom-out/right_kidney/model.vtp"
  --present "${scene}/phantom-out/liver/report.json" --present "${scene}/phantom-out/liver/surface_remeshed.vtp"
  -- ${ra} scene --labels "${scene}/phantom/labels.nii.gz" --output "${scene}/phantom-out")
set_tests_properties(CLI.ScenePhantom PROPERTIES FIXTURES_REQUIRED scene_input
  FIXTURES_SETUP scene_phantom)
add_test(NAME CLI.ScenePhantomHolds
  COMMAND "${ra_python}" "${CMAKE_CURRENT_SOURCE_DIR}/check-scene.py" "${scene}/phantom-out"
    --labels "${scene}/phantom/labels.nii.gz")
set_tests_properties(CLI.ScenePhantomHolds PROPERTIES FIXTURES_REQUIRED scene_phantom
  ENVIRONMENT "${scene_env}" LABELS cli)

# Bad input: the scene is written with the organs that can be built, the rest named, exit 3.
ra_cli_test(SceneUnknownOrgan --exit 3 --stderr "some organs could not be built"
  --json "[f['organ'] for f in d['failures']] == ['nonsense'] and [o['name'] for o in d['organs']] == ['liver', 'gallbladder'] and d['exit_status'] == 3"
  --present "${scene}/unknown-out/scene.glb"
  -- ${ra} scene --labels "${scene}/phantom/labels.nii.gz" --organs liver,gallbladder,nonsense
     --output "${scene}/unknown-out")
set_tests_properties(CLI.SceneUnknownOrgan PROPERTIES FIXTURES_REQUIRED scene_input)
ra_cli_test(SceneSpecksAndAnOrganTooSmall --exit 3 --stderr "label_20: .*"
  --json "[f['label'] for f in d['failures']] == [20] and [(i['label'], i['voxels'], i['became_label']) for i in d['islands_dropped']] == [(5, 2, 0)] and [o['status'] for o in d['organs']] == ['built', 'failed'] and d['organs'][0]['components'] == 1"
  --absent "${scene}/specks-out/label_20"
  -- ${ra} scene --labels "${scene}/inputs/specks.nii.gz" --names "${scene}/phantom/labels.json"
     --organs spleen,20 --output "${scene}/specks-out")
ra_cli_test(SceneKeepIslands
  --json "d['islands_dropped'] == [] and d['min_island_ml'] == 0 and d['organs'][0]['status'] == 'built'"
  -- ${ra} scene --labels "${scene}/inputs/specks.nii.gz" --keep-islands --organs 5
     --output "${scene}/keep-islands-out")
# A sheet one voxel thick through a ball is thinner than the ball's edges: the separation moves
# vertices, not edges, and leaves crossings there. The scene must say so: exit 3, "separated"
# false, the pair in the contacts table. (When the separation learns to split such edges, this
# test asserts the opposite.) Two organs side by side, one much slower than the other: each
# core's loops start and end under the other's.
ra_cli_test(SceneOrgansThatStillCross --exit 3 --stderr "some organs still cross each other"
  --json "not d['separated'] and not d['failures'] and d['exit_status'] == 3 and any(c['after']['crossing_pairs'] > 0 for c in d['contacts'])"
  -- ${ra} scene --labels "${scene}/inputs/sheet.nii.gz" --edge-length 3 --jobs 2
     --output "${scene}/sheet-out")
ra_cli_test(Bad.SceneEmptyMap --fail --stderr "empty.nii.gz: the label map holds no organ"
  --absent "${scene}/empty-out"
  -- ${ra} scene --labels "${scene}/inputs/empty.nii.gz" --output "${scene}/empty-out")
ra_cli_test(Bad.SceneNames --fail --stderr "bad-names.json: entry \"one\" is not a label value"
  --absent "${scene}/bad-names-out"
  -- ${ra} scene --labels "${scene}/phantom/labels.nii.gz" --names "${scene}/inputs/bad-names.json"
     --output "${scene}/bad-names-out")
ra_cli_test(Bad.SceneTwoSources --fail --stderr "excludes"
  -- ${ra} scene --labels "${scene}/phantom/labels.nii.gz" --rtstruct x.dcm --output "${scene}/x")
set_tests_properties(CLI.SceneSpecksAndAnOrganTooSmall CLI.SceneKeepIslands
  CLI.SceneOrgansThatStillCross CLI.Bad.SceneEmptyMap
  CLI.Bad.SceneNames PROPERTIES FIXTURES_REQUIRED scene_inputs)

# Engines take every .glb: the Khronos validator reports no error and no warning.
find_program(RA_NODE node)
if (RA_NODE AND EXISTS "${CMAKE_SOURCE_DIR}/node_modules/gltf-validator")
  add_test(NAME CLI.GltfValidatorAcceptsScene
    COMMAND "${RA_NODE}" "${CMAKE_CURRENT_SOURCE_DIR}/gltf-validate.mjs"
      "${scene}/phantom-out/scene.glb" "${scene}/phantom-out/liver/model.glb"
      "${scene}/phantom-out/gallbladder/model.glb")
  set_tests_properties(CLI.GltfValidatorAcceptsScene PROPERTIES FIXTURES_REQUIRED scene_phantom
    LABELS cli)
  add_test(NAME CLI.GltfValidatorAcceptsDemo
    COMMAND "${RA_NODE}" "${CMAKE_CURRENT_SOURCE_DIR}/gltf-validate.mjs"
      "${work}/demo/liver/model.glb" "${work}/demo/gallbladder/model.glb")
  set_tests_properties(CLI.GltfValidatorAcceptsDemo PROPERTIES DEPENDS CLI.Demo LABELS cli)
else ()
  message(STATUS "RapidAnatomy: no node or node_modules/gltf-validator (npm ci); glTF validator tests not registered")
endif ()

# The scene page in a real browser (Debian's Chromium, driven by npm's puppeteer-core), network
# off: the phantom's scene with the liver clicked, measured and selected in VR on an emulated
# headset (npm's iwer); one organ (`build` writes the page too); 100 organs with hostile names.
if (RA_NODE)
  add_test(NAME WebViewer.Lint
    COMMAND "${RA_NODE}" "${CMAKE_SOURCE_DIR}/node_modules/eslint/bin/eslint.js" --max-warnings 0
      Rendering/WebViewer Testing eslint.config.mjs
    WORKING_DIRECTORY "${CMAKE_SOURCE_DIR}")
  set_tests_properties(WebViewer.Lint PROPERTIES LABELS cli)
endif ()
find_program(RA_CHROMIUM NAMES chromium chromium-browser)
if (RA_NODE AND RA_CHROMIUM AND EXISTS "${CMAKE_SOURCE_DIR}/node_modules/puppeteer-core")
  set(web_test "${RA_NODE}" "${CMAKE_CURRENT_SOURCE_DIR}/web-viewer-test.mjs" --chromium "${RA_CHROMIUM}")
  add_test(NAME CLI.ScenePageInBrowser
    COMMAND ${web_test} --page "${scene}/phantom-out/index.html" --glb "${scene}/phantom-out/scene.glb"
      --organ liver --xr)
  set_tests_properties(CLI.ScenePageInBrowser PROPERTIES FIXTURES_REQUIRED scene_phantom LABELS cli)
  add_test(NAME CLI.OrganPageInBrowser
    COMMAND ${web_test} --page "${work}/demo/gallbladder/index.html"
      --glb "${work}/demo/gallbladder/model.glb" --organ gallbladder)
  set_tests_properties(CLI.OrganPageInBrowser PROPERTIES DEPENDS CLI.Demo LABELS cli)
  add_test(NAME CLI.MakeHostileScenePage
    COMMAND "${ra_python}" "${CMAKE_CURRENT_SOURCE_DIR}/make-web-inputs.py" "${scene}/hostile-page")
  set_tests_properties(CLI.MakeHostileScenePage PROPERTIES FIXTURES_SETUP hostile_page
    ENVIRONMENT "${scene_env}" LABELS cli)
  add_test(NAME CLI.Bad.HostileNamesInScenePage
    COMMAND ${web_test} --page "${scene}/hostile-page/index.html" --glb "${scene}/hostile-page/scene.glb"
      --title-file "${scene}/hostile-page/title.txt" --organ "a & b$<SEMICOLON> c < d > e" --xr)
  set_tests_properties(CLI.Bad.HostileNamesInScenePage PROPERTIES FIXTURES_REQUIRED hostile_page
    LABELS cli)
else ()
  message(STATUS "RapidAnatomy: no node, chromium or node_modules/puppeteer-core; scene page tests not registered")
endif ()

if (RAPIDANATOMY_HAVE_DATA)
  # A real CT's organs as TotalSegmentator labels them, touching as in a body.
  set(ts_organs "liver,gallbladder,stomach,kidney_right,spleen,pancreas,duodenum,colon,inferior_vena_cava,portal_vein_and_splenic_vein,adrenal_gland_right")
  ra_cli_test(SceneTotalSegmentator
    --json "d['separated'] and not d['failures'] and len(d['organs']) == 11 and all(c['after']['crossing_pairs'] == 0 and c['after']['vertices_inside'] == 0 for c in d['contacts']) and any({c['organ_a'], c['organ_b']} == {'gallbladder', 'liver'} and c['before']['crossing_pairs'] > 0 for c in d['contacts'])"
    --present "${scene}/ts-out/liver/model.vtp" --present "${scene}/ts-out/gallbladder/model.vtp"
    -- ${ra} scene --labels "${data}/totalseg-abdomen-3mm-small/labels.nii.gz" --names totalsegmentator
       --organs ${ts_organs} --output "${scene}/ts-out")
  set_tests_properties(CLI.SceneTotalSegmentator PROPERTIES FIXTURES_SETUP scene_ts)
  add_test(NAME CLI.SceneTotalSegmentatorHolds
    COMMAND "${ra_python}" "${CMAKE_CURRENT_SOURCE_DIR}/check-scene.py" "${scene}/ts-out"
      --labels "${data}/totalseg-abdomen-3mm-small/labels.nii.gz")
  set_tests_properties(CLI.SceneTotalSegmentatorHolds PROPERTIES FIXTURES_REQUIRED scene_ts
    ENVIRONMENT "${scene_env}" LABELS cli)
  if (TETGEN)
    add_test(NAME CLI.TetgenAcceptsLiverAndGallbladderTogether
      COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/tetgen-check.sh" "${scene}/ts-out/liver/model.vtp"
        "${scene}/ts-out/gallbladder/model.vtp" "${scene}/tetgen-liver-gallbladder")
    set_tests_properties(CLI.TetgenAcceptsLiverAndGallbladderTogether PROPERTIES
      FIXTURES_REQUIRED scene_ts LABELS cli)
  endif ()
  # Every one of its 41 labels: ribs, cartilages and lung lobes thinner than a few voxels, where
  # a push, a relaxation or a gap draw could fold an organ through itself. The one-voxel middle
  # lobe cannot be built; the other 40 are apart, within their bounds and crack-free as promised.
  ra_cli_test(SceneTotalSegmentatorAllLabels --exit 3
    --json "[f['organ'] for f in d['failures']] == ['lung_middle_lobe_right'] and sum(o['status'] != 'failed' for o in d['organs']) == 40 and all(c['after']['crossing_pairs'] == 0 and c['after']['vertices_inside'] == 0 for c in d['contacts'])"
    -- ${ra} scene --labels "${data}/totalseg-abdomen-3mm-small/labels.nii.gz" --names totalsegmentator
       --output "${scene}/ts-all")
  set_tests_properties(CLI.SceneTotalSegmentatorAllLabels PROPERTIES FIXTURES_SETUP scene_ts_all)
  add_test(NAME CLI.SceneTotalSegmentatorAllLabelsHold
    COMMAND "${ra_python}" "${CMAKE_CURRENT_SOURCE_DIR}/check-scene.py" "${scene}/ts-all"
      --labels "${data}/totalseg-abdomen-3mm-small/labels.nii.gz" --failures 1)
  set_tests_properties(CLI.SceneTotalSegmentatorAllLabelsHold PROPERTIES
    FIXTURES_REQUIRED scene_ts_all ENVIRONMENT "${scene_env}" LABELS cli)
  # The same map with contours a little coarser than its 3 mm voxels (so on the shared grid):
  # other models meet at the same contacts, where the gap draw would bend a lung lobe's
  # triangles out of the angle bounds unless each vertex takes its share within them.
  ra_cli_test(SceneTotalSegmentatorCoarserContours --exit 3
    --json "[f['organ'] for f in d['failures']] == ['lung_middle_lobe_right'] and all(o['status'] == 'failed' or (o['min_angle'] >= 30 and o['max_angle'] <= 120 and o['watertight'] and o['self_intersections'] == 0) for o in d['organs']) and all(c['after']['crossing_pairs'] == 0 and c['after']['vertices_inside'] == 0 for c in d['contacts'])"
    -- ${ra} scene --labels "${data}/totalseg-abdomen-3mm-small/labels.nii.gz" --names totalsegmentator
       --point-spacing 3.01 --output "${scene}/ts-coarser")
  # RT structures overlap on purpose (BODY holds the heart): reported, nothing moved; an ROI
  # without contours is skipped with a warning, and named as a failure when asked for.
  ra_cli_test(SceneRTStructOverlaps --exit 3 --stderr "ROI Areola has no contours.*skipped"
    --json "d['kind'] == 'rtstruct' and [f['organ'] for f in d['failures']] == ['Areola'] and any({c['organ_a'], c['organ_b']} == {'BODY', 'Heart'} and c['after']['vertices_inside'] > 0 for c in d['contacts'])"
    -- ${ra} scene --rtstruct "${data}/dicompyler-breast-rtss/rtss.dcm" --rois BODY,Heart,Areola
       --output "${scene}/rt-out")
endif ()

# Ctrl-C or SIGTERM in the middle of a scene leaves only complete files and says so.
add_test(NAME CLI.SceneInterrupted
  COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/interrupt-check.sh" 3 "${scene}/interrupted-out" --
    ${ra} scene --labels "${scene}/phantom/labels.nii.gz" --output "${scene}/interrupted-out")
set_tests_properties(CLI.SceneInterrupted PROPERTIES FIXTURES_REQUIRED scene_input LABELS cli)

# Cohorts: the Snakemake workflow over three phantoms and a broken file.
find_program(RA_SNAKEMAKE snakemake)
if (RA_SNAKEMAKE)
  add_test(NAME CLI.Cohort
    COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/cohort-test.sh" "$<TARGET_FILE:rapid-anatomy>"
      "${CMAKE_SOURCE_DIR}/workflow/Snakefile" "${work}/cohort")
  set_tests_properties(CLI.Cohort PROPERTIES LABELS cli)
else ()
  message(STATUS "RapidAnatomy: no snakemake; the cohort workflow test is not registered")
endif ()
