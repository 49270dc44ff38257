# SPDX-License-Identifier: GPL-3.0-or-later
# A name that is not in flatride/quantity_list.h does not compile; the same file naming a real
# quantity does (so a failure is the unknown name, not the command line).
# -DCC=<compiler> -DSRC=<bad_quantity_name.c> -DINC=<include dir>
foreach(mode known unknown)
  set(defs)
  if(mode STREQUAL known)
    set(defs -DFR_NAME_IS_KNOWN)
  endif()
  execute_process(COMMAND ${CC} -std=c11 -fsyntax-only -Werror ${defs} -I${INC} ${SRC}
                  RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
  if(mode STREQUAL known AND NOT rc EQUAL 0)
    message(FATAL_ERROR "a known quantity does not compile:\n${err}")
  endif()
  if(mode STREQUAL unknown)
    if(rc EQUAL 0)
      message(FATAL_ERROR "an unknown quantity name compiled")
    endif()
    if(NOT err MATCHES "FR_Q_pitch_frequency_hz")
      message(FATAL_ERROR "the unknown name failed for another reason:\n${err}")
    endif()
  endif()
endforeach()
