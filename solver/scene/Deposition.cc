#include "solver/scene/Deposition.hh"

#include <algorithm>
#include <cmath>

#include "utils/Format.hh"

namespace compax {

namespace {

struct Disc {
  double x, y, rho;  // centre, and radius plus half the clearance
};

// What a disc touches: a disc (id), or the floor or a side (id -1), with the unit normal from it
// towards the disc.
struct Contact {
  int id;
  double nx, ny;
};

// The discs at rest, and the bounds their centres keep from the box's floor and sides.
class Pile {
 public:
  Pile(const std::array<double, 3> &lower, const std::array<double, 3> &upper, double clearance)
    : left_(lower[0] + 0.5 * clearance), right_(upper[0] - 0.5 * clearance), floor_(lower[1] + 0.5 * clearance)
  {}

  // Drops a disc of radius rho (clearance included) at x; returns where it rests.
  PetscErrorCode drop(MPI_Comm comm, int id, double rho, double x, Disc &out);
  void add(const Disc &d) { discs_.push_back(d); }
  double top() const
  {
    double t = floor_;
    for (const Disc &d : discs_) t = std::max(t, d.y + d.rho);
    return t;
  }

 private:
  // What a disc at c touches.
  std::vector<Contact> contacts(const Disc &c) const;
  // From c straight down, past what it touches: the height where it first touches something new,
  // and what (disc index, or -1 for the floor).
  double fall(const Disc &c, const std::vector<Contact> &in, int &hit) const;
  // Rolling on disc j in direction s (+1 right, -1 left): where it first touches something else
  // (a disc, the floor, a side), or the end of the roll beside j's centre, where it falls.
  void roll(const Disc &c, int j, int s, Disc &at) const;

  double left_, right_, floor_;
  std::vector<Disc> discs_;
};

double Pile::fall(const Disc &c, const std::vector<Contact> &in, int &hit) const
{
  double best = floor_ + c.rho;
  hit = -1;
  for (size_t k = 0; k < discs_.size(); ++k) {
    bool touching = false;
    for (const auto &m : in) touching = touching || m.id == (int)k;
    if (touching) continue;
    const double dx = c.x - discs_[k].x, R = c.rho + discs_[k].rho;
    if (std::abs(dx) >= R) continue;
    const double h = discs_[k].y + std::sqrt(R * R - dx * dx);
    // Only what lies below: a disc that a rolling one just left is beside it, not under it.
    if (h > best && h <= c.y + 1e-12 * R) {
      best = h;
      hit = (int)k;
    }
  }
  return best;
}

void Pile::roll(const Disc &c, int j, int s, Disc &at) const
{
  const Disc &p = discs_[j];
  const double R = c.rho + p.rho;
  const double th0 = std::atan2(c.y - p.y, c.x - p.x);
  // Progress along the roll: the angle turned from th0, up to the horizontal through p's centre.
  const double end = s > 0 ? th0 : M_PI - th0;
  const double tol = 1e-12;
  double best = end;
  bool wall = false;
  const auto consider = [&](double th, bool isWall) {
    const double phi = s > 0 ? th0 - th : th - th0;
    if (phi > tol && phi < best) {
      best = phi;
      wall = isWall;
    }
  };
  const double f = (floor_ + c.rho - p.y) / R;
  if (f >= 0.0 && f < 1.0) consider(s > 0 ? std::asin(f) : M_PI - std::asin(f), false);
  const double w = ((s > 0 ? right_ - c.rho : left_ + c.rho) - p.x) / R;
  if (std::abs(w) <= 1.0) consider(std::acos(w), true);
  for (size_t k = 0; k < discs_.size(); ++k) {
    if ((int)k == j) continue;
    const double dx = discs_[k].x - p.x, dy = discs_[k].y - p.y, d = std::hypot(dx, dy);
    const double Rk = c.rho + discs_[k].rho;
    if (d >= R + Rk || d <= std::abs(R - Rk)) continue;
    const double a = (R * R - Rk * Rk + d * d) / (2 * d), h = std::sqrt(std::max(R * R - a * a, 0.0));
    const double base = std::atan2(dy, dx), half = std::atan2(h, a);
    for (double th : {base + half, base - half}) {
      th = std::remainder(th, 2 * M_PI);  // (-π, π]: the roll's angles lie in [0, π]
      if (th >= -tol && th <= M_PI + tol) consider(th, false);
    }
  }
  const double th = s > 0 ? th0 - best : th0 + best;
  at = {p.x + R * std::cos(th), p.y + R * std::sin(th), c.rho};
  if (wall) at.x = s > 0 ? right_ - c.rho : left_ + c.rho;  // exactly on it
}

std::vector<Contact> Pile::contacts(const Disc &c) const
{
  std::vector<Contact> in;
  const double tol = 1e-10 * c.rho;
  for (size_t k = 0; k < discs_.size(); ++k) {
    const double dx = c.x - discs_[k].x, dy = c.y - discs_[k].y, d = std::hypot(dx, dy);
    if (d - c.rho - discs_[k].rho < tol) in.push_back({(int)k, dx / d, dy / d});
  }
  if (c.y - c.rho - floor_ < tol) in.push_back({-1, 0.0, 1.0});
  if (c.x - c.rho - left_ < tol) in.push_back({-1, 1.0, 0.0});
  if (right_ - c.x - c.rho < tol) in.push_back({-1, -1.0, 0.0});
  return in;
}

// Moving along t leaves every contact (or slides along it), within round-off.
bool Free(const std::vector<Contact> &in, double tx, double ty, int except)
{
  for (const auto &m : in)
    if (m.id != except && m.nx * tx + m.ny * ty < -1e-9) return false;
  return true;
}

PetscErrorCode Pile::drop(MPI_Comm comm, int id, double rho, double x, Disc &out)
{
  PetscFunctionBeginUser;
  Disc c{x, top() + rho, rho};
  for (int events = 0;; ++events) {
    PetscCheck(events < 100000, comm, PETSC_ERR_PLIB, "deposition: disc %d did not come to rest", id + 1);
    const std::vector<Contact> in = contacts(c);
    if (Free(in, 0.0, -1.0, -2)) {  // nothing below: it falls
      int hit;
      c.y = fall(c, in, hit);
      continue;
    }
    // Otherwise it rolls down over a disc it touches, if that moves it away from all the others;
    // of several such, the steepest. None: it is held (two supports either side, a wall, the floor).
    int pivot = -1, dir = 0;
    double steepest = 0.0;
    for (const auto &k : in) {
      if (k.id < 0 || k.ny <= 0.0) continue;
      const int s = k.nx > 0 ? 1 : (k.nx < 0 ? -1 : (id % 2 ? 1 : -1));
      const double tx = s > 0 ? k.ny : -k.ny, ty = s > 0 ? -k.nx : k.nx;
      if (ty < steepest && Free(in, tx, ty, k.id)) {
        steepest = ty;
        pivot = k.id;
        dir = s;
      }
    }
    if (pivot < 0) break;
    roll(c, pivot, dir, c);
  }
  out = c;
  PetscFunctionReturn(0);
}

}  // namespace

PetscErrorCode DepositDiscs(MPI_Comm comm, const std::array<double, 3> &lower, const std::array<double, 3> &upper,
                            double clearance, const std::vector<double> &radii, SplitMix64 &rng,
                            std::vector<ParticleDesc> &particles)
{
  PetscFunctionBeginUser;
  Pile pile(lower, upper, clearance);
  particles.assign(radii.size(), ParticleDesc());
  for (size_t i = 0; i < radii.size(); ++i) {
    const double rho = radii[i] + 0.5 * clearance, span = upper[0] - lower[0] - 2 * (rho + 0.5 * clearance);
    const double x = lower[0] + rho + 0.5 * clearance + span * rng.uniform();
    Disc d;
    PetscCall(pile.drop(comm, (int)i, rho, x, d));
    PetscCheck(d.y + rho + 0.5 * clearance <= upper[1] + 1e-12 * rho, comm, PETSC_ERR_USER_INPUT,
               "-particles_fill deposition: particle %d of %d comes to rest at y = %s, above the top of "
               "-particles_region (%s): ask for fewer particles or a taller region",
               (int)i + 1, (int)radii.size(), FormatReal(d.y).c_str(), FormatReal(upper[1]).c_str());
    pile.add(d);
    particles[i].center = {d.x, d.y, 0.0};
    particles[i].radius = radii[i];
  }
  PetscFunctionReturn(0);
}

}  // namespace compax
