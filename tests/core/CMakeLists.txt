# Tests of tetherduo::core: one executable per unit.
duo_add_test(NAME core_distance_field_test SOURCES test_distance_field.cpp LIBS duo_core LABELS core)
