# cmake/GlintCPackDepends.cmake -- read by cpack when it makes the Debian package
# (CPACK_PROJECT_CONFIG_FILE, cmake/GlintInstall.cmake): the package's Depends and
# Recommends from the binaries it holds, as Debian computes them (dpkg-shlibdeps: the package
# owning each shared library a binary loads, at the version its symbols need).
#   Depends     what bin/glint needs;
#   Recommends  what the OpenImageIO module and the ports need beyond that (glint reads
#               EXR and PNG and checks ports without them), Mesa's EGL and GL drivers, which
#               the GLSL port loads through libglvnd at run time, and Mesa's Vulkan drivers
#               (lavapipe), which the Vulkan port's loader finds by their ICD files.
cmake_policy(SET CMP0057 NEW)  # IN_LIST: cpack reads this file without a project
include(${CPACK_GLINT_BINARIES_FILE})

function(glint_shlibdeps out)
  set(dir ${CPACK_PACKAGE_DIRECTORY}/_CPack_Packages/glint-shlibdeps)
  file(MAKE_DIRECTORY ${dir}/debian)
  file(WRITE ${dir}/debian/control "Source: glint\n\nPackage: glint\nArchitecture: any\n")
  execute_process(COMMAND dpkg-shlibdeps -O ${ARGN} WORKING_DIRECTORY ${dir}
                  OUTPUT_VARIABLE text ERROR_VARIABLE errors RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "dpkg-shlibdeps failed on ${ARGN}: ${errors}")
  endif()
  string(REGEX REPLACE "^shlibs:Depends=" "" text "${text}")
  string(STRIP "${text}" text)
  string(REPLACE ", " ";" list "${text}")
  set(${out} "${list}" PARENT_SCOPE)
endfunction()

glint_shlibdeps(depends ${GLINT_CPACK_MAIN_BINARIES})
list(JOIN depends ", " CPACK_DEBIAN_PACKAGE_DEPENDS)
set(recommends)
if(GLINT_CPACK_OPTIONAL_BINARIES)
  glint_shlibdeps(optional ${GLINT_CPACK_OPTIONAL_BINARIES})
  set(have)
  foreach(d ${depends})
    string(REGEX REPLACE " .*" "" name "${d}")
    list(APPEND have ${name})
  endforeach()
  foreach(d ${optional})
    string(REGEX REPLACE " .*" "" name "${d}")
    if(NOT name IN_LIST have)
      list(APPEND recommends "${d}")
    endif()
  endforeach()
  if(GLINT_CPACK_OPTIONAL_BINARIES MATCHES "glint-gl")
    list(APPEND recommends libegl-mesa0 libgl1-mesa-dri)
  endif()
  # The Vulkan port's device when there is no GPU: lavapipe, which the loader finds by its ICD
  # file at run time (not a shared library the binary names).
  if(GLINT_CPACK_OPTIONAL_BINARIES MATCHES "glint-vk")
    list(APPEND recommends mesa-vulkan-drivers)
  endif()
endif()
list(JOIN recommends ", " CPACK_DEBIAN_PACKAGE_RECOMMENDS)
