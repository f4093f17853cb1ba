# glint golden check: one test per scene in scenes/ (globbed at configure time, so a new
# scene file needs a re-run of cmake), each rendering one scene and comparing it with
# golden/NAME. They are independent: ctest -j runs them in parallel. A scene without its
# golden FAILS (the message says `glint golden update --only NAME`).
if(TARGET glint AND TARGET glint_golden)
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
  glint_cli_test(golden-missing 1 "MISSING .*glint golden update --only" golden check
                 --scenes $SOURCE/scenes --golden test-scratch/golden-cli/empty --shard 1/100)
  # A check that checks nothing must not pass (issue 18).
  glint_cli_test(golden-empty-shard 2 "--shard 100/100 selects no scene" golden check
                 --scenes $SOURCE/scenes --golden $SOURCE/golden --shard 100/100)
endif()

# A deliberately broken renderer must fail the golden check. The fault is made at configure
# time from the real source, with no hook in the renderer: a copy of src/raster/tile.cpp
# with the pixel centre moved from (x + 1/2, y + 1/2) to the pixel's corner (Direct3D 9's
# half-pixel offset, the classic rasterization-rule difference of a port) is compiled into
# glint_golden_fault in place of the real one (its object file defines every symbol of
# tile.cpp.o, so the linker never takes the archive's member).
if(TARGET glint_golden)
  set(fault_source ${PROJECT_SOURCE_DIR}/src/raster/tile.cpp)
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
    file(WRITE ${CMAKE_BINARY_DIR}/golden-fault/tile_pixel_centre.cpp "${fault_patched}")
    add_executable(glint_golden_fault ${PROJECT_SOURCE_DIR}/tests/golden/fault/fault_check.cpp
                                      ${CMAKE_BINARY_DIR}/golden-fault/tile_pixel_centre.cpp)
    target_include_directories(glint_golden_fault PRIVATE ${PROJECT_SOURCE_DIR}/src)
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
endif()
