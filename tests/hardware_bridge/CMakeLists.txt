# Tests of the hardware bridge: protocol, parser, emulator, serial port, driver, safety and
# the duo-bridge program against the emulator.
duo_add_test(NAME test_hardware_bridge_protocol
  SOURCES test_golden_vectors.cpp test_packet_parser.cpp
  LIBS duo_hardware_bridge
  LABELS hardware_bridge)
duo_add_test(NAME test_hardware_bridge_emulator
  SOURCES test_emulated_servo.cpp test_emulated_bus.cpp
  LIBS duo_dynamixel_emulation duo_hardware_bridge
  LABELS hardware_bridge)
duo_add_test(NAME test_hardware_bridge_state
  SOURCES test_bridge_state.cpp
  LIBS duo_hardware_bridge
  LABELS hardware_bridge)
duo_add_test(NAME test_hardware_bridge_driver
  SOURCES test_wheel_driver.cpp
  LIBS duo_hardware_bridge duo_dynamixel_emulation
  LABELS hardware_bridge)
duo_add_test(NAME test_hardware_bridge_safety
  SOURCES test_bridge.cpp
  LIBS duo_hardware_bridge duo_dynamixel_emulation duo_test_support
  LABELS hardware_bridge)
if(TARGET duo-bridge)
  duo_add_test(NAME test_hardware_bridge_program
    SOURCES test_duo_bridge.cpp
    LIBS duo_dynamixel_emulation duo_services duo_test_support
    LABELS hardware_bridge
    TIMEOUT 60)
  add_dependencies(test_hardware_bridge_program duo-bridge)
  duo_add_test(NAME test_hardware_bridge_outbox
    SOURCES test_outbox.cpp
    LIBS duo_hardware_bridge duo_services
    LABELS hardware_bridge)
  target_include_directories(test_hardware_bridge_outbox PRIVATE ${DUO_SOURCE_DIR}/hardware_bridge/app)
endif()
add_subdirectory(fuzz)
