# The Python module `taugait` (pybind11 over the C++ core; no DDS): genomes, trials, studies and
# in-process evolutions, with numpy arrays. Built into <build>/python/taugait (tests put that on
# PYTHONPATH); `cmake --install` puts it where Debian's python3 finds it.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)  # Debian's python3, whatever else comes first on PATH
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 REQUIRED CONFIG)

set(TAUGAIT_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/taugait)
pybind11_add_module(_taugait src/module.cpp src/convert.cpp src/genome_py.cpp src/trial_py.cpp src/study_py.cpp
                    src/evolve_py.cpp)
target_link_libraries(_taugait PRIVATE taugait_gait taugait_experiment taugait_evolution_service taugait_config
                                       yaml-cpp taugait_warnings)
set_target_properties(_taugait PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${TAUGAIT_PYTHON_DIR})
foreach(f __init__.py __init__.pyi py.typed)
  configure_file(taugait/${f} ${TAUGAIT_PYTHON_DIR}/${f} COPYONLY)
endforeach()

# <prefix>/lib/python3.X/dist-packages: on sys.path of Debian's python3 for the prefix /usr/local.
set(TAUGAIT_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where `cmake --install` puts the taugait Python package, relative to the prefix")
install(TARGETS _taugait LIBRARY DESTINATION ${TAUGAIT_PYTHON_INSTALL_DIR}/taugait)
install(FILES taugait/__init__.py taugait/__init__.pyi taugait/py.typed
        DESTINATION ${TAUGAIT_PYTHON_INSTALL_DIR}/taugait)

if(TAUGAIT_BUILD_TESTS)
  # Debian's python3 and pytest, inside the test command's private network namespace (the
  # CLI comparison starts `taugait run --lockstep`, a DDS participant).
  add_test(NAME Python.Bindings
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(Python.Bindings PROPERTIES LABELS integration TIMEOUT 600
                       ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;TAUGAIT_BIN=$<TARGET_FILE:taugait>;TAUGAIT_SOURCE_DIR=${PROJECT_SOURCE_DIR};TAUGAIT_BUILD_DIR=${CMAKE_BINARY_DIR};TAUGAIT_DOMAIN=46")
endif()
