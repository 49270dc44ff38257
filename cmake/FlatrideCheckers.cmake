# SPDX-License-Identifier: GPL-3.0-or-later
# The third-party checkers of the document tests (tests/report/checkers: the W3C Nu HTML
# Checker and axe-core, versions pinned by its package-lock.json), installed into the build
# tree with `npm ci` when cmake configures, and again only when the lock file changes; nothing
# is fetched when the tests run. --ignore-scripts: vnu-jar's install script downloads a Java
# runtime, and the tests run Debian's.
#
# Sets FR_CHECKERS_DIR (where node_modules/ is) and FR_JAVA (empty when there is no java).
# Without npm, or when npm ci fails (no registry), configuring goes on and the tests skip
# with a note (in CI they fail: CI installs both).
set(FR_CHECKERS_SRC ${CMAKE_SOURCE_DIR}/tests/report/checkers)
set(FR_CHECKERS_DIR ${CMAKE_BINARY_DIR}/checkers)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${FR_CHECKERS_SRC}/package.json ${FR_CHECKERS_SRC}/package-lock.json)

find_program(FR_JAVA java)
if(NOT FR_JAVA)
  set(FR_JAVA "")
  message(STATUS "java not found: the HTML checker test will skip (apt-get install default-jre-headless)")
endif()

find_program(FR_NPM npm)
file(SHA256 ${FR_CHECKERS_SRC}/package-lock.json fr_checkers_lock_sha)
set(fr_checkers_stamp ${FR_CHECKERS_DIR}/installed-lock.sha256)
set(fr_checkers_installed "")
if(EXISTS ${fr_checkers_stamp})
  file(READ ${fr_checkers_stamp} fr_checkers_installed)
endif()
if(NOT FR_NPM)
  message(STATUS "npm not found: the HTML checker and accessibility tests will skip (apt-get install npm)")
elseif(NOT fr_checkers_installed STREQUAL fr_checkers_lock_sha)
  file(REMOVE_RECURSE ${FR_CHECKERS_DIR})
  file(COPY ${FR_CHECKERS_SRC}/package.json ${FR_CHECKERS_SRC}/package-lock.json
       DESTINATION ${FR_CHECKERS_DIR})
  message(STATUS "Installing the document checkers (npm ci) into ${FR_CHECKERS_DIR}")
  execute_process(COMMAND ${FR_NPM} ci --ignore-scripts --no-audit --no-fund --loglevel=error
                  WORKING_DIRECTORY ${FR_CHECKERS_DIR}
                  RESULT_VARIABLE fr_npm_rc OUTPUT_VARIABLE fr_npm_out ERROR_VARIABLE fr_npm_out)
  if(fr_npm_rc EQUAL 0)
    file(WRITE ${fr_checkers_stamp} ${fr_checkers_lock_sha})
  else()
    message(WARNING "npm ci of tests/report/checkers failed (${fr_npm_rc}): the HTML checker "
                    "and accessibility tests will skip.\n${fr_npm_out}")
  endif()
endif()
