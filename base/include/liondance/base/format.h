#pragma once
// Numbers as text for people: messages, the settings tables, SVG. The three
// printf forms the project prints, in one place, so a value reads the same
// wherever it appears. Machine-read files have their own writers (formatJson
// for plans and scenes, motion_io's fixed-decimal writer for motions).

#include <string>

namespace liondance {

/// `v` as printf's "%g": six significant digits, trailing zeros dropped,
/// an exponent when very large or small ("0.05", "16", "1e+06", "inf").
/// The same text as `std::ostream << v`.
std::string formatShort(double v);
/// `v` with `digits` significant digits ("%.*g"): formatSignificant(0.95, 4) is "0.95".
std::string formatSignificant(double v, int digits);
/// `v` with `decimals` digits after the point ("%.*f"): formatFixed(0.9, 3) is "0.900".
std::string formatFixed(double v, int decimals);

}  // namespace liondance
