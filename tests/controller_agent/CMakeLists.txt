# The controller agent's tests. Suites are named Controller* so `ctest -R Controller` runs them.
duo_add_test(NAME controller_dynamics_test SOURCES test_dynamics.cpp LIBS duo_controller)
