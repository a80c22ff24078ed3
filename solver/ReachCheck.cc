#include "solver/ReachCheck.hh"

#include <algorithm>
#include <cmath>
#include <deque>

#include "contact/RigidBody.hh"
#include "utils/Format.hh"

namespace compax {

namespace {

// The times at which body b's face is sampled: 64 per linear piece of its history.
std::vector<double> SampleTimes(const std::vector<double> &times)
{
  std::vector<double> t{times.front()};
  for (size_t k = 1; k < times.size(); ++k)
    for (int j = 1; j <= 64; ++j) t.push_back(times[k - 1] + (times[k] - times[k - 1]) * j / 64.0);
  return t;
}

}  // namespace

template <int dim>
PetscErrorCode UnreachableParticles(MPI_Comm comm, const Scene &scene, std::vector<std::string> &warnings)
{
  PetscFunctionBeginUser;
  warnings.clear();
  std::vector<RigidBody<dim>> bodies(scene.rigidBodies.size());
  for (size_t b = 0; b < bodies.size(); ++b) PetscCall(bodies[b].setFromOptions(comm, scene.rigidBodies[b]));
  double travel = 0.0;
  for (const auto &b : bodies)
    for (double t : b.historyTimes()) travel = std::max(travel, b.displacement(t).norm());
  const size_t n = scene.particles.size();
  std::vector<char> reached(n, 0);
  std::deque<size_t> front;
  for (size_t i = 0; i < n; ++i) {
    const ParticleDesc &p = scene.particles[i];
    typename RigidBody<dim>::Vec c;
    for (int d = 0; d < dim; ++d) c(d) = p.center[d];
    bool hit = std::any_of(p.velocity.begin(), p.velocity.end(), [](double v) { return v != 0.0; });
    for (const auto &b : bodies)
      for (double t : SampleTimes(b.historyTimes()))
        if (!hit && b.distance(c, t) <= p.radius + travel) hit = true;
    if (hit) reached[i] = 1, front.push_back(i);
  }
  // Whatever touches a reached particle can be loaded through it.
  while (!front.empty()) {
    const ParticleDesc &p = scene.particles[front.front()];
    front.pop_front();
    for (size_t j = 0; j < n; ++j) {
      if (reached[j]) continue;
      const ParticleDesc &q = scene.particles[j];
      double d2 = 0.0;
      for (int d = 0; d < dim; ++d) d2 += (p.center[d] - q.center[d]) * (p.center[d] - q.center[d]);
      if (std::sqrt(d2) <= p.radius + q.radius + travel) reached[j] = 1, front.push_back(j);
    }
  }
  for (size_t i = 0; i < n; ++i)
    if (!reached[i])
      warnings.push_back("particle " + std::to_string(i) + " (centre " +
                         FormatReals(std::vector<double>(scene.particles[i].center.begin(),
                                                         scene.particles[i].center.begin() + dim)) +
                         ") is out of reach: no rigid body or loaded particle comes within its radius plus the "
                         "largest travel, " + FormatReals({travel}) + " mm; it will carry no load");
  PetscFunctionReturn(0);
}

template PetscErrorCode UnreachableParticles<2>(MPI_Comm, const Scene &, std::vector<std::string> &);
template PetscErrorCode UnreachableParticles<3>(MPI_Comm, const Scene &, std::vector<std::string> &);

}  // namespace compax
