evogait_add_test(render_tests SOURCES scene_test.cpp renderer_test.cpp LIBS evogait_render)
