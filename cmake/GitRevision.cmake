# Run at every build (src/CMakeLists.txt, target tumble_git_revision): writes
# OUT with the source tree's git revision, rewriting it only when it
# changed, so an unchanged tree rebuilds nothing. "unknown" outside git.
execute_process(COMMAND git describe --always --dirty --abbrev=12
                WORKING_DIRECTORY ${SOURCE_DIR} OUTPUT_VARIABLE revision
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE failed)
if(failed OR revision STREQUAL "")
  set(revision "unknown")
endif()
set(text "// Generated at build time by cmake/GitRevision.cmake: do not edit.\n#pragma once\n#define TUMBLE_GIT_REVISION \"${revision}\"\n")
if(EXISTS ${OUT})
  file(READ ${OUT} old)
endif()
if(NOT "${old}" STREQUAL "${text}")
  file(WRITE ${OUT} "${text}")
endif()
