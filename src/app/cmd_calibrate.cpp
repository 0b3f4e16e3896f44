// app/cmd_calibrate: `tumble calibrate` prints the restitution <-> normal
// damping mapping of the contact law (laws/restitution), so users can pick
// c_n for a measured restitution or see what a c_n means; --law
// linear_spring_dashpot gives the linear law's damping ratio instead (the
// two Hertz laws share the normal force and so the mapping).
#include <cstdio>
#include <string>

#include "app/cli_checks.hpp"
#include "app/commands.hpp"
#include "laws/contact_law_names.hpp"
#include "laws/restitution.hpp"

namespace tumble::app {
namespace {
struct CalibrateOptions {
  double restitution = -1;
  double damping = -1;
  std::string law = "zhou2002";
} calibrate_options;
}  // namespace

Command register_calibrate(CLI::App& app) {
  auto* cmd = app.add_subcommand("calibrate", "restitution coefficient <-> damping coefficient c_n of the contact law");
  cmd->add_option("--restitution", calibrate_options.restitution, "print c_n for this e")->check(CLI::Range(0.01, 1.0));
  cmd->add_option("--damping", calibrate_options.damping, "print e for this c_n")->check(non_negative_number());
  cmd->add_option("--law", calibrate_options.law, "the contact law ([contact] law; default zhou2002)")
      ->check(CLI::IsMember(laws::contact_law_names()));
  return {cmd, [](const CommonOptions&) {
            const auto& o = calibrate_options;
            const laws::NormalLaw law = laws::normal_law_of(laws::contact_law_named(o.law));
            const bool linear = law == laws::NormalLaw::linear;
            const char* name = linear ? "zeta" : "c_n";
            if (o.restitution >= 0) {
              std::printf("restitution %.6g -> %s %.8g\n", o.restitution, name,
                          laws::damping_from_restitution(o.restitution, law));
              return 0;
            }
            if (o.damping >= 0) {
              const auto s = laws::dimensionless_impact(o.damping, law);
              std::printf("%s %.6g -> restitution %.8g (contact time %.5g T, max overlap %.5g X)\n", name, o.damping,
                          s.restitution, s.duration, s.max_overlap);
              return 0;
            }
            if (linear)
              std::printf("# Restitution e against the damping ratio zeta of the linear law\n"
                          "# F_n = max(k_n delta + 2 zeta sqrt(m* k_n) V_n, 0) (clipped, never attractive).\n"
                          "# e depends on zeta only (independent of speed, mass and stiffness).\n"
                          "#   e        zeta\n");
            else
              std::printf("# Restitution e against the normal damping coefficient c_n of\n"
                          "# F_dn = -c_n (6 m* Y* sqrt(R* delta))^0.5 V_n (clipped, never attractive).\n"
                          "# e depends on c_n only (independent of speed, size and stiffness).\n"
                          "#   e        c_n\n");
            for (double e = 0.1; e < 0.999; e += 0.1)
              std::printf("  %.2f   %.6f\n", e, laws::damping_from_restitution(e, law));
            std::printf("  %.2f   %.6f\n", 0.95, laws::damping_from_restitution(0.95, law));
            return 0;
          }};
}

}  // namespace tumble::app
