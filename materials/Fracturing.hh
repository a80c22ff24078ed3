// Capability of a brittle material: it fails in cohesive links between its elements
// (materials/CohesiveLaw.hh; the links live in solver/fracture/CohesiveZone.hh), whose law takes
// the tensile strength f_t and the fracture energy G_f from here.
//
// A capability of its own rather than two virtuals on every Material<dim>: most materials do not
// fracture, and the point interface should not grow a member for each thing some models can do.
// A brittle model derives from Material<dim> and from Fracturing (today "rankine"); callers ask
// with fracturing(material), a cross dynamic_cast that is null for a material without it. The cast
// rather than an accessor on Material<dim> keeps that interface unaware of fracture altogether, so
// a new capability adds a class like this one and changes no other model; the query runs once per
// particle at setup, where its cost does not matter.
#pragma once

#include "materials/Material.hh"

namespace compax {

class Fracturing {
 public:
  virtual ~Fracturing() = default;
  virtual double tensileStrength() const = 0;  // f_t (MPa), > 0
  virtual double fractureEnergy() const = 0;   // G_f per unit crack area (N·mm/mm²), > 0
};

// The fracture capability of mat, or null when it does not fracture.
template <int dim>
const Fracturing *fracturing(const Material<dim> &mat) {
  return dynamic_cast<const Fracturing *>(&mat);
}

}  // namespace compax
