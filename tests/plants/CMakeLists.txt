# The plant port contract (plants/plant_ports.h).
tracepick_add_test(plant_ports_test plant_ports_test.cc)
