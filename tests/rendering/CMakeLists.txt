# Tests of the rendering layer (ctest prefix rendering.).
tracepick_add_test(depth_renderer_test depth_renderer_test.cc)
tracepick_add_test(depth_noise_test depth_noise_test.cc)
