# Debian 12's paraview-dev lists python3-paraview's Python modules among its imported targets (and
# CMake stops when they are missing), but python3-paraview conflicts with python3-vtk9, which
# libvtk9-dev and so the top-level build need. With python3-paraview unpacked instead of installed
# (dpkg-deb -x into RAPIDANATOMY_PARAVIEW_PYTHON_ROOT; the Makefile does it), this builds a prefix
# of symbolic links in the build tree where ParaView's files and those modules sit together, and
# points ParaView_DIR at it. Real directories are made for the CMake package folders, because
# ParaView's targets files fall back to the installed prefix when their folder resolves to it.
#
# In: RAPIDANATOMY_PARAVIEW_PYTHON_ROOT. Out: ParaView_DIR.

set(_ra_system_prefix "/usr")
set(_ra_libdir "lib/${CMAKE_LIBRARY_ARCHITECTURE}")
file(GLOB _ra_paraview_cmake_dirs LIST_DIRECTORIES true
  "${_ra_system_prefix}/${_ra_libdir}/cmake/paraview-*")
list(LENGTH _ra_paraview_cmake_dirs _ra_count)
if (NOT _ra_count EQUAL 1)
  message(FATAL_ERROR "RapidAnatomy plugin: expected one ${_ra_system_prefix}/${_ra_libdir}/cmake/paraview-* "
    "(Debian's paraview-dev), found '${_ra_paraview_cmake_dirs}'")
endif ()
get_filename_component(_ra_paraview_cmake_name "${_ra_paraview_cmake_dirs}" NAME)
set(_ra_python_dir "${RAPIDANATOMY_PARAVIEW_PYTHON_ROOT}/usr/lib/python3")
if (NOT EXISTS "${_ra_python_dir}/dist-packages/paraview/simple.py")
  message(FATAL_ERROR "RapidAnatomy plugin: RAPIDANATOMY_PARAVIEW_PYTHON_ROOT "
    "(${RAPIDANATOMY_PARAVIEW_PYTHON_ROOT}) holds no unpacked python3-paraview "
    "(no usr/lib/python3/dist-packages/paraview/simple.py)")
endif ()

set(_ra_prefix "${CMAKE_BINARY_DIR}/paraview-prefix")
file(REMOVE_RECURSE "${_ra_prefix}")
file(MAKE_DIRECTORY "${_ra_prefix}/${_ra_libdir}/cmake" "${_ra_prefix}/bin")
foreach (_ra_dir IN ITEMS include share)
  file(CREATE_LINK "${_ra_system_prefix}/${_ra_dir}" "${_ra_prefix}/${_ra_dir}" SYMBOLIC)
endforeach ()
file(CREATE_LINK "${_ra_python_dir}" "${_ra_prefix}/lib/python3" SYMBOLIC)
# The CMake package: real folders, linked files. Every entry of bin/ and of the library folder
# that its targets and module properties name (tools, pvpython, ParaView's and VTK-m's libraries,
# vtk/hierarchy, paraview-5.11/) is linked from the unpacked python3-paraview or else from the
# system.
file(GLOB_RECURSE _ra_files RELATIVE "${_ra_paraview_cmake_dirs}" "${_ra_paraview_cmake_dirs}/*")
set(_ra_entries "")
foreach (_ra_file IN LISTS _ra_files)
  set(_ra_link "${_ra_prefix}/${_ra_libdir}/cmake/${_ra_paraview_cmake_name}/${_ra_file}")
  get_filename_component(_ra_link_dir "${_ra_link}" DIRECTORY)
  file(MAKE_DIRECTORY "${_ra_link_dir}")
  file(CREATE_LINK "${_ra_paraview_cmake_dirs}/${_ra_file}" "${_ra_link}" SYMBOLIC)
  if (_ra_file MATCHES "\\.cmake$")
    file(STRINGS "${_ra_paraview_cmake_dirs}/${_ra_file}" _ra_lines
      REGEX "(_IMPORT_PREFIX|_vtk_module_import_prefix)}/")
    foreach (_ra_line IN LISTS _ra_lines)
      string(REGEX MATCHALL "(_IMPORT_PREFIX|_vtk_module_import_prefix)}/(bin|${_ra_libdir})/[^/\";]+"
        _ra_found "${_ra_line}")
      list(APPEND _ra_entries ${_ra_found})
    endforeach ()
  endif ()
endforeach ()
list(REMOVE_DUPLICATES _ra_entries)
foreach (_ra_entry IN LISTS _ra_entries)
  string(REGEX REPLACE "^[_A-Za-z]+}/" "" _ra_name "${_ra_entry}")
  if (_ra_name STREQUAL "${_ra_libdir}/cmake")
    continue ()
  endif ()
  foreach (_ra_from IN ITEMS "${RAPIDANATOMY_PARAVIEW_PYTHON_ROOT}/usr" "${_ra_system_prefix}")
    if (EXISTS "${_ra_from}/${_ra_name}")
      file(CREATE_LINK "${_ra_from}/${_ra_name}" "${_ra_prefix}/${_ra_name}" SYMBOLIC)
      break ()
    endif ()
  endforeach ()
endforeach ()
set(ParaView_DIR "${_ra_prefix}/${_ra_libdir}/cmake/${_ra_paraview_cmake_name}")
message(STATUS "RapidAnatomy plugin: ParaView through ${_ra_prefix} (python3-paraview unpacked in "
  "${RAPIDANATOMY_PARAVIEW_PYTHON_ROOT})")
