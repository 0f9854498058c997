#pragma once
// `slidebeam modes`: the table of eigenfrequencies the CLI prints (the analysis itself is
// io/case_modes.hpp; this file only formats it).
#include <cstdio>
#include <ostream>
#include <string>

#include "slidebeam/io/case_modes.hpp"

namespace slidebeam::app {

inline void print_modes_table(std::ostream& out, const io::CaseModes& m) {
  const ModalResult& r = m.modes;
  out << "modes about " << m.state << ": " << m.free_dofs << " free DOFs, " << r.method << "\n";
  char buf[256];
  std::snprintf(buf, sizeof buf, "%5s %16s %16s %16s\n", "mode", "omega [rad/s]", "f [Hz]", "period [s]");
  out << buf;
  for (int i = 0; i < r.count(); ++i) {
    if (r.stability[static_cast<std::size_t>(i)] == ModeStability::Unstable)
      std::snprintf(buf, sizeof buf, "%5d   unstable: omega^2 = %.7g rad^2/s^2 (grows as exp(%.7g t), t in s)\n", i + 1, r.omega2[i],
                    r.growth_rate(i));
    else
      std::snprintf(buf, sizeof buf, "%5d %16.7g %16.7g %16.7g%s\n", i + 1, r.omega(i), r.frequency(i), r.period(i),
                    r.stability[static_cast<std::size_t>(i)] == ModeStability::Neutral ? "   (neutral: |omega^2| <= its error bound)" : "");
    out << buf;
  }
}

}  // namespace slidebeam::app
