# SPDX-License-Identifier: GPL-3.0-or-later
# A name that is not in flatride/quantity_list.h does not compile, on every path that names a
# quantity (a finding's value, a table column, a table row); the same file naming only real
# quantities does (so a failure is the unknown name, not the command line).
# -DCC=<compiler> -DSRC=<bad_quantity_name.c> -DINC=<include dir>
foreach(path 0 1 2 3)
  set(defs)
  if(NOT path EQUAL 0)
    set(defs -DFR_BAD_PATH=${path})
  endif()
  execute_process(COMMAND ${CC} -std=c11 -fsyntax-only -Werror ${defs} -I${INC} ${SRC}
                  RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
  if(path EQUAL 0 AND NOT rc EQUAL 0)
    message(FATAL_ERROR "known quantities do not compile:\n${err}")
  endif()
  if(NOT path EQUAL 0)
    if(rc EQUAL 0)
      message(FATAL_ERROR "an unknown quantity name compiled on path ${path}")
    endif()
    if(NOT err MATCHES "FR_Q_pitch_frequency_hz")
      message(FATAL_ERROR "path ${path}: the unknown name failed for another reason:\n${err}")
    endif()
  endif()
endforeach()
