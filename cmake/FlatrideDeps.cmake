# SPDX-License-Identifier: GPL-3.0-or-later
# Every external library is found with pkg-config; a missing one stops configure with the
# Debian package that provides it.
find_package(PkgConfig)
if(NOT PKG_CONFIG_FOUND)
  message(FATAL_ERROR "pkg-config not found: apt-get install -y pkg-config")
endif()

function(flatride_require target module debian_pkg)
  pkg_check_modules(${target} QUIET IMPORTED_TARGET ${module})
  if(NOT ${target}_FOUND)
    message(FATAL_ERROR "flatride needs ${module} (pkg-config) - install it with: apt-get install -y ${debian_pkg}")
  endif()
  message(STATUS "flatride: ${module} ${${target}_VERSION}")
endfunction()

flatride_require(FR_OSMESA   osmesa    libosmesa6-dev)
flatride_require(FR_PNG      libpng    libpng-dev)
flatride_require(FR_ISAL     libisal   libisal-dev)
flatride_require(FR_FREETYPE freetype2 libfreetype-dev)
flatride_require(FR_GSL      gsl       libgsl-dev)
flatride_require(FR_INIH     inih      libinih-dev)
flatride_require(FR_NETTLE   nettle    nettle-dev)
flatride_require(FR_CAIRO_FT  cairo-ft  libcairo2-dev)
flatride_require(FR_CAIRO_SVG cairo-svg libcairo2-dev)
flatride_require(FR_CAIRO_PDF cairo-pdf libcairo2-dev)
flatride_require(FR_CJSON    libcjson  libcjson-dev)
# Only the tests need cmocka; a tool-only build (-DBUILD_TESTING=OFF) does without it.
if(BUILD_TESTING)
  flatride_require(FR_CMOCKA cmocka libcmocka-dev)
endif()
