# cmake -DSRC=<gen source dir> -DDST=<destination> -P copy_python_package.cmake
# Copies the Python package and its data (catalog, schemas, templates), without
# bytecode caches or build files.
file(GLOB_RECURSE _files RELATIVE "${SRC}" "${SRC}/*")
foreach(_f IN LISTS _files)
  if(_f MATCHES "(^|/)__pycache__/" OR _f MATCHES "\\.pyc$" OR _f MATCHES "CMakeLists\\.txt$")
    continue()
  endif()
  get_filename_component(_dir "${DST}/${_f}" DIRECTORY)
  file(MAKE_DIRECTORY "${_dir}")
  file(COPY_FILE "${SRC}/${_f}" "${DST}/${_f}" ONLY_IF_DIFFERENT)
endforeach()
