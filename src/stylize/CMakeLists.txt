# stylize: the paper's cartoon and focus styles on the renderer's buffers (OpenCV).
find_package(OpenCVModules REQUIRED COMPONENTS core imgproc)

add_library(gc_stylize
  ink.cpp
  stylize.cpp)
target_link_libraries(gc_stylize PUBLIC gc_core OpenCV::core OpenCV::imgproc PRIVATE gamecomic_warnings)
