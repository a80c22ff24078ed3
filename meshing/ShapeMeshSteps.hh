// The steps that the 2D meshers of round shapes share (DiscMesher, EllipseMesher): the size field
// graded from the boundary, the nodes of mirror lines put exactly on them, straight P2 edges, the
// quarter mesh mirrored into the whole, and the whole numbered with its boundary as one loop.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "meshing/RawMesh.hh"
#include "meshing/TemplateMesh.hh"

namespace compax {

// Why a 2D shape's sizes are refused after its surface size passed: h_interior below h_surface, a
// non-finite grading distance (gradingDefault says what <= 0 selects), an order other than 1 or 2;
// empty if none.
std::string InvalidSizes(double hs, double hi, double grading, int order, const char *gradingDefault);

// gmsh's background size: hs at the curves (of total length curveLength), growing linearly to hi
// over the grading distance. The Distance field samples the curves every hs / 4, which keeps the
// size error near them at a few percent. Call inside a GmshSession, after synchronising.
void SetBoundarySizeField(const std::vector<int> &curves, double curveLength, double hs, double hi, double grading);

// Puts the nodes flagged onXAxis (onYAxis) exactly on y = 0 (x = 0), so that mirrored copies merge
// bitwise; a node more than 1e-12 scale off its line was misclassified (false, error says so).
bool SnapToAxes(RawMesh &raw, const std::vector<char> &flags, char onXAxis, char onYAxis, double scale,
                std::string &error);

// P2: every edge node not flagged onCurve goes to its edge's exact midpoint; nodes on the curved
// boundary keep gmsh's place on the curve.
void StraightenEdges(RawMesh &raw, const std::vector<char> &flags, char onCurve);

// Reverses a triangle's orientation (swaps corners 1 and 2 and the edge nodes to match).
void FlipTriangle(std::int32_t *n, int nodesPerCell);

// The whole shape from the mesh of its quarter x >= 0, y >= 0, by reflections about x = 0 and
// y = 0. A node on a mirror line (a coordinate exactly 0) is its own image, so it is created once
// and shared by the copies on both sides; zeros are never negated, so no -0.0 appears.
// cut (bit 0: x = 0, bit 1: y = 0): the lines a symmetry plane of the scene cuts the shape along,
// about which it is not mirrored (the part on their positive side is kept).
RawMesh MirrorQuarter(const RawMesh &q, int cut = 0);

// Removes the boundary faces lying in a cut plane (every node's coordinate k exactly 0 for a bit k
// of cut): they are a symmetry plane's, not the particle's surface, and take no contact. The
// remaining faces keep their order (in 2D an open chain from one cut line to the other).
void DropFacesOnCuts(TemplateMesh &mesh, int cut);

// Numbers raw (AssembleTriangles) and lists its boundary as one counter-clockwise loop of faces
// starting at the node of smallest polar angle in [0, 2π) (on the +x axis for the shapes above).
bool AssembleLoop(int order, RawMesh raw, double lengthScale, TemplateMesh &out, std::string &error);

}  // namespace compax
