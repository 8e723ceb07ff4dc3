// Private helpers for the options checks: one message shape for every stage,
// "<stage>: <field> must <rule>, got <value>", naming the field as Python names the argument.
#pragma once

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace matgrasp::detail {

template <class T>
[[noreturn]] void bad_option(const char* stage, const char* field, const char* rule, const T& got) {
  std::ostringstream s;
  s.precision(6);
  s << stage << ": " << field << " must " << rule << ", got " << got;
  throw std::invalid_argument(s.str());
}

template <class T>
void require(bool ok, const char* stage, const char* field, const char* rule, const T& got) {
  if (!ok) bad_option(stage, field, rule, got);
}

inline bool finite(double v) { return std::isfinite(v); }

}  // namespace matgrasp::detail
