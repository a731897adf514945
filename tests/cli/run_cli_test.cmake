# SPDX-License-Identifier: BSD-3-Clause
# The command line of examples/02_paper_reproduction (CLI11): --help exits 0; a malformed number, a
# negative thread count, an out-of-range seed count and an unwritable --out are errors that say
# what is wrong, with a non-zero exit, before any work is done.
function(expect rc_expected pattern)
  execute_process(COMMAND ${EXE} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
  set(text "${out}${err}")
  if(rc_expected EQUAL 0)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "${ARGN}: exit ${rc}, expected 0\n${text}")
    endif()
  elseif(rc EQUAL 0)
    message(FATAL_ERROR "${ARGN}: exit 0, expected an error\n${text}")
  endif()
  if(NOT text MATCHES "${pattern}")
    message(FATAL_ERROR "${ARGN}: output does not match '${pattern}':\n${text}")
  endif()
endfunction()
expect(0 "--threads" --help)
expect(1 "--seeds: Failed parsing abc" --seeds abc)
expect(1 "--threads: Value -1 not in range 0 to 1024" --threads -1)
expect(1 "--threads: Failed parsing 2.5" --threads 2.5)
expect(1 "--seeds: Value 0 not in range 1 to 1000" --seeds 0)
expect(1 "cannot create directory .*cli_blocker/sub" --quick --out ${BLOCKER}/sub)
