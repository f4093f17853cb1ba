# The Vulkan port (ports/vk) held against the goldens under the validation layer (docs/
# porting.md, "The Vulkan port"). glint-vk runs with VK_LAYER_KHRONOS_validation and
# synchronization validation unless told otherwise, and any message of the layer fails the
# run, so every render below is also a validation run.
#  - "vk: render": build/glint-vk renders every scene that has a golden into a candidate
#    folder laid out like golden/ (`--dump`: the image, its own compute-shader points and
#    projectors; tests/port/render_candidate.sh, the GL port's too; a fixture);
#  - "vk: check": `glint port check` passes it under the shipped port tier;
#  - "vk: same dump as glint (table_knot)": glint-vk's --dump and `glint render --dump`'s
#    agree (frame.json identical, projectors.json within the tier: tests/port/same_dump.sh);
#  - "vk: unseen scenes": two scenes no golden holds, glint's render the reference, passed with
#    every figure at most a third of its threshold (tests/port/unseen_scenes.sh);
#  - "vk: fault NAME": each Vulkan-specific port bug built into build/faults/glint-vk-NAME must
#    FAIL: by the images (glint port check exits 1) or, for the barriers, which change no
#    pixel on lavapipe, by a validation message that fails the render;
#  - "vk: ..." doctest cases (tests/vk): the shader interfaces against their C++ side.
# Where no Vulkan device (or no validation layer) can be opened these report as skipped (exit
# 77) with the reason, never as passed; where glint-vk could not be built (no Vulkan headers or
# glslc at configure time, ports/vk/CMakeLists.txt) the same tests exist and skip, each saying
# why.
# (glint_port_tests is tests/cli/port.cmake's, included before this file.)
glint_port_tests(PREFIX vk TARGET glint-vk MISSING "${GLINT_VK_MISSING}" FAULTS ${GLINT_VK_FAULTS}
                 VALIDATION_FAULTS missing_barrier barrier_stage object_leak
                 SKIPPED_NAMES "unseen scenes" "uniform layouts")
if(TARGET glint-vk)
  # The shader interfaces against their C++ side, read out of the SPIR-V: needs no device.
  add_executable(test_vk ${PROJECT_SOURCE_DIR}/tests/vk/uniform_layout_test.cpp
    ${PROJECT_SOURCE_DIR}/ports/vk/spirv.cpp ${PROJECT_SOURCE_DIR}/tests/doctest_main.cpp)
  set_target_properties(test_vk PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  target_link_libraries(test_vk PRIVATE glint_vk_build doctest::doctest glint_port glint_large_pages)
  glint_doctest(test_vk "vk: ")
  add_test(NAME "vk: unseen scenes"
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/port/unseen_scenes.sh $<TARGET_FILE:glint>
                   $<TARGET_FILE:glint-vk> ${PROJECT_SOURCE_DIR} test-scratch/vk/unseen
           WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties("vk: unseen scenes" PROPERTIES SKIP_RETURN_CODE 77
                       FIXTURES_REQUIRED glint-vk_scratch)
endif()
