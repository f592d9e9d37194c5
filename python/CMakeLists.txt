# The Python module (docs/API.md, "Python"): aoplan._aoplan, the library behind the package
# python/aoplan/. The build puts the whole package in build/python/aoplan/, so that
# PYTHONPATH=build/python imports it; `cmake --install` (component python) and `pip install .`
# (setup.py) install it (docs/DECISIONS.md, "The Python module").
pybind11_add_module(aoplan_python MODULE NO_EXTRAS src/module.cpp)  # no LTO: the library is not built for it
set_target_properties(aoplan_python PROPERTIES OUTPUT_NAME _aoplan
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/aoplan)
target_link_libraries(aoplan_python PRIVATE aoplan)
file(GLOB aoplan_python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/aoplan/*.py)
foreach(source ${aoplan_python_sources})
  get_filename_component(name ${source} NAME)
  configure_file(${source} ${PROJECT_BINARY_DIR}/python/aoplan/${name} COPYONLY)
endforeach()

# Where `cmake --install` puts the package: a directory on Debian's sys.path for the prefix
# (/usr/local/lib/python3.11/dist-packages for the default prefix).
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(aoplan_site lib/python3/dist-packages)
else()
  set(aoplan_site lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages)
endif()
set(AOPLAN_PYTHON_INSTALL_DIR ${aoplan_site} CACHE STRING "Where cmake --install puts the Python package (relative to the prefix)")
install(TARGETS aoplan_python LIBRARY DESTINATION ${AOPLAN_PYTHON_INSTALL_DIR}/aoplan COMPONENT python)
install(FILES ${aoplan_python_sources} DESTINATION ${AOPLAN_PYTHON_INSTALL_DIR}/aoplan COMPONENT python)
