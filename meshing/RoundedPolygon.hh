// A rounded regular polygon: the regular n-gon of circumradius R - r swept by a disc of radius r
// (a "spheropolygon", the rounded polygons of DEM codes), so its farthest points, at the corners,
// are at distance R. One corner lies on +x. Its exact area, support function and distance.
#pragma once

#include <array>
#include <vector>

namespace compax {

struct RoundedPolygon {
  int sides = 6;
  double radius = 1.0;  // R: centre to the farthest point (a corner's apex)
  double corner = 0.1;  // r: corner radius, 0 < r < R

  double innerRadius() const { return radius - corner; }
  // Vertex k of the inner polygon (the centre of corner arc k), at angle 2πk/n.
  std::array<double, 2> vertex(int k) const;
  // A_poly(R') + perimeter(R') r + π r²: the Steiner formula of a convex body swept by a disc.
  double area() const;
  // The distance from the centre to the supporting line of outward unit normal n:
  // max_k v_k·n + r.
  double reach(const double *n) const;
  // Signed distance of x from the outline (negative inside): the distance from the inner convex
  // polygon, minus r.
  double signedDistance(const double *x) const;
  // The outline sampled at k points per corner arc and k per side, counter-clockwise from
  // the start of corner 0's arc.
  std::vector<std::array<double, 2>> sample(int k) const;
};

}  // namespace compax
