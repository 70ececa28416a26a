# Cross-compiles for the robots' Raspberry Pis (Debian arm64) on a Debian amd64 host, with
# Debian's cross compiler (crossbuild-essential-arm64) and the arm64 libraries installed
# multiarch (apt-get install libfoo-dev:arm64) under /usr/lib/aarch64-linux-gnu.
# scripts/cross-build-arm64 installs all of that and uses this file:
#   cmake -S . -B build-arm64 -G Ninja \
#         -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/aarch64-linux-gnu.cmake -DDUO_ROBOT_ONLY=ON
#
# DUO_CROSS_EXTRA_ROOT (optional): a folder holding arm64 packages unpacked with dpkg-deb -x,
# for those whose -dev package cannot be installed beside the amd64 one (libyaml-cpp-dev is
# not Multi-Arch: same; installing its arm64 build would remove the amd64 one). It is searched
# after / for packages, libraries and headers.

set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_LIBRARY_ARCHITECTURE aarch64-linux-gnu)

set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)
# GCC notes that passing some structs (std::pair<double, double>) changed ABI in GCC 10.1 on
# AArch64: everything on the Pi is built by GCC 12 (ours and Debian's), so the note says nothing.
set(CMAKE_CXX_FLAGS_INIT -Wno-psabi)

# Read again by every try_compile, which sees only the variables listed here.
list(APPEND CMAKE_TRY_COMPILE_PLATFORM_VARIABLES DUO_CROSS_EXTRA_ROOT)

# Multiarch: the target's files live in the host's own tree, under the aarch64-linux-gnu
# folders, so the root is /. ONLY keeps find_package/find_library/find_path from falling back
# to host-only prefixes; CMAKE_LIBRARY_ARCHITECTURE makes them look in lib/aarch64-linux-gnu
# (never lib/x86_64-linux-gnu).
set(CMAKE_FIND_ROOT_PATH /)
if(DUO_CROSS_EXTRA_ROOT)
  list(APPEND CMAKE_FIND_ROOT_PATH ${DUO_CROSS_EXTRA_ROOT})
endif()
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
# Programs run on the build host: fastddsgen (Java), pkg-config, ccache.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)

# pkg-config reads the arm64 .pc files (and the architecture-independent ones), never the
# host's /usr/lib/x86_64-linux-gnu/pkgconfig.
set(_duo_pc_dirs /usr/lib/aarch64-linux-gnu/pkgconfig /usr/share/pkgconfig)
if(DUO_CROSS_EXTRA_ROOT)
  list(PREPEND _duo_pc_dirs ${DUO_CROSS_EXTRA_ROOT}/usr/lib/aarch64-linux-gnu/pkgconfig)
endif()
list(JOIN _duo_pc_dirs ":" _duo_pc_libdir)
set(ENV{PKG_CONFIG_LIBDIR} "${_duo_pc_libdir}")
unset(ENV{PKG_CONFIG_PATH})

# The Debian packages CPack makes say arm64: cmake/Packaging.cmake derives it from
# CMAKE_SYSTEM_PROCESSOR when cross-compiling. dpkg-shlibdeps finds the arm64 libraries' packages
# (their Depends) in the multiarch dpkg database.
