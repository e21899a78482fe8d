# Run one command line and check its exit status and what it prints.
#   -DCOMMAND="a|b|c"        the command and its arguments, joined by "|"
#   -DEXPECT_STATUS=N        the exit status it must return
#   -DEXPECT_REGEX=...       a regular expression its output must match
#   -DFORBID_REGEX=...       one it must not match
#   -DFILES="f|g"            files that must exist afterwards
#   -DCLEAN_DIR=dir          removed before the run
#   -DCHECK="a|b"            a further command run afterwards, which must exit 0
#   -DSCHEMA_CHECK="a|b"     run on every summary.json under CLEAN_DIR afterwards:
#                            each must follow doc/summary.md
# In the regular expressions "\n" stands for a line break.
foreach(list_var COMMAND FILES CHECK SCHEMA_CHECK)
  if(DEFINED ${list_var})
    string(REPLACE "|" ";" ${list_var} "${${list_var}}")
  endif()
endforeach()
foreach(regex EXPECT_REGEX FORBID_REGEX)
  if(DEFINED ${regex})
    string(REPLACE "\\n" "\n" ${regex} "${${regex}}")
  endif()
endforeach()
if(DEFINED CLEAN_DIR)
  file(REMOVE_RECURSE "${CLEAN_DIR}")
endif()
execute_process(COMMAND ${COMMAND}
  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 600)
set(all "${out}${err}")
message("${all}")
if(NOT "${status}" STREQUAL "${EXPECT_STATUS}")
  message(FATAL_ERROR "exit status ${status}, expected ${EXPECT_STATUS}")
endif()
if(DEFINED EXPECT_REGEX AND NOT all MATCHES "${EXPECT_REGEX}")
  message(FATAL_ERROR "output does not match '${EXPECT_REGEX}'")
endif()
if(DEFINED FORBID_REGEX AND all MATCHES "${FORBID_REGEX}")
  message(FATAL_ERROR "output matches the forbidden '${FORBID_REGEX}'")
endif()
foreach(f ${FILES})
  if(NOT EXISTS "${f}")
    message(FATAL_ERROR "missing output file ${f}")
  endif()
endforeach()
if(DEFINED CHECK)
  execute_process(COMMAND ${CHECK} RESULT_VARIABLE check_status
    OUTPUT_VARIABLE check_out ERROR_VARIABLE check_err)
  message("${check_out}${check_err}")
  if(NOT check_status EQUAL 0)
    message(FATAL_ERROR "check '${CHECK}' failed")
  endif()
endif()
if(DEFINED SCHEMA_CHECK AND DEFINED CLEAN_DIR)
  file(GLOB_RECURSE summaries "${CLEAN_DIR}/summary.json" "${CLEAN_DIR}/*/summary.json")
  if(summaries)
    execute_process(COMMAND ${SCHEMA_CHECK} ${summaries} RESULT_VARIABLE schema_status
      OUTPUT_VARIABLE schema_out ERROR_VARIABLE schema_err)
    if(NOT schema_status EQUAL 0)
      message(FATAL_ERROR "summary.json does not follow doc/summary.md:\n${schema_out}${schema_err}")
    endif()
  endif()
endif()
