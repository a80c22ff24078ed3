// packing.csv: the bed a run starts from, one row per particle, written by every run before its
// first step. With it, a bed is reproduced as -particles_layout list, read by another code, or its
// density recomputed independently of compax.
//
// Columns: id, x, y[, z] (centre, mm), shape (disc, ellipse, sphere), radius (mm; an ellipse's
// semi-major axis), aspect (semi-major over semi-minor axis; 1 for discs and spheres), orientation
// (radians about z of the semi-major axis), material. Numbers carry 17 significant digits, so a bed written twice from
// the same seed gives the same file byte for byte.
#pragma once

#include <petscsys.h>

#include <string>

#include "solver/scene/Scene.hh"

namespace compax {

std::string PackingTable(const Scene &scene);
PetscErrorCode WritePacking(const std::string &dir, const Scene &scene);

}  // namespace compax
