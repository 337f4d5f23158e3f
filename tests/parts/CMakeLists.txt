# Tests of the parts layer (ctest prefix parts.): mesh files, part meshes, mass properties, the
# parts catalogue and the geometric suction seal test.
tracepick_add_test(mesh_io_test mesh_io_test.cc)
tracepick_add_test(part_meshes_test part_meshes_test.cc)
tracepick_add_test(mass_properties_test mass_properties_test.cc)
tracepick_add_test(part_catalogue_test part_catalogue_test.cc)
tracepick_add_test(suction_seal_test suction_seal_test.cc)
