#include "liondance/base/format.h"

#include <cstdio>

namespace liondance {

std::string formatShort(double v) { return formatSignificant(v, 6); }

std::string formatSignificant(double v, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
  return buffer;
}

std::string formatFixed(double v, int decimals) {
  // Wide enough for 1e308 with its decimals; longer text is cut, never overrun.
  char buffer[400];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
  return buffer;
}

}  // namespace liondance
