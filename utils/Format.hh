// Numbers and lists as compax writes them in messages and in -help: plain C++ (no PETSc), so that
// every layer may use them.
#pragma once

#include <string>
#include <vector>

namespace compax {

std::string Join(const std::vector<std::string> &v, const char *sep = ",");

// Comma-separated, in the shortest form of six significant digits ("0,-0.005").
std::string FormatReals(const std::vector<double> &v);

// One number for a message: PETSc's %g prints integral values with a trailing '.' ("-1."), this
// does not ("-1").
std::string FormatReal(double v);

}  // namespace compax
