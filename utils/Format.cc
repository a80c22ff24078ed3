#include "utils/Format.hh"

#include <sstream>

namespace compax {

std::string Join(const std::vector<std::string> &v, const char *sep)
{
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
  return s;
}

std::string FormatReals(const std::vector<double> &v)
{
  std::ostringstream s;
  for (size_t i = 0; i < v.size(); ++i) s << (i ? "," : "") << v[i];
  return s.str();
}

std::string FormatReal(double v) { return FormatReals({v}); }

}  // namespace compax
