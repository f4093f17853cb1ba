# glint golden check: one test per scene in scenes/ (globbed at configure time, so a new
# scene file needs a re-run of cmake), each rendering one scene and comparing it with
# golden/NAME. They are independent: ctest -j runs them in parallel. A scene without its
# golden FAILS (the message says `glint golden update --only NAME`).
file(GLOB golden_scenes CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/*.json)
foreach(scene_file ${golden_scenes})
  get_filename_component(scene ${scene_file} NAME_WE)
  add_test(NAME "golden: ${scene}"
           COMMAND $<TARGET_FILE:glint> golden check --only ${scene} --threads 1
                   --scenes ${PROJECT_SOURCE_DIR}/scenes --golden ${PROJECT_SOURCE_DIR}/golden
           WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties("golden: ${scene}" PROPERTIES TIMEOUT 60)
endforeach()

# The command line's own behaviour.
glint_cli_test(golden-no-action 2 "missing argument" golden)
glint_cli_test(golden-bad-action 2 "expected 'check' or 'update'" golden verify)
glint_cli_test(golden-bad-shard 2 "--shard takes K/N" golden check --shard 3/2
               --scenes $SOURCE/scenes --golden $SOURCE/golden)
glint_cli_test(golden-unknown-scene 2 "no scene named 'no_such_scene'" golden check
               --only no_such_scene --scenes $SOURCE/scenes --golden $SOURCE/golden)
glint_cli_test(golden-no-scene-folder 2 "no such scene folder" golden check
               --scenes $SOURCE/no-such-folder)
# A golden folder with its manifest and no scene: every scene is MISSING. A golden folder or
# manifest that is not there is a usage error, as in port check (issue 26).
file(WRITE ${CMAKE_BINARY_DIR}/test-scratch/golden-cli/empty/manifest.json "{}\n")
glint_cli_test(golden-missing 1 "MISSING .*glint golden update --only" golden check
               --scenes $SOURCE/scenes --golden test-scratch/golden-cli/empty --shard 1/100)
glint_cli_test(golden-no-golden-folder 2 "glint golden: /nonexistent: no such golden folder$"
               golden check --scenes $SOURCE/scenes --golden /nonexistent)
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/test-scratch/golden-cli/no-manifest)
glint_cli_test(golden-no-manifest 2 "no-manifest/manifest.json: no such manifest"
               golden check --scenes $SOURCE/scenes --golden test-scratch/golden-cli/no-manifest
               --shard 1/100)
# A check that checks nothing must not pass (issue 18).
glint_cli_test(golden-empty-shard 2 "--shard 100/100 selects no scene" golden check
               --scenes $SOURCE/scenes --golden $SOURCE/golden --shard 100/100)
glint_cli_test(golden-failing-is-for-update 2 "--failing is for update" golden check
               --failing --scenes $SOURCE/scenes --golden $SOURCE/golden)

# The goldens are this code's output bit for bit: `golden update` on a copy of the
# committed golden/ rewrites nothing (issue 15: a fresh clone's update rewrote 30 JSON
# files, stale since the eigensolver change). Then --failing on a copy with one scene's
# image broken re-blesses that scene only.
add_test(NAME "golden: update rewrites nothing"
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli/golden_update.sh $<TARGET_FILE:glint>
                 ${PROJECT_SOURCE_DIR} test-scratch/golden-update
         WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties("golden: update rewrites nothing" PROPERTIES TIMEOUT 120)

# glint port check on the candidate folder written by test_golden's "write the port check CLI
# fixture" (every golden scene, table_knot with its 211-pixel highlight region replaced by
# the base shading).
add_test(NAME "cli: port fixture"
         COMMAND test_golden "--test-case=write the port check CLI fixture"
         WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties("cli: port fixture" PROPERTIES FIXTURES_SETUP glint_port_candidate)
set(P test-scratch/port-cli)
function(glint_port_test name code regex)
  glint_cli_test(port-${name} ${code} "${regex}" ${ARGN})
  set_tests_properties("cli: port-${name}" PROPERTIES FIXTURES_REQUIRED glint_port_candidate)
endfunction()
glint_port_test(lost-highlight 1
                "FAIL table_knot .*211 failing pixels touch each other"
                port check --candidate ${P}/candidate --golden $SOURCE/golden)
glint_port_test(others-pass 0 "^ok: 2 of 2 scenes passed"
                port check --candidate ${P}/candidate --golden $SOURCE/golden
                --only sphere_phong,table_sphere)
glint_port_test(missing 1 "MISSING table_knot: the candidate has none of"
                port check --candidate ${P} --golden $SOURCE/golden --only table_knot)
glint_port_test(no-candidate 2 "--candidate DIR is required" port check --golden $SOURCE/golden)
glint_port_test(bad-candidate 2 "no such folder" port check --candidate ${P}/nope)
glint_port_test(bad-action 2 "expected 'check'" port verify --candidate ${P}/candidate)
glint_port_test(bad-shard 2 "--shard takes K/N" port check --candidate ${P}/candidate
                --golden $SOURCE/golden --shard 0/2)
glint_port_test(unknown-scene 2 "no scene named 'nope'" port check --candidate ${P}/candidate
                --golden $SOURCE/golden --only nope)
glint_port_test(junit 1 "junit: " port check --candidate ${P}/candidate --golden $SOURCE/golden
                --only table_knot --junit ${P}/junit.xml)
glint_port_test(diff-json-ids 1 "integer list differs: golden [0-9]+, new [0-9]+ entries. missing in new \\[[0-9]+\\], added in new \\[\\]"
                diff $SOURCE/golden/table_knot/projectors.json ${P}/projectors-lost-triangle.json)
glint_port_test(diff-json-same 0 "^PASS" diff $SOURCE/golden/table_knot/projectors.json
                ${P}/candidate/table_knot/projectors.json)
glint_port_test(diff-json-vs-image 2 "compare like with like"
                diff $SOURCE/golden/table_knot/projectors.json $SOURCE/golden/table_knot/image.exr)
glint_port_test(diff-png-refused 2 "sRGB PNG .*--decode srgb"
                diff ${P}/table_knot.png $SOURCE/golden/table_knot/image.exr)
glint_port_test(diff-png-decoded 0 "^PASS" diff ${P}/table_knot.png
                $SOURCE/golden/table_knot/image.exr --decode srgb --fail 0.01 --warn 0.01)
add_test(NAME "cli: port shards and report merge"
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli/port_shards.sh $<TARGET_FILE:glint>
                 ${PROJECT_SOURCE_DIR}/golden ${P}/candidate test-scratch/port-shards
         WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties("cli: port shards and report merge" PROPERTIES
                     FIXTURES_REQUIRED glint_port_candidate)

# A deliberately broken renderer must fail the golden check. The fault is made at configure
# time from the real source, with no hook in the renderer: a copy of src/raster/edge.h with
# the pixel centre moved from (x + 1/2, y + 1/2) to the pixel's corner (Direct3D 9's
# half-pixel offset, the classic rasterization-rule difference of a port), found first on the
# include path of the two files that use it, binning.cpp and coverage.cpp, compiled into
# glint_golden_fault in place of the real ones (their object files define every symbol of
# binning.cpp.o and coverage.cpp.o, so the linker never takes the archive's members).
set(fault_source ${PROJECT_SOURCE_DIR}/src/raster/edge.h)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${fault_source})
file(READ ${fault_source} fault_text)
set(fault_from "return int64_t(i) * kSubpixelScale + kSubpixelHalf;")
set(fault_to "return int64_t(i) * kSubpixelScale /* FAULT: pixel centre at the corner */;")
string(REPLACE "${fault_from}" "${fault_to}" fault_patched "${fault_text}")
if(fault_patched STREQUAL fault_text)
  message(WARNING "tests/cli/golden.cmake: '${fault_from}' not found in ${fault_source}: "
                  "the golden fault test needs updating")
  add_test(NAME "golden: fault pixel centre" COMMAND false)
else()
  file(WRITE ${CMAKE_BINARY_DIR}/golden-fault/raster/edge.h "${fault_patched}")
  add_executable(glint_golden_fault ${PROJECT_SOURCE_DIR}/tests/golden/fault/fault_check.cpp
                                    ${PROJECT_SOURCE_DIR}/src/raster/binning.cpp
                                    ${PROJECT_SOURCE_DIR}/src/raster/coverage.cpp)
  target_include_directories(glint_golden_fault BEFORE PRIVATE ${CMAKE_BINARY_DIR}/golden-fault)
  # The rest of raster's private headers: its staged private folder.
  target_include_directories(glint_golden_fault PRIVATE ${CMAKE_BINARY_DIR}/private/raster)
  target_link_libraries(glint_golden_fault PRIVATE glint_golden glint_large_pages)
  set_target_properties(glint_golden_fault PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                                      ${CMAKE_BINARY_DIR}/tests)
  add_test(NAME "golden: fault pixel centre"
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli/expect.sh 0
                   "^FAIL sphere_phong: image: [0-9]+ pixels"
                   $<TARGET_FILE:glint_golden_fault> ${PROJECT_SOURCE_DIR}/scenes
                   ${PROJECT_SOURCE_DIR}/golden sphere_phong
           WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties("golden: fault pixel centre" PROPERTIES
                       ENVIRONMENT "SOURCE=${PROJECT_SOURCE_DIR}")
endif()
# FLIP's figures in the console line (the shipped port manifest computes it; nothing gated).
glint_port_test(flip-figures 0 "^PASS sphere_phong \\(max error 0, 0 pixels over 0.001, largest cluster 0 px, FLIP mean 0, p95 0\\) \\[image.exr computed by the port, projectors.json not provided, curvature.json not provided\\]$"
                port check --candidate ${P}/candidate --golden $SOURCE/golden --only sphere_phong)
add_test(NAME "cli: port check reports name the glint that made them"
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli/report_identity.sh $<TARGET_FILE:glint>
                 ${PROJECT_SOURCE_DIR}/golden ${P}/candidate test-scratch/report-identity
         WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties("cli: port check reports name the glint that made them" PROPERTIES
                     FIXTURES_REQUIRED glint_port_candidate)

# Issue 24's wrong verdicts of port check: documents without the image (MISSING), golden
# files as candidate files (refused, exit 2), golden/ looked up in the working folder.
add_test(NAME "cli: port verdicts"
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli/port_verdicts.sh $<TARGET_FILE:glint>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-scratch/port-verdicts
         WORKING_DIRECTORY ${CMAKE_BINARY_DIR})

# What the goldens cover (issue 24; docs/porting.md, "What the goldens cover"): every key of
# the scene format, every enumerated value and every combination that takes a code path of
# its own in at least two golden scenes (or listed with why none can judge it), and the
# page's table the one build/tools/scene_coverage makes.
add_test(NAME "golden: every scene feature in two goldens"
         COMMAND $<TARGET_FILE:scene_coverage> --scenes ${PROJECT_SOURCE_DIR}/scenes
                 --golden ${PROJECT_SOURCE_DIR}/golden --check
         WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
add_test(NAME "golden: coverage table in docs/porting.md"
         COMMAND $<TARGET_FILE:scene_coverage> --scenes ${PROJECT_SOURCE_DIR}/scenes
                 --golden ${PROJECT_SOURCE_DIR}/golden --page ${PROJECT_SOURCE_DIR}/docs/porting.md
         WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
