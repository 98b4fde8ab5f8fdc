# Finds the OpenCV module packages (Debian's libopencv-<module>-dev ship no CMake config or
# pkg-config file) and makes one imported target per module: OpenCV::core, OpenCV::imgproc,
# OpenCV::imgcodecs, OpenCV::photo.
#
#   find_package(OpenCVModules REQUIRED COMPONENTS core imgproc)
#
# Sets OpenCVModules_FOUND, OpenCVModules_INCLUDE_DIR and OpenCVModules_<module>_FOUND.
include(FindPackageHandleStandardArgs)

if(NOT OpenCVModules_FIND_COMPONENTS)
  set(OpenCVModules_FIND_COMPONENTS core imgproc imgcodecs photo)
endif()

find_path(OpenCVModules_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4)

set(_opencv_module_dependencies_imgproc core)
set(_opencv_module_dependencies_imgcodecs core imgproc)
set(_opencv_module_dependencies_photo core imgproc)

foreach(_module IN LISTS OpenCVModules_FIND_COMPONENTS)
  find_library(OpenCVModules_${_module}_LIBRARY NAMES opencv_${_module})
  if(OpenCVModules_INCLUDE_DIR AND OpenCVModules_${_module}_LIBRARY
     AND EXISTS "${OpenCVModules_INCLUDE_DIR}/opencv2/${_module}.hpp")
    set(OpenCVModules_${_module}_FOUND TRUE)
  else()
    set(OpenCVModules_${_module}_FOUND FALSE)
  endif()
  mark_as_advanced(OpenCVModules_${_module}_LIBRARY)
endforeach()
mark_as_advanced(OpenCVModules_INCLUDE_DIR)

find_package_handle_standard_args(OpenCVModules
  REQUIRED_VARS OpenCVModules_INCLUDE_DIR
  HANDLE_COMPONENTS)

if(OpenCVModules_FOUND)
  foreach(_module IN LISTS OpenCVModules_FIND_COMPONENTS)
    if(OpenCVModules_${_module}_FOUND AND NOT TARGET OpenCV::${_module})
      add_library(OpenCV::${_module} UNKNOWN IMPORTED GLOBAL)
      set_target_properties(OpenCV::${_module} PROPERTIES
        IMPORTED_LOCATION "${OpenCVModules_${_module}_LIBRARY}"
        INTERFACE_INCLUDE_DIRECTORIES "${OpenCVModules_INCLUDE_DIR}")
      foreach(_dependency IN LISTS _opencv_module_dependencies_${_module})
        if(TARGET OpenCV::${_dependency})
          set_property(TARGET OpenCV::${_module} APPEND PROPERTY
            INTERFACE_LINK_LIBRARIES OpenCV::${_dependency})
        endif()
      endforeach()
    endif()
  endforeach()
endif()
