# tests/module_graph/probe.cmake -- cmake -DBUILD=<build folder> -P probe.cmake
# Builds the two probe targets of tests/CMakeLists.txt: graph_probe_declared must compile,
# graph_probe_undeclared must fail, and fail because the undeclared module's header is not
# found (not for any other reason).
foreach(target graph_probe_declared graph_probe_undeclared)
  execute_process(COMMAND ${CMAKE_COMMAND} --build ${BUILD} --target ${target}
                  RESULT_VARIABLE rc_${target} OUTPUT_VARIABLE out_${target}
                  ERROR_VARIABLE out_${target})
endforeach()
if(NOT rc_graph_probe_declared EQUAL 0)
  message(FATAL_ERROR "the control probe (raster including core) failed to build:\n"
                      "${out_graph_probe_declared}")
endif()
if(rc_graph_probe_undeclared EQUAL 0)
  message(FATAL_ERROR "raster's probe included glint/mesh/triangle_mesh.h, which raster does "
                      "not declare, and it compiled: the module graph is not enforced")
endif()
if(NOT out_graph_probe_undeclared MATCHES "glint/mesh/triangle_mesh.h: No such file")
  message(FATAL_ERROR "the undeclared probe failed, but not for the missing header:\n"
                      "${out_graph_probe_undeclared}")
endif()
message(STATUS "undeclared include refused: glint/mesh/triangle_mesh.h from raster")
