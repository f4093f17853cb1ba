// glint/core/format_number.h -- numbers in reports and messages.
//
// Conventions
//  - format_number(v, digits): v with `digits` significant digits, as std::ostream writes
//    it by default (%g-like: 0.125, 1e-07, 12345.7; "inf", "-inf", "nan").
//  - The C++ "C" locale always (no thousands separator, '.' as the decimal point), whatever
//    the process's locale: reports are compared as text.
#pragma once

#include <string>

namespace glint {

std::string format_number(double v, int digits);

}  // namespace glint
