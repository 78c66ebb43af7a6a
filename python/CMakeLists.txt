# The Python module `hevdp` (python/hevdp: the package, bindings.cpp: its
# compiled part _hevdp). Built for Debian's /usr/bin/python3 by default: that
# is the interpreter Debian's pybind11, numpy, pandas and matplotlib belong to,
# while the first python3 on PATH may be another (pyenv) without them. Override
# with -DPython_EXECUTABLE=...
if(NOT Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python the module is built for")
endif()
set(PYBIND11_FINDPYTHON ON)
if(HEVDP_PYTHON_MODULE STREQUAL "ON")
  find_package(pybind11 2.6 CONFIG REQUIRED)
else()
  find_package(pybind11 2.6 CONFIG QUIET)
  if(NOT pybind11_FOUND)
    message(WARNING "pybind11 not found: no Python module (scripts/install-deps.sh installs pybind11-dev)")
    return()
  endif()
endif()

set(HEVDP_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/hevdp)
# NO_EXTRAS: no link-time optimization (slow on CI, and the libraries are plain objects anyway).
pybind11_add_module(_hevdp MODULE NO_EXTRAS bindings.cpp keywords.cpp released_call.cpp)
target_link_libraries(_hevdp PRIVATE hevdp_app)
hevdp_glue(_hevdp)
set_target_properties(_hevdp PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${HEVDP_PYTHON_PACKAGE_DIR})

# The package's Python files beside the compiled part, so that the build tree
# imports as it installs (PYTHONPATH=build/python).
file(GLOB HEVDP_PY_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/hevdp/*.py)
foreach(f ${HEVDP_PY_FILES})
  get_filename_component(name ${f} NAME)
  configure_file(${f} ${HEVDP_PYTHON_PACKAGE_DIR}/${name} COPYONLY)
endforeach()

# The venv layout by default (scripts/install.sh installs into a venv); for
# Debian's system Python use -DHEVDP_PYTHON_INSTALL_DIR=lib/python3/dist-packages.
set(HEVDP_PYTHON_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages"
    CACHE STRING "Where `cmake --install` puts the Python package, relative to the prefix")
install(TARGETS _hevdp LIBRARY DESTINATION ${HEVDP_PYTHON_INSTALL_DIR}/hevdp COMPONENT python)
install(FILES ${HEVDP_PY_FILES} DESTINATION ${HEVDP_PYTHON_INSTALL_DIR}/hevdp COMPONENT python)

if(HEVDP_BUILD_TESTS)
  add_test(NAME python_tests COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_tests PROPERTIES TIMEOUT 600 ENVIRONMENT
    "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;HEVDP_BINARY=$<TARGET_FILE:hevdp>;HEVDP_SHARED_DATA=${HEVDP_SHARED_DATA};MPLBACKEND=Agg")
endif()
