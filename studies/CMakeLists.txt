# studies/: programs behind the measurements in the docs, outside the default test run
# (their scripts are tools/*.sh).

# frame_bench: the base pass of a procedural scene, timed, without writing images
# (studies/perf/frame_bench.cpp). Linked with --as-needed so that it carries no OpenImageIO
# at run time, for valgrind.
add_executable(frame_bench perf/frame_bench.cpp)
target_link_libraries(frame_bench PRIVATE glint_render glint_scene glint_shading glint_raster
  glint_mesh glint_core)
target_link_options(frame_bench PRIVATE -Wl,--as-needed)
set_target_properties(frame_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools)

# search_bench: the specular-point search of a procedural scene's mesh, timed, for valgrind as
# frame_bench is (studies/perf/search_bench.cpp). build/tools/search_bench.
add_executable(search_bench perf/search_bench.cpp)
target_link_libraries(search_bench PRIVATE glint_scene glint_highlight glint_mesh glint_core)
target_link_options(search_bench PRIVATE -Wl,--as-needed)
set_target_properties(search_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools)

# pool_handoff: one ThreadPool::run's cost beside its chunks (studies/perf/pool_handoff.cpp), for
# studies/perf/frame_overheads.py. build/tools/pool_handoff.
add_executable(pool_handoff perf/pool_handoff.cpp)
target_link_libraries(pool_handoff PRIVATE glint_core)
set_target_properties(pool_handoff PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools)

# vcpu_probe: how the first two CPUs share work and data (cache-line hand-offs, remote lines,
# private buffers written side by side), for reading 2-thread timings
# (studies/perf/vcpu_probe.cpp, docs/performance.md). build/tools/vcpu_probe.
add_executable(vcpu_probe perf/vcpu_probe.cpp)
target_link_libraries(vcpu_probe PRIVATE Threads::Threads)
set_target_properties(vcpu_probe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools)

# port_study: a port's error by kind of pixel (silhouette, texture border, interior), for
# tools/port_study.sh and docs/porting.md. build/tools/port_study.
add_executable(port_study port_study/port_study.cpp)
set_target_properties(port_study PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools)
target_link_libraries(port_study PRIVATE glint_image glint_core nlohmann_json::nlohmann_json)

# llvmpipe_bench: the benchmark peer (Mesa's llvmpipe drawing the same Blinn-Phong frame), on
# the GL port's context (ports/gl's glint_gl_kit); not built where that is not.
if(TARGET glint_gl_kit)
  add_executable(llvmpipe_bench
    llvmpipe_bench/main.cpp
    llvmpipe_bench/blinn_phong_pass.cpp
    llvmpipe_bench/workload_scene.cpp)
  # build/tools/llvmpipe_bench, beside nothing of glint's own.
  set_target_properties(llvmpipe_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools)
  target_include_directories(llvmpipe_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(llvmpipe_bench PRIVATE glint_gl_kit glint_scene glint_mesh glint_image
    glint_core nlohmann_json::nlohmann_json glm::glm)
endif()

# scene_coverage: which features of the scene format the goldens judge (docs/porting.md, "What
# the goldens cover"; ctest "golden: every scene feature in two goldens"). build/tools/scene_coverage.
add_executable(scene_coverage coverage/scene_coverage.cpp)
target_link_libraries(scene_coverage PRIVATE glint_scene glint_core nlohmann_json::nlohmann_json)
set_target_properties(scene_coverage PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools)

# pool_trace: a frame's pool runs, who ran which chunk and who waited where, from the pool's
# probe (studies/perf/pool_trace.cpp; issue 27, goal 3). build/tools/pool_trace.
add_executable(pool_trace perf/pool_trace.cpp)
target_link_libraries(pool_trace PRIVATE glint_render glint_scene glint_core)
set_target_properties(pool_trace PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools)
