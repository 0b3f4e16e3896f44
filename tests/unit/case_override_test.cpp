// --set dotted.key=value overrides: values as TOML or bare strings, array
// entries by index, and the same schema checks as the file, with messages
// that name the override instead of a line.
#include <catch2/catch.hpp>

#include "case_test_support.hpp"
#include "config/case_file.hpp"
#include "core/error.hpp"

using namespace tumble;
using namespace tumble::config;
using namespace tumble::config::testing;
using Catch::Matchers::Contains;

namespace {
std::string error_of(const std::vector<std::string>& overrides, const std::string& text = two_spheres) {
  try {
    read_case_text(text, "two.toml", overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("overrides replace values, create absent keys and reach array entries", "[config][unit]") {
  const CaseConfig c = read_case_text(two_spheres, "two.toml",
                                      {"simulation.time_step=2e-7", "simulation.accumulation=atomic",
                                       "simulation.gravity=[0, 0, -1.62]", "particle.1.radius=0.005",
                                       "particle[0].species=1", "neighbour.skin = 0.001"});
  CHECK(*c.time_step == 2e-7);
  CHECK(c.accumulation == Accumulation::atomic);  // a bare word reads as a string
  CHECK(c.gravity.z == -1.62);
  CHECK(c.particles[1].radius == 0.005);
  CHECK(c.particles[0].species == 1);
  CHECK(c.skin == 0.001);  // [neighbour] did not exist in the file
  CHECK_THAT(c.text, Contains("time_step = 2e-07\n") && Contains("accumulation = \"atomic\"\n") &&
                         Contains("[neighbour]\nskin = 0.001\n"));
}

TEST_CASE("a value that reads as a string and is needed as a number is refused naming the override", "[config][unit]") {
  CHECK_THAT(error_of({"simulation.time_step=abc"}),
             Contains("--set simulation.time_step=abc: [simulation] time_step = \"abc\": expected a number or \"auto\""));
  CHECK_THAT(error_of({"particle.0.radius=-1"}), Contains("--set particle.0.radius=-1: [[particle]] #0 radius = -1: must be > 0"));
}

TEST_CASE("an override of a key the schema does not know is refused like a typo", "[config][unit]") {
  CHECK_THAT(error_of({"simulation.time_stp=1e-7"}),
             Contains("--set simulation.time_stp=1e-7: unknown key 'time_stp' in [simulation] (did you mean 'time_step'?)"));
  CHECK_THAT(error_of({"simulaton.time_step=1e-7"}),
             Contains("--set simulaton.time_step=1e-7: unknown table [simulaton] (did you mean 'simulation'?)"));
}

TEST_CASE("malformed overrides are refused with the reason", "[config][unit]") {
  CHECK_THAT(error_of({"simulation.time_step"}), Contains("--set simulation.time_step: expected key=value"));
  CHECK_THAT(error_of({"=3"}), Contains("--set =3: the key before '=' is empty"));
  CHECK_THAT(error_of({"particle.5.radius=1"}), Contains("--set particle.5.radius=1: 'particle' has 2 entries (indices from 0), no entry '5'"));
  CHECK_THAT(error_of({"simulation.duration.x=1"}), Contains("'simulation.duration' is a single value"));
  CHECK_THAT(error_of({"simulation..duration=1"}), Contains("empty part in the key"));
}

TEST_CASE("the file's own errors keep their lines when overrides are given", "[config][unit]") {
  const std::string text = replaced(two_spheres, "friction = 0.3", "friction = -0.3");
  CHECK_THAT(error_of({"simulation.time_step=2e-7"}, text),
             Contains("two.toml" + line_tag(text, "friction = -0.3") + " [contact.particle_particle] friction = -0.3"));
}

TEST_CASE("[neighbour] list picks the layout, and a full list is refused for the atomic mode", "[config][unit]") {
  CHECK(read_case_text(two_spheres, "two.toml").pair_list == PairList::automatic);
  CHECK(read_case_text(two_spheres, "two.toml", {"neighbour.list=half"}).pair_list == PairList::half);
  CHECK(read_case_text(two_spheres, "two.toml", {"neighbour.list=full"}).pair_list == PairList::full);
  CHECK_THAT(error_of({"neighbour.list=quarter"}), Contains("[neighbour] list = \"quarter\"") && Contains("\"half\""));
  CHECK_THAT(error_of({"simulation.accumulation=atomic", "neighbour.list=full"}),
             Contains("[neighbour] list = \"full\": the atomic accumulation sums each pair once over the half list"));
}
