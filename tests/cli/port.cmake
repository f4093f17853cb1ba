# The GLSL port (ports/gl) held against the goldens (docs/porting.md, "The GLSL port").
#  - "port: render": build/glint-gl renders every scene that has a golden into a candidate
#    folder laid out like golden/ (a fixture);
#  - "port: check": `glint port check` passes it under the shipped port tier
#    (golden/port-manifest.json), structural checks included;
#  - "port: fault NAME": each port bug built into build/faults/glint-gl-NAME must FAIL;
#  - "port: variant NAME": each correct-port variant build/variants/glint-gl-NAME must PASS
#    (or, on the scenes the tier falsely fails today, FAIL) and draw differently from the
#    correct port;
#  - "port: margins table is the study's": docs/porting.md's margins section is what
#    studies/port_study/margins.csv (tools/port_study.sh --update) makes.
# Where no OpenGL 4.5 context can be opened at all these report as skipped (exit 77), with
# the reason, never as passed; where glint-gl could not be built (no EGL at configure time,
# ports/gl/CMakeLists.txt) the same tests exist and skip, each saying why.

# glint_port_tests(PREFIX P TARGET T MISSING REASON FAULTS F... [VALIDATION_FAULTS V...]
#                  [SKIPPED_NAMES N...]): the tests every port gets (glint-vk's too,
# tests/cli/port_vk.cmake), named "P: ...": render (every golden scene into
# test-scratch/P/candidate, a fixture), check (no WARN), same dump as glint (table_knot), and
# one "fault F" per fault build build/faults/T-F rendered on the probe and two of the paper's
# figures (the probe shows every fault; the figures show whether a real scene does): caught by
# the images (expect_fault.sh), or for the VALIDATION_FAULTS by a validation message that
# fails the render (expect_validation_fault.sh). "P: scratch" empties test-scratch/P first (a
# fixture, T_scratch, for every test that writes there). Where T was not built, the same names
# (and SKIPPED_NAMES, the port's own tests) are registered and skip, saying REASON.
function(glint_port_tests)
  cmake_parse_arguments(A "" "PREFIX;TARGET;MISSING" "FAULTS;VALIDATION_FAULTS;SKIPPED_NAMES"
                        ${ARGN})
  if(NOT TARGET ${A_TARGET})
    set(names "render" "check" "same dump as glint (table_knot)" ${A_SKIPPED_NAMES})
    foreach(fault ${A_FAULTS})
      list(APPEND names "fault ${fault}")
    endforeach()
    foreach(name ${names})
      add_test(NAME "${A_PREFIX}: ${name}"
               COMMAND bash -c "echo 'SKIP: ${A_TARGET} was not built: ${A_MISSING}' >&2; exit 77")
      set_tests_properties("${A_PREFIX}: ${name}" PROPERTIES SKIP_RETURN_CODE 77)
    endforeach()
    return()
  endif()
  if(NOT TARGET glint)
    return()
  endif()
  set(P test-scratch/${A_PREFIX})
  # The scratch folder is the build's own: emptied before the port's renders, since
  # render_candidate.sh refuses (never deletes) a non-empty folder it did not mark as its own.
  add_test(NAME "${A_PREFIX}: scratch" COMMAND ${CMAKE_COMMAND} -E rm -rf ${P}
           WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties("${A_PREFIX}: scratch" PROPERTIES FIXTURES_SETUP ${A_TARGET}_scratch)
  add_test(NAME "${A_PREFIX}: render"
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/port/render_candidate.sh
                   $<TARGET_FILE:${A_TARGET}> ${PROJECT_SOURCE_DIR} ${P}/candidate
           WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties("${A_PREFIX}: render" PROPERTIES FIXTURES_SETUP ${A_TARGET}_candidate
                       FIXTURES_REQUIRED ${A_TARGET}_scratch SKIP_RETURN_CODE 77)
  add_test(NAME "${A_PREFIX}: check"
           COMMAND $<TARGET_FILE:glint> port check --candidate ${P}/candidate
                   --golden ${PROJECT_SOURCE_DIR}/golden --junit ${P}/junit.xml
                   --report ${P}/report
           WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  # A correct port must pass without a WARN: a WARN says a figure is worse than the correct
  # ports' worst (docs/porting.md, "What WARN means").
  set_tests_properties("${A_PREFIX}: check" PROPERTIES FIXTURES_REQUIRED ${A_TARGET}_candidate
                       FAIL_REGULAR_EXPRESSION "with warnings|^WARN ")
  # glint and the port write the same frame.json, and projectors.json within the port tier.
  add_test(NAME "${A_PREFIX}: same dump as glint (table_knot)"
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/port/same_dump.sh $<TARGET_FILE:glint>
                   $<TARGET_FILE:${A_TARGET}> ${PROJECT_SOURCE_DIR} ${P}/same-dump table_knot
           WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties("${A_PREFIX}: same dump as glint (table_knot)" PROPERTIES
                       SKIP_RETURN_CODE 77 FIXTURES_REQUIRED ${A_TARGET}_scratch)
  foreach(fault ${A_FAULTS})
    # A fault with its own scenes (the caller's PREFIX_scenes_FAULT: scenes that use the
    # feature) must FAIL each of them (--each); the others are rendered on the probe and
    # two of the paper's figures and must FAIL one.
    set(scenes port_probe fig6_sphere_exclamation table_knot)
    set(each "")
    if(DEFINED ${A_PREFIX}_scenes_${fault})
      set(scenes ${${A_PREFIX}_scenes_${fault}})
      set(each --each)
    endif()
    if(fault IN_LIST A_VALIDATION_FAULTS)
      set(script expect_validation_fault.sh)
      set(before "")
    else()
      set(script expect_fault.sh)
      set(before ${each} $<TARGET_FILE:glint>)
    endif()
    add_test(NAME "${A_PREFIX}: fault ${fault}"
             COMMAND bash ${PROJECT_SOURCE_DIR}/tests/port/${script} ${before}
                     $<TARGET_FILE:${A_TARGET}-${fault}> ${PROJECT_SOURCE_DIR} ${P}/fault-${fault}
                     ${scenes}
             WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
    set_tests_properties("${A_PREFIX}: fault ${fault}" PROPERTIES SKIP_RETURN_CODE 77
                         FIXTURES_REQUIRED ${A_TARGET}_scratch)
  endforeach()
endfunction()

# glint-gl's faults of issue 24's classes, each on two scenes that use its feature.
set(port_scenes_rotation_sign hl_three_lights_overrides hl_ortho_point_controls)
set(port_scenes_intensity_ignored hl_intensity_add hl_add_supersampled)
set(port_scenes_add_as_over hl_intensity_add hl_add_supersampled)
set(port_scenes_resolve_first_sample cover_cartoon_saddle_ortho_supersampled
    cover_gouraud_cylinder_supersampled)
set(port_scenes_ortho_view_negated cover_ortho_phong_two_lights hl_ortho_point_controls)
set(port_scenes_light_colour_ignored cover_ortho_phong_two_lights cover_gouraud_plane_point)
set(port_scenes_gouraud_noperspective knot_gouraud gouraud_slant_plane)
set(port_scenes_depth_range port_probe near_cut_plane)
set(port_scenes_noperspective port_probe hl_coarse_slant)
set(port_scenes_filter_nearest port_probe hl_intensity_add)
set(port_scenes_target_rgba8 port_probe table_knot)
set(variant_names "")
foreach(variant ${GLINT_GL_VARIANTS})
  list(APPEND variant_names "variant ${variant}")
endforeach()
glint_port_tests(PREFIX port TARGET glint-gl MISSING "${GLINT_GL_MISSING}" FAULTS ${GLINT_GL_FAULTS}
                 SKIPPED_NAMES ${variant_names} "half-float candidate" "README quick start"
                               "info --gpu refuses a software device")

# glint-gl's correct-port variants, each on scenes where it changes what is computed, which
# must PASS without a WARN: for filter8 and half_target also hl_intensity_add, which the tier
# FAILED before it forgave a sub-pixel position error and half's relative rounding
# (docs/porting.md, "Margins"); snap4 (4 sub-pixel bits) too, where it does not WARN. After
# --false-fail (none now) the scenes the tier wrongly FAILS a variant on.
if(TARGET glint-gl AND TARGET glint)
  set(vscenes_filter8 table_knot fig6_sphere_exclamation hl_intensity_add)
  set(vscenes_half_target table_knot cover_ortho_phong_two_lights hl_intensity_add)
  set(vscenes_spec_precision cover_ortho_phong_two_lights cover_phong_plane_point)
  set(vscenes_fma port_probe table_knot)
  set(vscenes_snap4 fig6_sphere_circle cover_phong_plane_point port_probe)
  foreach(variant ${GLINT_GL_VARIANTS})
    add_test(NAME "port: variant ${variant}"
             COMMAND bash ${PROJECT_SOURCE_DIR}/tests/port/expect_variant.sh
                     $<TARGET_FILE:glint> $<TARGET_FILE:glint-gl-variant-${variant}>
                     ${PROJECT_SOURCE_DIR} test-scratch/port/candidate
                     test-scratch/port/variant-${variant} ${vscenes_${variant}}
             WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
    set_tests_properties("port: variant ${variant}" PROPERTIES SKIP_RETURN_CODE 77
                         FIXTURES_REQUIRED glint-gl_candidate)
  endforeach()
endif()

# docs/porting.md's margins section is what the committed study CSV makes (no OpenGL needed).
add_test(NAME "port: margins table is the study's"
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tools/port_margins_table.py table
                 ${PROJECT_SOURCE_DIR}/studies/port_study/margins.csv
                 --check ${PROJECT_SOURCE_DIR}/docs/porting.md)

# The correct port's table_knot as a half-float EXR (oiiotool converts it) passes too.
if(TARGET glint-gl AND TARGET glint)
  add_test(NAME "port: half-float candidate"
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/port/half_candidate.sh $<TARGET_FILE:glint>
                   ${PROJECT_SOURCE_DIR} test-scratch/port/candidate test-scratch/port/half
           WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties("port: half-float candidate" PROPERTIES FIXTURES_REQUIRED glint-gl_candidate
                       SKIP_RETURN_CODE 77)
endif()

# tests/port/render_candidate.sh never deletes a folder it did not make (needs no OpenGL).
add_test(NAME "port: render_candidate refuses a folder it did not make"
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/port/render_candidate_refuses.sh
                 ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-scratch/render-candidate-refuses
         WORKING_DIRECTORY ${CMAKE_BINARY_DIR})

# --gpu where only llvmpipe exists: glint-gl's own one-line refusal (skipped on a GPU machine).
if(TARGET glint-gl)
  add_test(NAME "port: info --gpu refuses a software device"
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/port/info_gpu.sh $<TARGET_FILE:glint-gl>)
  set_tests_properties("port: info --gpu refuses a software device" PROPERTIES SKIP_RETURN_CODE 77)
endif()

# The README's "Checking a port" commands, as written, on one scene.
if(TARGET glint-gl AND TARGET glint)
  add_test(NAME "port: README quick start"
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli/readme_port.sh ${PROJECT_SOURCE_DIR}
                   ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/test-scratch/readme-port
           WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties("port: README quick start" PROPERTIES SKIP_RETURN_CODE 77)
endif()
