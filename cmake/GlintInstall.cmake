# cmake/GlintInstall.cmake -- `cmake --install` and `cpack -G DEB` (README, "Installing").
#
# Installs:
#   bin/glint, bin/glint-gl (the GLSL port) and bin/glint-vk (the Vulkan port), each when built
#   LIBDIR/glint/glint_oiio.so (the OpenImageIO module; glint finds it there, relative to
#     its own executable: src/image/oiio_module.cpp)
#   LIBDIR/libglint_*.a and include/glint/<module>/*.h (every module: they link each other)
#   LIBDIR/cmake/glint/glintConfig.cmake, glintConfigVersion.cmake, glintTargets*.cmake:
#     find_package(glint CONFIG REQUIRED) gives glint::core .. glint::port (glint::diff,
#     glint::golden, glint::render are what a port's test harness links; glint::port, the port kit)
#   LIBDIR/pkgconfig/glint.pc
# Tested by ctest "install: a consumer project builds against the installed tree" and
# "install: the Debian package runs from a scratch root" (tests/install/).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# The OpenImageIO module's folder, and the way from bin/ to it, which glint takes from its own
# executable's place so that an installed tree can be moved (a package unpacked anywhere).
set(GLINT_OIIO_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/glint)
file(RELATIVE_PATH glint_bin_to_oiio /prefix/${CMAKE_INSTALL_BINDIR} /prefix/${GLINT_OIIO_INSTALL_DIR})
target_compile_definitions(glint_image PRIVATE GLINT_OIIO_INSTALL_SUBDIR="${glint_bin_to_oiio}")

set(glint_libraries core mesh curvature highlight raster image shading scene render diff golden port)
set(glint_library_targets)
foreach(m ${glint_libraries})
  set_target_properties(glint_${m} PROPERTIES EXPORT_NAME ${m})
  list(APPEND glint_library_targets glint_${m})
endforeach()

# A sanitizer build's libraries need the sanitizers' runtimes wherever they are linked: a
# consumer of the installed tree gets the link option with glint::core.
if(GLINT_SANITIZE)
  target_link_options(glint_core INTERFACE -fsanitize=address,undefined)
endif()

install(TARGETS glint RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(port glint-gl glint-vk)
  if(TARGET ${port})
    install(TARGETS ${port} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
endforeach()
if(TARGET glint_oiio)
  install(TARGETS glint_oiio LIBRARY DESTINATION ${GLINT_OIIO_INSTALL_DIR})
endif()
install(TARGETS ${glint_library_targets} EXPORT glintTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/glint DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(glint_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/glint)
install(EXPORT glintTargets NAMESPACE glint:: DESTINATION ${glint_cmake_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/glintConfig.cmake.in
  ${CMAKE_BINARY_DIR}/cmake/glintConfig.cmake INSTALL_DESTINATION ${glint_cmake_dir})
# 0.x: a minor version may change the API, so only the same major.minor is compatible.
write_basic_package_version_file(${CMAKE_BINARY_DIR}/cmake/glintConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/cmake/glintConfig.cmake
              ${CMAKE_BINARY_DIR}/cmake/glintConfigVersion.cmake
        DESTINATION ${glint_cmake_dir})

# pkg-config: the libraries in link order (a module before those it uses), the system ones
# through their own .pc files where Debian ships one, the rest (CGAL's GMP and MPFR) by name;
# the prefix is found from the .pc file's own place (${pcfiledir}), so the tree may move.
set(glint_pc_libs "")
foreach(m port golden diff render scene shading image raster highlight curvature mesh core)
  string(APPEND glint_pc_libs " -lglint_${m}")
endforeach()
# A sanitizer build's libraries need the sanitizers' runtimes at link time, as glint::core
# carries them for CMake consumers.
if(GLINT_SANITIZE)
  string(APPEND glint_pc_libs " -fsanitize=address,undefined")
endif()
file(RELATIVE_PATH glint_pc_to_prefix /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
configure_file(${PROJECT_SOURCE_DIR}/cmake/glint.pc.in ${CMAKE_BINARY_DIR}/glint.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/glint.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# The Debian package (cpack -G DEB, in the build folder). Its Depends are the packages that
# own the shared libraries glint links, as dpkg-shlibdeps finds them when the package is made
# (cmake/GlintCPackDepends.cmake); the OpenImageIO module's and the GLSL port's go to
# Recommends, since glint runs without them (other image formats, the port), and the headers'
# libraries to Suggests (building against the installed libraries).
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME glint)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "glint maintainers <glint@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "deterministic CPU reference rasterizer for stylized specular highlights")
set(CPACK_PACKAGE_DESCRIPTION
    "glint renders the stylized highlights of Lee and Choi (2006) as ground truth for golden-image CI and GPU ports, and checks a port's outputs against its goldens (glint port check, FLIP, JUnit, sharded reports).")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_PACKAGE_SUGGESTS
    "libcgal-dev, libeigen3-dev, libglm-dev, nlohmann-json3-dev, libopenexr-dev, libpng-dev, pkg-config")
set(GLINT_CPACK_MAIN_BINARIES $<TARGET_FILE:glint>)
set(GLINT_CPACK_OPTIONAL_BINARIES "")
if(TARGET glint_oiio)
  list(APPEND GLINT_CPACK_OPTIONAL_BINARIES $<TARGET_FILE:glint_oiio>)
endif()
foreach(port glint-gl glint-vk)
  if(TARGET ${port})
    list(APPEND GLINT_CPACK_OPTIONAL_BINARIES $<TARGET_FILE:${port}>)
  endif()
endforeach()
file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/cmake/GlintCPackBinaries.cmake CONTENT
"set(GLINT_CPACK_MAIN_BINARIES \"${GLINT_CPACK_MAIN_BINARIES}\")
set(GLINT_CPACK_OPTIONAL_BINARIES \"${GLINT_CPACK_OPTIONAL_BINARIES}\")
")
set(CPACK_PROJECT_CONFIG_FILE ${PROJECT_SOURCE_DIR}/cmake/GlintCPackDepends.cmake)
set(GLINT_CPACK_BINARIES_FILE ${CMAKE_BINARY_DIR}/cmake/GlintCPackBinaries.cmake)
set(CPACK_GLINT_BINARIES_FILE ${GLINT_CPACK_BINARIES_FILE})
include(CPack)
