gamecomic_add_tests(render_tests
  SOURCES renderer_test.cpp golden_test.cpp test_scene.cpp world_render_test.cpp
  LIBS gc_render)
