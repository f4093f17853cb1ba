# Fuzzing (tests/fuzz/fuzz_targets.h). Always: fuzz_replay, built with the normal compiler,
# which ctest runs over the seed corpora and the kept findings. With GLINT_FUZZ=ON (clang,
# tools/fuzz.sh): one libFuzzer program per target, fuzz_<target>.
set(fuzz_targets off obj ply scene image compare_json report_part manifest projectors curvature)
set(fuzz_libs glint_mesh glint_scene glint_image glint_golden)

add_executable(fuzz_replay ${CMAKE_CURRENT_SOURCE_DIR}/replay.cpp
                           ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_targets.cpp)
target_link_libraries(fuzz_replay PRIVATE ${fuzz_libs} glint_large_pages)
# The candidate-document targets judge against golden/fig7_knot_cartoon.
target_compile_definitions(fuzz_replay PRIVATE GLINT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(fuzz_replay PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
foreach(t ${fuzz_targets})
  set(paths ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${t})
    list(APPEND paths ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${t})
  endif()
  # Under 4 GiB of address space: an input that makes a reader allocate for a claim the
  # file cannot back meets bad_alloc, which the target reports as a finding.
  # (Not under ASan, which reserves terabytes of address space for its shadow.)
  if(GLINT_SANITIZE)
    add_test(NAME "fuzz: replay ${t}" COMMAND fuzz_replay ${t} ${paths})
  else()
    add_test(NAME "fuzz: replay ${t}"
             COMMAND bash -c "ulimit -v 4194304 && exec \"$0\" \"$@\"" $<TARGET_FILE:fuzz_replay> ${t} ${paths})
  endif()
endforeach()

if(GLINT_FUZZ)
  foreach(t ${fuzz_targets})
    add_executable(fuzz_${t} ${CMAKE_CURRENT_SOURCE_DIR}/libfuzzer_main.cpp
                             ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_targets.cpp)
    target_compile_definitions(fuzz_${t} PRIVATE GLINT_FUZZ_TARGET=${t}
                                                 GLINT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    target_link_libraries(fuzz_${t} PRIVATE ${fuzz_libs})
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    set_target_properties(fuzz_${t} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  endforeach()
endif()
