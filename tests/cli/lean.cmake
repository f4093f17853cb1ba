# Issue 17 (leave out what a run does not need) and the image readers' failure modes:
# tests/cli/lean.sh and tests/cli/bad_images.sh, each one test.
if(TARGET glint)
  foreach(script lean bad_images)
    add_test(NAME "cli: ${script}"
             COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli/${script}.sh $<TARGET_FILE:glint>
                     ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-scratch/cli-${script}
             WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
    # ASan reserves terabytes of address space for its shadow, so bad_images.sh's address
    # space cap cannot apply in a sanitizer build; the script says so and keeps the rest.
    if(GLINT_SANITIZE)
      set_tests_properties("cli: ${script}" PROPERTIES ENVIRONMENT GLINT_SANITIZE=1)
    endif()
  endforeach()
endif()
