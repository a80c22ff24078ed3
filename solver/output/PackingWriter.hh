// packing.csv: the bed a run starts from, one row per particle, written by every run before its
// first step. With it, a bed is reproduced as -particles_layout list, read by another code, or its
// density recomputed independently of compax.
//
// Columns: id, x, y[, z] (centre, mm), shape (disc, ellipse, polygon, contour, sphere), radius
// (mm; the circumscribing radius: an ellipse's semi-major axis, a polygon's corner apex, a
// contour's farthest point), aspect (an ellipse's semi-major over semi-minor axis; 1 otherwise),
// orientation (radians about z of the shape's axis), sides and corner_radius (mm) of a rounded
// polygon (0 otherwise), material. Numbers carry 17 significant digits, so a bed written twice from
// the same seed gives the same file byte for byte.
#pragma once

#include <petscsys.h>

#include <string>

#include "solver/scene/Scene.hh"

namespace compax {

std::string PackingTable(const Scene &scene);
PetscErrorCode WritePacking(const std::string &dir, const Scene &scene);

}  // namespace compax
