#include "glint/core/format_number.h"

#include <locale>
#include <sstream>

namespace glint {

std::string format_number(double v, int digits) {
  std::ostringstream s;
  s.imbue(std::locale::classic());
  s.precision(digits);
  s << v;
  return s.str();
}

}  // namespace glint
