# pipeline: every stage for several points of view and levels of detail, sharing the work
# (gamecomic book), and the report of how well each book tells its story.
add_library(gc_pipeline pipeline.cpp report.cpp)
target_link_libraries(gc_pipeline PUBLIC gc_artifacts gc_core
  PRIVATE gc_publish gc_layout gc_panels gc_lettering gc_director gc_scener gc_render gc_world gc_log
  OpenCV::imgcodecs fmt::fmt gamecomic_warnings)
