# expect(NAME CODE [MATCHES REGEX...] COMMAND args...), shared by the bad-input CLI tests
# (-P scripts): runs the command; its exit code must be CODE and its stderr must match every
# REGEX. A mismatch is added to the caller's `failures` text (which the caller reports).
function(expect name code)
  cmake_parse_arguments(E "" "" "MATCHES;COMMAND" ${ARGN})
  execute_process(COMMAND ${E_COMMAND} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                  TIMEOUT 60)
  set(bad "")
  if(NOT rc STREQUAL "${code}")
    set(bad "exit ${rc}, expected ${code}")
  endif()
  foreach(re IN LISTS E_MATCHES)
    if(NOT err MATCHES "${re}")
      set(bad "${bad}; stderr does not match \"${re}\"")
    endif()
  endforeach()
  if(bad)
    set(failures "${failures}\n${name}: ${bad}\n  stderr: ${err}" PARENT_SCOPE)
  else()
    message(STATUS "ok: ${name}")
  endif()
endfunction()
