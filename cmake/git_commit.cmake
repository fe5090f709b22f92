# Writes OUTPUT, the definition of vbi::git_commit() (include/vbi/core/version.hpp.in), from the
# git commit of SOURCE_DIR: run at every build (the target vbi_git_commit), so the commit in a
# manifest is that of the build, not of the last configure. The file is rewritten only when the
# commit changes, so an unchanged commit recompiles nothing. "-dirty" marks a tree with
# uncommitted changes to tracked files; "unknown" outside a git checkout (a source tarball).
#   cmake -DSOURCE_DIR=<dir> -DOUTPUT=<file.cpp> -P cmake/git_commit.cmake
execute_process(COMMAND git -C ${SOURCE_DIR} rev-parse --short=12 HEAD
                OUTPUT_VARIABLE commit OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET RESULT_VARIABLE status)
if(NOT status EQUAL 0 OR commit STREQUAL "")
  set(commit unknown)
else()
  execute_process(COMMAND git -C ${SOURCE_DIR} diff --quiet HEAD --
                  RESULT_VARIABLE dirty ERROR_QUIET)
  if(NOT dirty EQUAL 0)
    string(APPEND commit -dirty)
  endif()
endif()
set(text "// Generated at build time by cmake/git_commit.cmake.\n#include \"vbi/core/version.hpp\"\nnamespace vbi {\nconst char* git_commit() { return \"${commit}\"; }\n}  // namespace vbi\n")
if(EXISTS ${OUTPUT})
  file(READ ${OUTPUT} old)
endif()
if(NOT old STREQUAL text)
  file(WRITE ${OUTPUT} "${text}")
endif()
