// Test main: initialises Kokkos once for all backends and traps invalid
// floating-point operations (NaN production), division by zero and overflow
// on the host, so a NaN in host code fails the test that made it.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include <Kokkos_Core.hpp>
#include <cfenv>

int main(int argc, char* argv[]) {
  Kokkos::ScopeGuard kokkos(argc, argv);
  feenableexcept(FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW);
  return Catch::Session().run(argc, argv);
}
