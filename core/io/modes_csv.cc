#include "core/io/modes_csv.h"

#include <cmath>
#include <cstdio>

namespace flexdyn::io {
namespace {

std::string Num(double v) {
  if (std::isnan(v)) return std::string();
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

}  // namespace

std::string ModesCsv(const std::vector<linear::Mode>& modes) {
  std::string text = "re,im,wn_rad_s,freq_Hz,zeta,tau_s\n";
  for (const linear::Mode& m : modes) {
    text += Num(m.eigenvalue.real()) + "," + Num(m.eigenvalue.imag()) + "," + Num(m.wn_rad_s) + "," +
            Num(m.freq_Hz) + "," + Num(m.zeta) + "," + Num(m.time_constant_s) + "\n";
  }
  return text;
}

}  // namespace flexdyn::io
