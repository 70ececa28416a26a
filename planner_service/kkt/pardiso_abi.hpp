#pragma once
// The one symbol of libpardiso.so (pardiso_abi.cpp) that the planner calls by name: calling
// it keeps the library among the program's dependencies, so that Ipopt's dlopen finds it,
// and its answer says that the libpardiso.so loaded is this one.

inline constexpr int kKktLdltAbiVersion = 1;

extern "C" int duo_kkt_ldlt_abi_version();
