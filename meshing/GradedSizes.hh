// The size parameters DiscMeshParams and SphereMeshParams share (radius, h_surface, h_interior,
// grading_distance, order: a round particle, fine at its surface, graded towards its centre),
// with one meaning and one set of checks for both.
#pragma once

#include <cmath>
#include <sstream>
#include <string>

namespace compax {

// The grading distance actually used for p: <= 0 selects half the radius.
template <class P>
double GradingDistance(const P &p)
{
  return p.grading_distance > 0 ? p.grading_distance : 0.5 * p.radius;
}

// Why the shared size parameters of p are refused, without a mesher's prefix (empty: valid).
template <class P>
std::string GradedSizesProblem(const P &p)
{
  std::ostringstream msg;
  if (!(std::isfinite(p.radius) && p.radius > 0)) {
    msg << "radius must be a finite positive number (got " << p.radius << ")";
  } else if (!(std::isfinite(p.h_surface) && p.h_surface > 0)) {
    msg << "h_surface must be a finite positive number (got " << p.h_surface << ")";
  } else if (!(std::isfinite(p.h_interior) && p.h_interior >= p.h_surface)) {
    msg << "h_interior must be finite and >= h_surface (got h_interior = " << p.h_interior
        << ", h_surface = " << p.h_surface << ")";
  } else if (p.h_surface > p.radius) {
    // Coarser than this leaves fewer than ~6 edges around a great circle: not a round particle.
    msg << "h_surface must not exceed the radius (got h_surface = " << p.h_surface << ", radius = " << p.radius
        << ")";
  } else if (std::isnan(p.grading_distance) || std::isinf(p.grading_distance)) {
    msg << "grading_distance must be finite (<= 0 selects 0.5 * radius)";
  } else if (p.order != 1 && p.order != 2) {
    msg << "order must be 1 or 2 (got " << p.order << ")";
  }
  return msg.str();
}

}  // namespace compax
