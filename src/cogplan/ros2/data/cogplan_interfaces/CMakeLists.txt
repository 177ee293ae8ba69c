cmake_minimum_required(VERSION 3.20)
project(cogplan_interfaces)
find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(action_msgs REQUIRED)
rosidl_generate_interfaces(${PROJECT_NAME}
  "action/RunCommand.action"
  DEPENDENCIES action_msgs)
ament_package()

# --- PyPI-wheel workaround -------------------------------------------------
# The ros-kilted-* wheels were built in a manylinux container; their exported
# CMake targets (*__rosidl_generator_py) carry that container's Python and
# NumPy include dirs (/opt/python/cp311-cp311/...). Rewrite them to this
# interpreter's dirs, otherwise the CMake generate step fails.
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module NumPy)
get_directory_property(_imported IMPORTED_TARGETS)
foreach(_t IN LISTS _imported)
  get_target_property(_inc ${_t} INTERFACE_INCLUDE_DIRECTORIES)
  if(_inc AND "${_inc}" MATCHES "/opt/python/")
    list(TRANSFORM _inc REPLACE "^/opt/python/.*/include/python3\\.[0-9]+$" "${Python3_INCLUDE_DIRS}")
    list(TRANSFORM _inc REPLACE "^/opt/python/.*/numpy/_core/include$" "${Python3_NumPy_INCLUDE_DIRS}")
    set_target_properties(${_t} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_inc}")
  endif()
  get_target_property(_lnk ${_t} INTERFACE_LINK_LIBRARIES)
  if(_lnk AND "${_lnk}" MATCHES "/opt/python/")
    message(WARNING "${_t} links ${_lnk}")
  endif()
endforeach()
