# The timing-table tool (tools/timing_table.sh) end to end on a tiny size: one run per scene,
# alternating with a baseline binary (here the same one), so that its table keeps its shape.
add_test(NAME "tools: timing_table"
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli/expect.sh 0
                 "\\| knot \\| 2,880 \\| [0-9.]+ \\| 32x32 \\| [0-9.]+ \\| [0-9.]+ \\| [0-9.]+ \\| [0-9]+ \\| 808 \\| [01] of 1 \\| [0-9.]+ \\| [0-9.]+ \\|"
                 bash ${PROJECT_SOURCE_DIR}/tools/timing_table.sh --runs 1 --frames 1 --sizes 32x32
                 --scenes "sphere knot" --glint $<TARGET_FILE:glint> --baseline $<TARGET_FILE:glint>)
set_tests_properties("tools: timing_table" PROPERTIES ENVIRONMENT "SOURCE=${PROJECT_SOURCE_DIR}")
