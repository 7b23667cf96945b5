# SPDX-License-Identifier: GPL-3.0-or-later
# The Python package looping_pendulum (ctypes over liblp). In the build tree
# it is <build>/python/looping_pendulum, importable with
# PYTHONPATH=<build>/python; cmake --install puts it under LP_PYTHON_INSTALL_DIR.
set(LP_PY_SOURCES __init__.py _lib.py experiment.py)
set(pkg ${CMAKE_CURRENT_BINARY_DIR}/looping_pendulum)
set(copies)
foreach(f ${LP_PY_SOURCES})
  add_custom_command(OUTPUT ${pkg}/${f} DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/looping_pendulum/${f}
                     COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/looping_pendulum/${f}
                             ${pkg}/${f})
  list(APPEND copies ${pkg}/${f})
endforeach()
# Where the package finds liblp: here, the build tree's library.
file(GENERATE OUTPUT ${pkg}/_config.py CONTENT
     "LIBRARY = \"$<TARGET_FILE:liblp>\"\nSOVERSION = ${LP_SOVERSION}\n")
add_custom_target(python_package ALL DEPENDS ${copies} liblp)

# Installed: liblp relative to the package, so the prefix can move (DESTDIR, --prefix).
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(py_dir_default lib/python3/dist-packages)
else()
  set(py_dir_default lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages)
endif()
set(LP_PYTHON_INSTALL_DIR ${py_dir_default} CACHE STRING
    "where cmake --install puts the looping_pendulum package (relative to the prefix)")
file(RELATIVE_PATH lib_from_pkg /prefix/${LP_PYTHON_INSTALL_DIR}/looping_pendulum
     /prefix/${CMAKE_INSTALL_LIBDIR}/liblp.so.${LP_SOVERSION})
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/install/_config.py
     "LIBRARY = \"${lib_from_pkg}\"\nSOVERSION = ${LP_SOVERSION}\n")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/install/_config.py
        DESTINATION ${LP_PYTHON_INSTALL_DIR}/looping_pendulum)
foreach(f ${LP_PY_SOURCES})
  install(FILES looping_pendulum/${f} DESTINATION ${LP_PYTHON_INSTALL_DIR}/looping_pendulum)
endforeach()

# The pytest suite against this build's lp, one ctest case per file. In the
# ASan build python loads the sanitizer runtimes first (LD_PRELOAD) and skips
# the long runs; LeakSanitizer checks liblp's allocations at exit.
set(py_env "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}" "LP_CLI=$<TARGET_FILE:lp>"
           PYTHONDONTWRITEBYTECODE=1 MPLBACKEND=Agg)
if(LP_SANITIZE)
  execute_process(COMMAND ${CMAKE_C_COMPILER} -print-file-name=libasan.so
                  OUTPUT_VARIABLE asan_rt OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${CMAKE_C_COMPILER} -print-file-name=libubsan.so
                  OUTPUT_VARIABLE ubsan_rt OUTPUT_STRIP_TRAILING_WHITESPACE)
  list(APPEND py_env "LD_PRELOAD=${asan_rt}:${ubsan_rt}" LP_PYTEST_QUICK=1
       "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/tests/lsan.supp:print_suppressions=0")
endif()
# The student's notebook (examples/fit_your_video.ipynb), run from a clean
# kernel by nbconvert, against the CLI's numbers (Release builds: the kernel
# would need the sanitizer runtimes preloaded).
if(NOT LP_FUZZ AND NOT LP_SANITIZE)
  add_test(NAME python.notebook COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/notebook_case.py
                                        $<TARGET_FILE:lp> ${PROJECT_SOURCE_DIR}/examples/fit_your_video.ipynb
                                        ${Python3_EXECUTABLE})
  set_tests_properties(python.notebook PROPERTIES LABELS python ENVIRONMENT "${py_env}")
endif()
if(NOT LP_FUZZ)
  file(GLOB py_tests RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/tests ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(t ${py_tests})
    get_filename_component(name ${t} NAME_WE)
    add_test(NAME python.${name} COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                                         ${CMAKE_CURRENT_SOURCE_DIR}/tests/${t})
    set_tests_properties(python.${name} PROPERTIES LABELS python ENVIRONMENT "${py_env}")
  endforeach()
endif()
