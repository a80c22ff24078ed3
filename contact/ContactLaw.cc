#include "contact/ContactLaw.hh"

#include <cmath>

namespace compax {

double ContactLaw::energy(double x) const
{
  if (x <= 0.0) return 0.0;
  if (type == ContactLawType::Linear) return 0.5 * k / t * x * x;
  // ∫0^x k·s/(t−s) ds = k·(−x − t·ln(1 − x/t)); log1p keeps it accurate for x << t.
  return k * (-x - t * std::log1p(-x / t));
}

}  // namespace compax
