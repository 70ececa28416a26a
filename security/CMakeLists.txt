# tetherduo::security, DDS-free: the keystore of DDS Security (docs/security.md) and the
# pre-flight every program runs on its identity before Fast DDS reads the files. OpenSSL's
# library does the cryptography; Fast DDS never sees this library, only the files it writes.
duo_require_package(OpenSSL libssl-dev 3 COMPONENTS Crypto)

file(GLOB duo_security_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(duo_security STATIC ${duo_security_sources})
target_include_directories(duo_security PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                        PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(duo_security PUBLIC duo_common PRIVATE OpenSSL::Crypto)
add_library(tetherduo::security ALIAS duo_security)
duo_dds_free(duo_security)
