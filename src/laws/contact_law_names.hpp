// laws/contact_law_names: the names of the contact laws a case or `tumble
// calibrate --law` may give ([contact] law), one list for the case reader,
// the command line and their messages; and which normal law each law's
// restitution is calibrated for. Host only.
#pragma once
#include <string>
#include <vector>

#include "laws/pair_params.hpp"
#include "laws/restitution.hpp"

namespace tumble::laws {

// In the order of ContactLaw's values.
inline const std::vector<std::string>& contact_law_names() {
  static const std::vector<std::string> names{"zhou2002", "hertz_mindlin_no_slip", "linear_spring_dashpot"};
  return names;
}

// The law of a name from contact_law_names() (the callers have checked it).
inline ContactLaw contact_law_named(const std::string& name) {
  const auto& names = contact_law_names();
  for (std::size_t k = 0; k < names.size(); ++k)
    if (names[k] == name) return static_cast<ContactLaw>(k);
  return ContactLaw::zhou2002;
}

// The two Hertz laws share the normal force and so its calibration.
inline NormalLaw normal_law_of(ContactLaw law) {
  return law == ContactLaw::linear_spring_dashpot ? NormalLaw::linear : NormalLaw::hertz;
}

}  // namespace tumble::laws
