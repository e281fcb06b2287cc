# The AArch64 ISS: Unicorn, as the target stereovp_unicorn.
#
# STEREOVP_UNICORN=bundled (default): Unicorn 2.1.4 from its PyPI source
#   distribution (pinned by SHA-256), restricted to AArch64, with
#   cmake/patches/unicorn-2.1.4-stereovp.patch applied, built once into
#   <build>/_deps/unicorn-<patch hash> and linked statically. The download and the build
#   are cached in the build directory: a rebuild neither refetches nor
#   recompiles them. For an offline build point STEREOVP_UNICORN_URL at a
#   local copy of the tarball.
# STEREOVP_UNICORN=system: Debian's libunicorn-dev (2.0.1) through pkg-config,
#   its static archive when installed.
#   Functionally the same, but without the patch: every guest store takes
#   QEMU's slow path, every access is followed by a helper call and buffers a
#   power of two apart share TLB entries (docs/PERFORMANCE.md, ISS), so
#   store-heavy firmware runs ~10-50x slower.
set(STEREOVP_UNICORN "bundled" CACHE STRING "Unicorn to build against: bundled (pinned 2.1.4 + patch) or system (pkg-config)")
set_property(CACHE STEREOVP_UNICORN PROPERTY STRINGS bundled system)
set(STEREOVP_UNICORN_URL
    "https://files.pythonhosted.org/packages/b2/1b/b4248aa8422e86de690cf8e85cf8feae4c33405a097d1ebe71570bdaa6f5/unicorn-2.1.4.tar.gz"
    CACHE STRING "Unicorn 2.1.4 source distribution (URL or local file)")
set(STEREOVP_UNICORN_SHA256 "00567a70e323f749b419cd86bee4f9115beab7ebba32194581c090cbb7c59cff")

add_library(stereovp_unicorn INTERFACE)

if(STEREOVP_UNICORN STREQUAL "system")
  pkg_check_modules(Unicorn REQUIRED IMPORTED_TARGET unicorn)
  # The static archive when there is one (libunicorn-dev ships it): the shared
  # library binds ~37k symbol relocations at load time (BIND_NOW), which was
  # most of stereovp's time before main (docs/PERFORMANCE.md, Start-up).
  find_library(STEREOVP_UNICORN_ARCHIVE libunicorn.a HINTS ${Unicorn_LIBRARY_DIRS})
  if(STEREOVP_UNICORN_ARCHIVE)
    find_package(Threads REQUIRED)
    target_include_directories(stereovp_unicorn SYSTEM INTERFACE ${Unicorn_INCLUDE_DIRS})
    target_link_libraries(stereovp_unicorn INTERFACE ${STEREOVP_UNICORN_ARCHIVE} Threads::Threads m)
  else()
    target_link_libraries(stereovp_unicorn INTERFACE PkgConfig::Unicorn)
  endif()
  set(STEREOVP_UNICORN_VERSION "${Unicorn_VERSION} (system)")
elseif(STEREOVP_UNICORN STREQUAL "bundled")
  include(ExternalProject)
  find_package(Threads REQUIRED)
  find_program(STEREOVP_PATCH patch REQUIRED)
  set(_patch "${PROJECT_SOURCE_DIR}/cmake/patches/unicorn-2.1.4-stereovp.patch")
  # A changed patch gets its own tree and build; the download is kept.
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${_patch}")
  file(SHA256 "${_patch}" _patch_sha)
  string(SUBSTRING "${_patch_sha}" 0 12 _patch_id)
  set(_prefix "${CMAKE_BINARY_DIR}/_deps/unicorn-${_patch_id}")
  set(_lib "${_prefix}/lib/libunicorn.a")
  ExternalProject_Add(stereovp_unicorn_build
    URL "${STEREOVP_UNICORN_URL}"
    URL_HASH SHA256=${STEREOVP_UNICORN_SHA256}
    DOWNLOAD_DIR "${CMAKE_BINARY_DIR}/_deps/downloads"
    DOWNLOAD_EXTRACT_TIMESTAMP ON
    PREFIX "${_prefix}/ep"
    INSTALL_DIR "${_prefix}"
    PATCH_COMMAND "${STEREOVP_PATCH}" -p1 --forward --input "${_patch}"
    SOURCE_SUBDIR src
    CMAKE_ARGS
      -G Ninja
      -DCMAKE_BUILD_TYPE=Release
      -DCMAKE_INSTALL_PREFIX=<INSTALL_DIR>
      -DCMAKE_INSTALL_LIBDIR=lib
      -DCMAKE_C_COMPILER=${CMAKE_C_COMPILER}
      -DUNICORN_ARCH=aarch64
      -DBUILD_SHARED_LIBS=OFF
      -DUNICORN_LEGACY_STATIC_ARCHIVE=ON
      -DUNICORN_BUILD_TESTS=OFF
      -DUNICORN_INSTALL=ON
    BUILD_BYPRODUCTS "${_lib}"
    LOG_CONFIGURE ON LOG_BUILD ON LOG_INSTALL ON LOG_OUTPUT_ON_FAILURE ON)
  # Imported include directories must exist when the build is generated.
  file(MAKE_DIRECTORY "${_prefix}/include")
  target_include_directories(stereovp_unicorn SYSTEM INTERFACE "${_prefix}/include")
  target_link_libraries(stereovp_unicorn INTERFACE "${_lib}" Threads::Threads m)
  add_dependencies(stereovp_unicorn stereovp_unicorn_build)
  set(STEREOVP_UNICORN_VERSION "2.1.4 (bundled, patched)")
else()
  message(FATAL_ERROR "STEREOVP_UNICORN must be 'bundled' or 'system', not '${STEREOVP_UNICORN}'")
endif()
message(STATUS "stereovp: Unicorn ${STEREOVP_UNICORN_VERSION}")
