# The error-against-time study (issue 20; tools/error_vs_time.sh, docs/error-vs-time.md).
# "study: error_vs_time --quick" runs the reduced grid of every part into
# <build>/error-vs-time-quick and fails when studies/error_vs_time/check.py finds a table missing a
# column or a configuration, or a figure that is not a finite number. Label "study": the
# slowest test of the suite (about a minute on 2 loaded cores); `ctest -LE study` leaves it out.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
# The two quick studies' time limit: 300 s, three times that under ASan and UBSan, whose
# programs run several times slower (error_vs_time --quick took 217 s on an idle machine
# and ran past 300 s at load 12 in a sanitizer run).
set(glint_study_timeout 300)
if(GLINT_SANITIZE)
  set(glint_study_timeout 900)
endif()
add_test(NAME "study: error_vs_time --quick"
         COMMAND ${CMAKE_COMMAND} -E env BUILD=${CMAKE_BINARY_DIR}
                 bash ${PROJECT_SOURCE_DIR}/tools/error_vs_time.sh --quick
                 --out ${CMAKE_BINARY_DIR}/error-vs-time-quick
         WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties("study: error_vs_time --quick" PROPERTIES LABELS "study"
                     TIMEOUT ${glint_study_timeout})
# check.py itself: a NaN, a missing configuration and a missing column each fail it.
add_test(NAME "study: check.py refuses a NaN, a missing configuration, a missing column"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_refuses.sh
                 ${PROJECT_SOURCE_DIR}/studies/error_vs_time/check.py ${CMAKE_CURRENT_BINARY_DIR}/check)
set_tests_properties("study: check.py refuses a NaN, a missing configuration, a missing column"
                     PROPERTIES LABELS "study")
# What the footprint, image and work parts compute their errors with (exr.py's ZIP decoding,
# the image part's figures against `glint diff --json`, IoU and the 2 x 2 box by hand).
add_test(NAME "study: the frame parts' figures against glint diff and by hand"
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/studies/error_vs_time/test_frame_parts.py
                 $<TARGET_FILE:glint>
         WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties("study: the frame parts' figures against glint diff and by hand"
                     PROPERTIES LABELS "study")
# studies/perf/speed_table.py, the command behind docs/performance.md's tables and plots (issue
# 27), runs every part on tiny inputs and prints finite figures (about 15 s on 2 loaded cores;
# its numbers mean nothing: the page's come from a full run on an idle machine).
add_test(NAME "perf: speed_table --quick"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/speed_table_quick.sh $<TARGET_FILE:glint>
                 ${CMAKE_CURRENT_BINARY_DIR}/speed-table-quick
         WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties("perf: speed_table --quick" PROPERTIES LABELS "study"
                     TIMEOUT ${glint_study_timeout})
# studies/perf/stage_ab.py, the paired A/B of two builds behind the figures of issue 27's steps:
# it runs and prints a finite paired ratio for every stage asked (one run of two frames: the
# figure means nothing).
add_test(NAME "perf: stage_ab smoke"
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/studies/perf/stage_ab.py
                 $<TARGET_FILE:glint> $<TARGET_FILE:glint> --scene
                 ${PROJECT_SOURCE_DIR}/scenes/table_sphere.json --runs 1 --frames 2
                 --stages frame_ms,point_search
         WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties("perf: stage_ab smoke" PROPERTIES LABELS "study"
  PASS_REGULAR_EXPRESSION "\\| point_search \\| [0-9.]+ \\([0-9.-]+\\) \\| [0-9.]+ \\([0-9.-]+\\) \\| [0-9]+\\.[0-9]+ \\(")
# stage_ab.py --threads-b runs B at another thread count: the header names the counts that
# `glint bench` reports each side ran with (a B run at A's count fails the pattern).
add_test(NAME "perf: stage_ab --threads-b"
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/studies/perf/stage_ab.py
                 $<TARGET_FILE:glint> $<TARGET_FILE:glint> --scene
                 ${PROJECT_SOURCE_DIR}/scenes/table_sphere.json --runs 1 --frames 2
                 --threads 1 --threads-b 2 --stages frame_ms
         WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties("perf: stage_ab --threads-b" PROPERTIES LABELS "study"
  PASS_REGULAR_EXPRESSION "A 1 thread\\(s\\), B 2, ")
# studies/perf/pool_trace (the pool's probe, issue 27's goal 3): the 128 x 128 sphere's frame
# (after the warm-up: its one point's search beside the vertex stage) is 2 pooled runs (the
# search, projector and highlight geometry beside the vertex stage and setup, then the tiles),
# the same in every frame, and the runs' times from the same events as glint bench
# --pool-timing's are those 40 runs' (a few frames: the times mean nothing).
add_test(NAME "perf: pool_trace smoke"
         COMMAND $<TARGET_FILE:pool_trace> ${PROJECT_SOURCE_DIR}/scenes/table_sphere.json 128 128 2 20
         WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties("perf: pool_trace smoke" PROPERTIES LABELS "study" TIMEOUT 60
  PASS_REGULAR_EXPRESSION "2 threads, 20 frames: 2 pooled runs a frame \\(20 of 20 frames alike\\).*wall time a frame [0-9.]+ ms, their tails [0-9.]+ ms .*, 40 runs\\..*\\| 1 \\| 17 \\| [0-9.]+ \\| [0-9.]+ \\|.*\\| 2 \\| 4 \\| [0-9.]+ \\| [0-9.]+ \\|")
# studies/perf/knot1_state.py (the knot1.off row): runs both programs round by round and prints
# finite rank correlations (two short rounds: the figures mean nothing).
add_test(NAME "perf: knot1_state smoke"
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/studies/perf/knot1_state.py
                 --glint $<TARGET_FILE:glint> --build ${CMAKE_BINARY_DIR} --rounds 2 --frames 12
         WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties("perf: knot1_state smoke" PROPERTIES LABELS "study" TIMEOUT 120
  PASS_REGULAR_EXPRESSION "glint's frame [+-][0-9.]+, llvmpipe's [+-][0-9.]+, the ratio [+-][0-9.]+")
# studies/error_vs_time/coherence_events.py (issue 28's coherence): on fig. 8's frames 16:19
# both footprints give the same projectors and, the tracker's gate counting in eq. 8's
# half-sizes for both (highlight/tracking.h), the same events (the two maximum points born at
# frame 18 are paper's split of projector 4 in both runs; with the gate in the drawn box's
# half-sizes traced called them appeared); the drawn boxes' jumps (footprint_step) with the
# empty box: a traced projector whose rays find no region draws nothing (6 of 48 here), so one
# step stops drawing (frame 17), one starts (19) and 3 draw in neither frame, counted apart
# from the size changes (with eq. 8's whole box in their place, as to 942d3c7, the traced row
# reads 35 steps all drawn and a largest size change of 5.937); and the walks go on through a
# fold (with the walks stopping where the section turns back, as to 5a18448: 0.013 / 0.403,
# 0.088 / 0.488, 0.016 / 0.526).
add_test(NAME "study: coherence_events, fig8's frames 16:19 on one ruler"
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/studies/error_vs_time/coherence_events.py
                 --glint $<TARGET_FILE:glint> --frames 16:19
         WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties("study: coherence_events, fig8's frames 16:19 on one ruler"
  PROPERTIES LABELS "study" PASS_REGULAR_EXPRESSION
  "every frame 16:19: yes.*events differ \\(gate 2 x eq. 8's half-sizes for both footprints\\): none\\..*\\| paper \\| 35 \\| 35 \\| 0 / 0 \\| 0 \\| 0\\.001 / 0\\.010 \\| 0\\.036 / 0\\.104 \\| 0\\.000 / 0\\.000 \\|.*\\| traced \\| 35 \\| 30 \\| 1 / 1 \\| 3 \\| 0\\.013 / 0\\.327 \\| 0\\.089 / 0\\.475 \\| 0\\.015 / 0\\.505 \\|.*draw nothing \\(their rays found no region\\): 6 of 48 projectors")
# studies/error_vs_time/footprint_ab.py --paper (issue 28's frame-time goal, traced against
# paper on each build): one short pair on table_head, the build against itself; it must print
# both builds' paired traced / paper ratio with its range and the highlight fragment counts.
add_test(NAME "study: footprint_ab --paper smoke"
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/studies/error_vs_time/footprint_ab.py
                 --before $<TARGET_FILE:glint> --after $<TARGET_FILE:glint> --reps 1 --quick --paper
                 --scenes table_head --meshes ${CMAKE_BINARY_DIR}/meshes
         WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties("study: footprint_ab --paper smoke" PROPERTIES LABELS "study" TIMEOUT 120
  PASS_REGULAR_EXPRESSION "table_head: frame after / before [0-9.]+ \\(paired median of 1, [0-9.]+-[0-9.]+\\).*table_head: before: traced / paper [0-9.]+ \\([0-9.]+-[0-9.]+\\).*highlight fragments [0-9]+ / [0-9]+.*table_head: after: traced / paper ")
# studies/error_vs_time/polish_replay.py replays the traced footprint's polish from dumped ray
# extents (the figures of docs/highlights.md's session 18): it fails unless its replay at
# glint's own stop gives glint's dumped half-sizes to 1e-9 (three procedural scenes, s_t 0.9).
add_test(NAME "study: polish_replay reproduces glint's polish"
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/studies/error_vs_time/polish_replay.py
                 --glint $<TARGET_FILE:glint> --meshes ${CMAKE_BINARY_DIR}/meshes
                 --scenes footprint_torus,footprint_ellipsoid,footprint_knot --thresholds 0.9
                 --tolerances 1e-5
         WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties("study: polish_replay reproduces glint's polish" PROPERTIES LABELS "study")
