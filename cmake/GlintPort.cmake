# cmake/GlintPort.cmake -- what every port's build is (ports/<name>, docs/porting.md): a client
# of the library, and a family of executables, the port and its fault and variant builds, that
# tests/cli/port.cmake holds against the goldens.

# glint_client(NAME DEPS ...): a port, ports/NAME, is a client of the library as build/glint
# is: it declares the modules and external libraries it includes (and its targets link
# exactly those: GLINT_CLIENT_DEPS, set in the caller's scope). The declaration goes into
# build/module_graph.txt as "client NAME: ...", which tools/check_module_graph.py holds
# ports/NAME's includes to, and docs/architecture.md draws. Declare it before anything that
# may skip the port's build (a missing system library), so the graph does not depend on it.
function(glint_client name)
  cmake_parse_arguments(C "" "" "DEPS" ${ARGN})
  list(JOIN C_DEPS " " deps)
  set_property(GLOBAL APPEND PROPERTY GLINT_MODULE_GRAPH "client ${name}: ${deps}")
  set(GLINT_CLIENT_DEPS ${C_DEPS} PARENT_SCOPE)
endfunction()

# Faults of the port kit's own computation (src/port/projector.cpp, eqs. 7-8), which a port
# may list among its own: that fault build links the kit's projector compiled with
# GLINT_PORT_FAULT_<NAME> as an object of its own, which the linker takes in place of the
# archive's (the same symbols, defined first). Made once, by the first port that lists it.
set(GLINT_PORT_KIT_FAULTS swap_frame half_width rotation_sign)

# glint_port_builds(NAME RENDERER SOURCE COMMON SOURCES... LINK TARGETS... FAULTS F...
#                   [VARIANTS V...]): ports/NAME's executables, each SOURCE compiled with a
# switch of its own (a compile definition, no run-time hook, the way tests/golden/fault builds
# glint with one), linked with the COMMON sources (what no switch changes, compiled once),
# LINK (what every translation unit of the port compiles with) and GLINT_CLIENT_DEPS:
#  - build/glint-NAME, the port, with no switch;
#  - build/faults/glint-NAME-F, a port bug the goldens must catch: switch FAULT_<F>;
#  - build/variants/glint-NAME-V (target glint-NAME-variant-V), a correct port as real GPUs
#    may compute it within their specs: switch VARIANT_<V>.
# A switch S is GLINT_<NAME>_<S> to the host code and the string GLINT_PORT_SWITCH="S", which a
# port may hand its shaders (glint-gl's do: no list of the shaders' switches is kept but here).
function(glint_port_builds name)
  cmake_parse_arguments(P "" "RENDERER" "COMMON;LINK;FAULTS;VARIANTS" ${ARGN})
  string(TOUPPER ${name} upper_name)
  add_library(glint_${name}_common OBJECT ${P_COMMON})
  target_link_libraries(glint_${name}_common PRIVATE ${P_LINK} ${GLINT_CLIENT_DEPS})
  function(glint_port_executable target switch dir)  # sees this call's arguments
    add_executable(${target} ${P_RENDERER})
    if(switch)
      target_compile_definitions(${target} PRIVATE GLINT_${upper_name}_${switch}
                                                   GLINT_PORT_SWITCH="${switch}")
    endif()
    target_link_libraries(${target} PRIVATE glint_${name}_common ${P_LINK} ${GLINT_CLIENT_DEPS}
                                            glint_large_pages)
    set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${dir})
  endfunction()
  glint_port_executable(glint-${name} "" ${CMAKE_BINARY_DIR})
  foreach(fault ${P_FAULTS})
    string(TOUPPER ${fault} upper)
    glint_port_executable(glint-${name}-${fault} FAULT_${upper} ${CMAKE_BINARY_DIR}/faults)
    if(fault IN_LIST GLINT_PORT_KIT_FAULTS)
      set(projector glint_port_projector_${fault})
      if(NOT TARGET ${projector})
        add_library(${projector} OBJECT ${PROJECT_SOURCE_DIR}/src/port/projector.cpp)
        target_compile_definitions(${projector} PRIVATE GLINT_PORT_FAULT_${upper})
        target_link_libraries(${projector} PRIVATE glint_port)
      endif()
      target_sources(glint-${name}-${fault} PRIVATE $<TARGET_OBJECTS:${projector}>)
    endif()
  endforeach()
  foreach(variant ${P_VARIANTS})
    string(TOUPPER ${variant} upper)
    glint_port_executable(glint-${name}-variant-${variant} VARIANT_${upper} ${CMAKE_BINARY_DIR}/variants)
    set_target_properties(glint-${name}-variant-${variant} PROPERTIES
                          OUTPUT_NAME glint-${name}-${variant})
  endforeach()
endfunction()
