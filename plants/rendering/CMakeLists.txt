# Depth / part-id / color renderer of triangle meshes (core library, Eigen only).
target_sources(tracepick PRIVATE render_scene.cc depth_renderer.cc depth_noise.cc)
