// The phase of a blender run as checkpoints store it (app/run_phase): the
// strings checkpoints have always held must keep reading to their phases, or
// old runs no longer resume.
#include <catch2/catch.hpp>

#include "app/run_phase.hpp"
#include "core/error.hpp"

using tumble::app::Phase;
using tumble::app::parse_phase;
using tumble::app::phase_name;

TEST_CASE("the phase names of existing checkpoints read to their phases and back", "[unit]") {
  CHECK(parse_phase("settling", "cp.h5") == Phase::settling);
  CHECK(parse_phase("settled", "cp.h5") == Phase::settled);
  CHECK(parse_phase("rotating", "cp.h5") == Phase::rotating);
  for (Phase p : {Phase::settling, Phase::settled, Phase::rotating}) CHECK(parse_phase(phase_name(p), "cp.h5") == p);
}

TEST_CASE("an unknown phase in a checkpoint is refused with the file named", "[unit]") {
  CHECK_THROWS_AS(parse_phase("Rotating", "runs/a/checkpoint.h5"), tumble::InputError);
  CHECK_THROWS_WITH(parse_phase("", "runs/a/checkpoint.h5"), Catch::Contains("runs/a/checkpoint.h5"));
}
