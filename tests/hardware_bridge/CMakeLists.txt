# Tests of the hardware bridge: protocol, parser, emulator, serial port, driver, safety and
# the duo-bridge program against the emulator.
duo_add_test(NAME test_hardware_bridge_protocol
  SOURCES test_golden_vectors.cpp
  LIBS duo_hardware_bridge)
