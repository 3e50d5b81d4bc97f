# Run at every build (target demcal_git_revision): writes the git revision the sources are at
# into OUT, and only when it changed, so an unchanged tree rebuilds nothing. "+dirty" marks a
# tree with uncommitted changes to tracked files. When some of them are to the build's own
# sources (C++, CMake), "+dirty.<8 hex>" adds a hash of that diff, so two different uncommitted
# builds at one commit do not share a version line (calibrate resumes a log only from its own);
# plain "+dirty" then says the code is the commit's. Untracked code files (not ignored) count
# too, by name and content: a new source file not yet committed is part of the build.
# "unknown": a tree without git.
set(code_patterns "*.cpp" "*.hpp" "*.h" "*.cmake" "*CMakeLists.txt" "CMakePresets.json")
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${SRC}
                OUTPUT_VARIABLE rev OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT rev)
  set(rev "unknown")
else()
  execute_process(COMMAND git status --porcelain --untracked-files=no WORKING_DIRECTORY ${SRC}
                  OUTPUT_VARIABLE changes OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  execute_process(COMMAND git ls-files --others --exclude-standard -- ${code_patterns}
                  WORKING_DIRECTORY ${SRC} OUTPUT_VARIABLE untracked
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(changes OR untracked)
    string(APPEND rev "+dirty")
    execute_process(COMMAND git diff HEAD -- ${code_patterns}
                    WORKING_DIRECTORY ${SRC} OUTPUT_VARIABLE code_diff ERROR_QUIET)
    if(untracked)
      string(REPLACE "\n" ";" untracked_files "${untracked}")
      foreach(f IN LISTS untracked_files)
        file(READ "${SRC}/${f}" content)
        string(APPEND code_diff "untracked ${f}\n${content}")
      endforeach()
    endif()
    if(code_diff)
      string(SHA1 code_hash "${code_diff}")
      string(SUBSTRING "${code_hash}" 0 8 code_hash)
      string(APPEND rev ".${code_hash}")
    endif()
  endif()
endif()
set(text "// Generated at build time by io/git_revision.cmake.
namespace demcal::io::build_info {
extern const char* const git_revision;
const char* const git_revision = \"${rev}\";
}  // namespace demcal::io::build_info
")
set(old "")
if(EXISTS ${OUT})
  file(READ ${OUT} old)
endif()
if(NOT old STREQUAL text)
  file(WRITE ${OUT} "${text}")
endif()
