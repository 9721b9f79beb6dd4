# The Python module (docs/PYTHON.md): polyview._polyview, a CPython extension built with Debian's
# pybind11 against Debian's python3 (its numpy is python3-numpy), into build/python/polyview/ beside
# the package's .py files and stubs, so that PYTHONPATH=build/python python3 -c "import polyview"
# works; `cmake --install` puts the package into that python's site-packages, with the image
# module beside the extension (where image/oiio_module_loader.cpp looks).
set(POLYVIEW_PYTHON "/usr/bin/python3" CACHE FILEPATH "The Python the module is built for (Debian's)")
set(Python_EXECUTABLE "${POLYVIEW_PYTHON}")
find_package(Python 3 COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
if(Python_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
set(POLYVIEW_PYTHON_PACKAGE "${PROJECT_BINARY_DIR}/python/polyview" PARENT_SCOPE)
if(NOT pybind11_FOUND)
  message(WARNING "polyview: no pybind11 (pybind11-dev) or Python ${POLYVIEW_PYTHON}: the Python module is not built "
                  "(scripts/setup.sh installs them; its test fails under CI=true)")
  set(POLYVIEW_PYTHON_BUILT OFF PARENT_SCOPE)
  return()
endif()
set(POLYVIEW_PYTHON_BUILT ON PARENT_SCOPE)
set(package "${PROJECT_BINARY_DIR}/python/polyview")

# The C++ that does the work (no pybind11 in it: quick to build), then the thin binding.
add_library(pv_python_core STATIC src/gl_worker.cpp src/scene_input.cpp src/mesh_cache.cpp src/renderer_core.cpp)
target_include_directories(pv_python_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(pv_python_core PUBLIC pv_batch pv_render Threads::Threads PRIVATE polyview_warnings)

# NO_EXTRAS: no link-time optimisation (a serial LTO link of the whole library took minutes on CI's
# two cores; the binding only converts, the library it calls is optimised as for the CLI).
pybind11_add_module(polyview_python MODULE NO_EXTRAS src/module.cpp src/errors.cpp src/scene_arg.cpp src/arrays.cpp
                    src/bind_renderer.cpp src/bind_images.cpp src/bind_validate.cpp src/bind_contact_sheet.cpp)
target_link_libraries(polyview_python PRIVATE pv_python_core pv_contact_sheet polyview_warnings)
set_target_properties(polyview_python PROPERTIES OUTPUT_NAME _polyview LIBRARY_OUTPUT_DIRECTORY "${package}")

set(package_files polyview/__init__.py polyview/errors.py polyview/__init__.pyi polyview/_polyview.pyi
                  polyview/errors.pyi polyview/py.typed)
foreach(f IN LISTS package_files)
  configure_file(${f} "${PROJECT_BINARY_DIR}/python/${f}" COPYONLY)
endforeach()

# Installed: <site-packages>/polyview/ (Debian's python3 reads /usr/lib/python3/dist-packages and,
# for /usr/local, /usr/local/lib/python3.X/dist-packages).
# Debian's scheme names the folder under /usr ("local/lib/python3.11/dist-packages"): under any
# prefix it is lib/python3.11/dist-packages, which Debian's python3 reads for /usr and /usr/local.
execute_process(COMMAND "${Python_EXECUTABLE}" -c
                        "import sysconfig; p = sysconfig.get_path('platlib', vars={'platbase': '.', 'base': '.'}); print(p[6:] if p.startswith('local/') else p)"
                OUTPUT_VARIABLE site_relative OUTPUT_STRIP_TRAILING_WHITESPACE)
set(POLYVIEW_PYTHON_INSTALL_DIR "${site_relative}/polyview" CACHE STRING "The package's folder under the install prefix")
install(TARGETS polyview_python LIBRARY DESTINATION "${POLYVIEW_PYTHON_INSTALL_DIR}")
install(TARGETS polyview_oiio LIBRARY DESTINATION "${POLYVIEW_PYTHON_INSTALL_DIR}")
foreach(f IN LISTS package_files)
  install(FILES ${f} DESTINATION "${POLYVIEW_PYTHON_INSTALL_DIR}")
endforeach()
