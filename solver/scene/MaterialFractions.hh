#pragma once
// Mixtures by fraction (-particles_material_fractions soft_ductile:0.25,brittle:0.75): the
// particles of any layout get their materials at random, from -particles_material_seed, so that
// each material makes up its fraction of the particles' volume (-particles_material_basis volume,
// the default: how a powder blend is specified) or of their number (basis number).
//
// Rule:
// - number: material k gets round(f_k N) particles, the rounding by largest remainder so that the
//   counts add up to N; the particles are visited in a random order (Fisher–Yates on splitmix64)
//   and dealt out in the order the materials are listed.
// - volume: the particles are visited in a random order, and each goes to the material furthest
//   below its target volume f_k V (V the particles' total volume; ties to the first listed). So
//   every fraction ends within one particle's volume of its target, and the largest particles
//   are not all given to one material.
#include <petscsys.h>

#include <cstdint>
#include <string>
#include <vector>

#include "solver/scene/Scene.hh"

namespace compax {

struct MaterialFraction {
  std::string material;
  double fraction = 0.0;
};

enum class FractionBasis { Volume, Number };

// Assigns materials to the particles (their radii and dim set the volumes).
void AssignByFraction(int dim, const std::vector<MaterialFraction> &fractions, FractionBasis basis,
                      std::uint64_t seed, std::vector<ParticleDesc> &particles);

// Reads -particles_material_fractions, -particles_material_basis and -particles_material_seed;
// set: whether fractions were given (then the particles' materials are assigned).
PetscErrorCode ApplyMaterialFractions(MPI_Comm comm, int dim, std::vector<ParticleDesc> &particles, bool &set);

}  // namespace compax
