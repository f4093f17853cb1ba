# cmake/GlintCommit.cmake -- run at every build (cmake -P, target glint_commit): writes OUT, a
# header defining GLINT_COMMIT, the source checkout's commit ("abc123def456", "-dirty" when a
# tracked file differs from it), or GLINT_COMMIT when given (a package built from a tarball),
# else "unknown". OUT is rewritten only when its text changes, so nothing recompiles without
# cause.
if(NOT DEFINED COMMIT OR COMMIT STREQUAL "")
  execute_process(COMMAND git -C ${SOURCE} rev-parse --short=12 HEAD OUTPUT_VARIABLE COMMIT
                  ERROR_QUIET RESULT_VARIABLE rc OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT rc EQUAL 0 OR COMMIT STREQUAL "")
    set(COMMIT unknown)
  else()
    execute_process(COMMAND git -C ${SOURCE} status --porcelain --untracked-files=no
                    OUTPUT_VARIABLE changes ERROR_QUIET)
    if(NOT changes STREQUAL "")
      string(APPEND COMMIT -dirty)
    endif()
  endif()
endif()
set(text "// Made by cmake/GlintCommit.cmake at build time.\n#define GLINT_COMMIT \"${COMMIT}\"\n")
if(EXISTS ${OUT})
  file(READ ${OUT} old)
endif()
if(NOT "${old}" STREQUAL "${text}")
  file(WRITE ${OUT} "${text}")
endif()
