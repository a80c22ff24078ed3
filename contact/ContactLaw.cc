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

double ContactLaw::dampedEnergy(double x, double xn, double a) const
{
  // The damped traction p(s) + a(s − xn) increases with s and is −a·xn <= 0 at s = 0: it is
  // clamped below its root s* in [0, xn) and Ψ(x) = φ(x) − φ(s*) + a/2 [(x − xn)² − (s* − xn)²]
  // above. The root in closed form: linear law (k/t + a) s = a xn; halo law
  // a s² − B s + a xn t = 0 with B = k + a (t + xn), the smaller root, written without
  // cancellation.
  if (x <= 0.0) return 0.0;
  double s = 0.0;
  if (xn > 0.0) {
    if (type == ContactLawType::Linear) {
      s = a * xn / (k / t + a);
    } else {
      const double B = k + a * (t + xn);
      s = 2.0 * a * xn * t / (B + std::sqrt(B * B - 4.0 * a * a * xn * t));
    }
  }
  if (x <= s) return 0.0;
  return energy(x) - energy(s) + 0.5 * a * ((x - xn) * (x - xn) - (s - xn) * (s - xn));
}

}  // namespace compax
