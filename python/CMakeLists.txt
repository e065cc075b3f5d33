# The Python package `seastrip` (python/seastrip, docs/python.md): the compiled module _seastrip
# (pybind11) beside the package's Python files in <build>/python/seastrip, so that
# PYTHONPATH=<build>/python imports it from the build tree; `cmake --install` puts the package
# into the interpreter's site-packages under the install prefix (SEASTRIP_PYTHON_INSTALL_DIR).
# The interpreter: the one given (-DPython3_EXECUTABLE=...), else the first python3 on PATH that
# has the package's modules, else the system's /usr/bin/python3 when it has them (a pyenv or venv
# interpreter without numpy often comes first on PATH; the Debian packages of
# scripts/install-deps.sh are the system interpreter's), else whatever FindPython3 finds.
set(seastrip_python_modules "import numpy, xarray, netCDF4, tomli_w, pytest")
if(NOT DEFINED Python3_EXECUTABLE)
  find_program(seastrip_path_python NAMES python3 NO_CACHE)
  foreach(candidate IN ITEMS "${seastrip_path_python}" /usr/bin/python3)
    if(candidate AND EXISTS "${candidate}")
      execute_process(COMMAND "${candidate}" -c "${seastrip_python_modules}"
                      RESULT_VARIABLE candidate_lacks_modules OUTPUT_QUIET ERROR_QUIET)
      if(NOT candidate_lacks_modules)
        set(Python3_EXECUTABLE "${candidate}" CACHE FILEPATH "Python interpreter of the seastrip package")
        break()
      endif()
    endif()
  endforeach()
endif()
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
message(STATUS "seastrip Python package for ${Python3_EXECUTABLE}")
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 CONFIG REQUIRED)
# The tests and the package need numpy, xarray (with netCDF4) and tomli_w: scripts/install-deps.sh.
execute_process(COMMAND ${Python3_EXECUTABLE} -c "${seastrip_python_modules}"
                RESULT_VARIABLE python_modules_missing OUTPUT_QUIET ERROR_QUIET)
if(python_modules_missing)
  message(WARNING "${Python3_EXECUTABLE} lacks numpy, xarray, netCDF4, tomli_w or pytest "
                  "(scripts/install-deps.sh): the seastrip Python package builds but may not import")
endif()

set(package_dir ${CMAKE_CURRENT_BINARY_DIR}/seastrip)
pybind11_add_module(seastrip_python NO_EXTRAS src/module.cpp)  # no LTO: the libraries are not built for it
set_target_properties(seastrip_python PROPERTIES OUTPUT_NAME _seastrip LIBRARY_OUTPUT_DIRECTORY ${package_dir})
target_link_libraries(seastrip_python PRIVATE seastrip::seastrip)
set(package_sources seastrip/__init__.py)
foreach(file ${package_sources})
  configure_file(${file} ${CMAKE_CURRENT_BINARY_DIR}/${file} COPYONLY)
endforeach()

# Site-packages under the prefix: the interpreter's own packages folder when it lies under
# CMAKE_INSTALL_PREFIX (Debian, prefix /usr/local: lib/python3.11/dist-packages), else
# lib/python3.X/site-packages (e.g. ~/.local, the user's site).
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
                OUTPUT_VARIABLE interpreter_packages OUTPUT_STRIP_TRAILING_WHITESPACE)
cmake_path(IS_PREFIX CMAKE_INSTALL_PREFIX "${interpreter_packages}" NORMALIZE site_under_prefix)
if(site_under_prefix)
  file(RELATIVE_PATH default_python_dir ${CMAKE_INSTALL_PREFIX} ${interpreter_packages})
else()
  set(default_python_dir lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages)
endif()
set(SEASTRIP_PYTHON_INSTALL_DIR ${default_python_dir} CACHE STRING "Python package directory under the install prefix")
install(TARGETS seastrip_python LIBRARY DESTINATION ${SEASTRIP_PYTHON_INSTALL_DIR}/seastrip)
install(FILES ${package_sources} DESTINATION ${SEASTRIP_PYTHON_INSTALL_DIR}/seastrip)

if(SEASTRIP_BUILD_TESTS)
  add_test(NAME Python.Tests COMMAND ${Python3_EXECUTABLE} -m pytest -q ${CMAKE_CURRENT_SOURCE_DIR}/tests
           -p no:cacheprovider)
  set_tests_properties(Python.Tests PROPERTIES LABELS python TIMEOUT 900
                       ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};SEASTRIP_BINARY=$<TARGET_FILE:seastrip>;SEASTRIP_SOURCE_DIR=${PROJECT_SOURCE_DIR};OMP_NUM_THREADS=1")
endif()
