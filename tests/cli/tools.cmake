# The timing-table tool (tools/timing_table.sh) end to end on a tiny size: one run per scene,
# alternating with a baseline binary (here the same one), so that its table keeps its shape and
# each knot row its own paper figure (6 regions: 808 FPS; 7: 750).
foreach(row "knot6;6;808" "knot;7;750")
  list(GET row 0 scene)
  list(GET row 1 regions)
  list(GET row 2 fps)
  add_test(NAME "tools: timing_table ${scene}"
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli/expect.sh 0
                   "\\| ${scene} \\| 2,880 \\| ${regions} \\| 32x32 \\| [0-9.]+ \\| [0-9.]+ \\| [0-9.]+ \\| [0-9]+ \\| ${fps} \\| [01] of 1 \\| [0-9.]+ \\| [0-9.]+ \\|"
                   bash ${PROJECT_SOURCE_DIR}/tools/timing_table.sh --runs 1 --frames 1 --sizes 32x32
                   --scenes "${scene}" --glint $<TARGET_FILE:glint> --baseline $<TARGET_FILE:glint>)
  set_tests_properties("tools: timing_table ${scene}" PROPERTIES ENVIRONMENT "SOURCE=${PROJECT_SOURCE_DIR}")
endforeach()
