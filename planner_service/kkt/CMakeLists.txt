# Our linear solver for Ipopt's KKT systems (kkt_ldlt.*), behind the Pardiso 4 calling
# convention that Debian's Ipopt 3.11 loads by the name libpardiso.so (pardiso_abi.cpp).
# A shared library because that is how Ipopt finds it; the planner links it, so the loader
# finds it through the program's RUNPATH and Ipopt's dlopen gets the copy already loaded.
add_library(duo_kkt_ldlt STATIC kkt_ldlt.cpp)
target_include_directories(duo_kkt_ldlt PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(duo_kkt_ldlt PUBLIC Eigen3::Eigen)
set_target_properties(duo_kkt_ldlt PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(duo_kkt_pardiso SHARED pardiso_abi.cpp)
target_link_libraries(duo_kkt_pardiso PRIVATE duo_kkt_ldlt)
target_include_directories(duo_kkt_pardiso INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(duo_kkt_pardiso PROPERTIES
  OUTPUT_NAME pardiso
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/tetherduo)
# SONAME exactly libpardiso.so, unversioned: the name Ipopt asks dlopen for.
target_link_options(duo_kkt_pardiso PRIVATE "LINKER:-soname,libpardiso.so")
