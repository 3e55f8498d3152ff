# Third-party dependencies, all from Debian 12 packages (scripts/install-deps installs them).
find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
find_package(nanoflann REQUIRED)
# HDF5, Debian's OpenMPI flavour (C API), for checkpoints (src/io/checkpoint_file.cpp).
pkg_check_modules(CARENA_HDF5 REQUIRED IMPORTED_TARGET hdf5-openmpi)
if(CARENA_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
# PETSc's pkg-config file gives its users -D_FORTIFY_SOURCE=2. Every target gets it, so that all
# can share one precompiled header (cmake/pch.cmake) and are hardened alike. glibc ignores it
# without optimization (the Debug build, but for the overset part at -O1).
add_compile_definitions(_FORTIFY_SOURCE=2)
