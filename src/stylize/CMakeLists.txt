# stylize: the paper's cartoon and focus styles on the renderer's buffers (OpenCV).
add_library(gc_stylize
  action_lines.cpp
  ink.cpp
  lift.cpp
  stylize.cpp)
target_link_libraries(gc_stylize PUBLIC gc_artifacts gc_core OpenCV::core OpenCV::imgproc PRIVATE gamecomic_warnings)
