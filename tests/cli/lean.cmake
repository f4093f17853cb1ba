# Issue 17 (leave out what a run does not need) and the image readers' failure modes:
# tests/cli/lean.sh and tests/cli/bad_images.sh, each one test.
if(TARGET glint)
  foreach(script lean bad_images)
    add_test(NAME "cli: ${script}"
             COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli/${script}.sh $<TARGET_FILE:glint>
                     ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-scratch/cli-${script}
             WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  endforeach()
endif()
