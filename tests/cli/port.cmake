# The GLSL port (ports/gl) held against the goldens (docs/porting.md, "The GLSL port").
#  - "port: render": build/glint-gl renders every scene that has a golden into a candidate
#    folder laid out like golden/ (a fixture);
#  - "port: check": `glint port check` passes it under the shipped port tier
#    (golden/port-manifest.json), structural checks included;
#  - "port: fault NAME": each port bug built into build/faults/glint-gl-NAME must FAIL.
# Where no OpenGL 4.5 context can be opened at all these report as skipped (exit 77), with
# the reason, never as passed; where glint-gl could not be built (no EGL at configure time,
# ports/gl/CMakeLists.txt) the same tests exist and skip, each saying why.
if(NOT TARGET glint-gl)
  set(names "render" "check" "same dump as glint (table_knot)")
  foreach(fault ${GLINT_GL_FAULTS})
    list(APPEND names "fault ${fault}")
  endforeach()
  foreach(name ${names})
    add_test(NAME "port: ${name}"
             COMMAND bash -c "echo 'SKIP: glint-gl was not built: ${GLINT_GL_MISSING}' >&2; exit 77")
    set_tests_properties("port: ${name}" PROPERTIES SKIP_RETURN_CODE 77)
  endforeach()
elseif(TARGET glint)
  set(P test-scratch/port)
  add_test(NAME "port: render"
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/port/render_candidate.sh
                   $<TARGET_FILE:glint-gl> ${PROJECT_SOURCE_DIR} ${P}/candidate
           WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties("port: render" PROPERTIES FIXTURES_SETUP glint_gl_candidate
                       SKIP_RETURN_CODE 77)
  add_test(NAME "port: check"
           COMMAND $<TARGET_FILE:glint> port check --candidate ${P}/candidate
                   --golden ${PROJECT_SOURCE_DIR}/golden --junit ${P}/junit.xml
                   --report ${P}/report
           WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties("port: check" PROPERTIES FIXTURES_REQUIRED glint_gl_candidate)
  # glint and the port write the same frame.json, and projectors.json within the port tier.
  add_test(NAME "port: same dump as glint (table_knot)"
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/port/same_dump.sh $<TARGET_FILE:glint>
                   $<TARGET_FILE:glint-gl> ${PROJECT_SOURCE_DIR} ${P}/same-dump table_knot
           WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties("port: same dump as glint (table_knot)" PROPERTIES SKIP_RETURN_CODE 77)
  # The scenes each fault is rendered on: the probe (which shows every fault) and two of the
  # paper's figures, so that a fault is caught on a real scene where it can be.
  foreach(fault ${GLINT_GL_FAULTS})
    add_test(NAME "port: fault ${fault}"
             COMMAND bash ${PROJECT_SOURCE_DIR}/tests/port/expect_fault.sh
                     $<TARGET_FILE:glint> $<TARGET_FILE:glint-gl-${fault}> ${PROJECT_SOURCE_DIR}
                     ${P}/fault-${fault} port_probe fig6_sphere_exclamation table_knot
             WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
    set_tests_properties("port: fault ${fault}" PROPERTIES SKIP_RETURN_CODE 77)
  endforeach()
endif()
