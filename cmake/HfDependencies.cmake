# Third-party dependencies, all from Debian 12 packages (see scripts/setup.sh).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(spectra REQUIRED CONFIG)          # header only, Spectra 1.0.1 -> Spectra::Spectra
find_package(CHOLMOD REQUIRED)                 # cmake/FindCHOLMOD.cmake (SuiteSparse 5.12 has no config)
find_package(NLopt REQUIRED CONFIG)            # NLopt::nlopt
find_package(yaml-cpp REQUIRED CONFIG)         # target yaml-cpp
find_package(CLI11 REQUIRED CONFIG)            # CLI11::CLI11
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)   # Ipopt 3.11.9: pkg-config only
