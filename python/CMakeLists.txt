# The Python module granpipe (docs/python.md): the extension granpipe/_granpipe*.so
# (pybind11, the sources of this folder) and the pure-Python package granpipe/, assembled
# in <build>/python/granpipe (PYTHONPATH=<build>/python imports it) and installed under
# <prefix>/${GRANPIPE_PYTHON_INSTALL_DIR}/granpipe.
#
# The target is made here, not by granpipe_layer(): that makes static libraries and
# executables, this is a MODULE library for an interpreter (pybind11_add_module: Python's
# headers, its extension suffix, hidden symbols). It links the layers of its line in
# ARCHITECTURE.md's table all the same. The layer libraries are position-independent
# (CMAKE_POSITION_INDEPENDENT_CODE, top CMakeLists.txt), so they link into it as they are.
set(GRANPIPE_PYTHON_INSTALL_DIR "lib/python3.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where `cmake --install` puts the package granpipe, under the prefix")

file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# NO_EXTRAS: without pybind11's link-time optimisation (and stripping) in Release: the
# engine comes in as the layers' ordinary objects, the bindings gain nothing from it but a
# slower link.
pybind11_add_module(granpipe_python MODULE NO_EXTRAS ${sources})
set(public ${GRANPIPE_LAYER_python_PUBLIC})
set(private ${GRANPIPE_LAYER_python_PRIVATE})
list(TRANSFORM public PREPEND granpipe_)
list(TRANSFORM private PREPEND granpipe_)
target_link_libraries(granpipe_python PRIVATE ${public} ${private} granpipe_flags fmt::fmt
                      nlohmann_json::nlohmann_json)
target_include_directories(granpipe_python PRIVATE ${PROJECT_SOURCE_DIR})
set(package_dir ${PROJECT_BINARY_DIR}/python/granpipe)
set_target_properties(granpipe_python PROPERTIES OUTPUT_NAME _granpipe
                      LIBRARY_OUTPUT_DIRECTORY ${package_dir})

# The package's Python files, copied beside the extension (again whenever one changes).
file(GLOB package_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/granpipe/*.py)
foreach(file IN LISTS package_files)
  get_filename_component(name ${file} NAME)
  configure_file(${file} ${package_dir}/${name} COPYONLY)
endforeach()

install(TARGETS granpipe_python LIBRARY DESTINATION ${GRANPIPE_PYTHON_INSTALL_DIR}/granpipe)
install(FILES ${package_files} DESTINATION ${GRANPIPE_PYTHON_INSTALL_DIR}/granpipe)

# The C++ twin of bench/python/overhead.py (the paper's system, one advance(N), timed):
# what stepping from Python is compared with.
add_executable(granpipe_advance_bench ${PROJECT_SOURCE_DIR}/bench/python/advance.cpp)
target_link_libraries(granpipe_advance_bench PRIVATE granpipe_setup granpipe_scenario
                      granpipe_io granpipe_flags)
target_include_directories(granpipe_advance_bench PRIVATE ${PROJECT_SOURCE_DIR}/src)
set_target_properties(granpipe_advance_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                      ${PROJECT_BINARY_DIR}/bench)
