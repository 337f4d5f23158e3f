# Depth / part-id / color renderer of triangle meshes (core library).
