# batch: the books of many sessions from a manifest, one shard at a time (gamecomic batch), and
# the library page over them (gamecomic gallery).
add_library(gc_batch batch.cpp library.cpp manifest.cpp shard.cpp)
target_link_libraries(gc_batch PUBLIC gc_core
  PRIVATE gc_pipeline gc_publish gc_artifacts gc_render gamecomic_warnings)
