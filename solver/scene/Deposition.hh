// Geometric deposition of discs (-particles_fill deposition, 2D): the poured bed of a die fill,
// without a dynamic settling run. Each disc in turn is dropped at a random x from above the bed,
// falls straight down until it touches the floor or a disc, then rolls down over that disc until
// a second support holds it: the floor, a side of the box, or a disc on the other side of its
// centre. A disc that rolls off its support falls again. This is the sequential "drop and roll"
// construction of Visscher & Bolsterli (Nature 239, 1972), the one behind the deposit
// pre-processors of DEM codes; one size gives a density near 0.82 in 2D, against 0.55 for random
// sequential addition.
//
// Friction and elasticity play no part: a real pour is somewhat looser, and the compaction itself
// then rearranges it. Every disc keeps the clearance from every other disc and from the floor and
// sides; the box's top is where the bed must end.
#pragma once

#include <petscsys.h>

#include <array>
#include <vector>

#include "solver/scene/Scene.hh"
#include "utils/SplitMix64.hh"

namespace compax {

// Places discs of the given radii, in order, in the box [lower, upper] (2D). Fails, naming the
// disc, if the bed rises above the box.
PetscErrorCode DepositDiscs(MPI_Comm comm, const std::array<double, 3> &lower, const std::array<double, 3> &upper,
                            double clearance, const std::vector<double> &radii, SplitMix64 &rng,
                            std::vector<ParticleDesc> &particles);

}  // namespace compax
