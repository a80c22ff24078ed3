// Contact between fragments of one broken particle (contact/ParticleContact.cc, findMaster):
//
// (a) memory: a point that was ignored inside another fragment at the committed state (past that
//     fragment's halo barrier without having pressed through it) stays ignored while it is inside,
//     so rising from just past the barrier to just above it does not make it a contact at the
//     barrier (the unbounded force that diverged case 2 at f_t = 20 MPa);
// (b) entry: between fragments a point arriving more than half a halo deep on a face it was not
//     on at the committed state is ignored, between two particles it is a contact (the rule there
//     starts at the barrier itself);
// (c) control: a point that approached through the halo (a contact at the committed state) is a
//     contact at any depth up to the barrier, fragments or not;
// (d) release: a point already more than half a halo deep behind a face released since the
//     committed state (a crack face whose link just failed) is ignored, for any pair, and the
//     memory (a) keeps it ignored while inside;
// (e) new contacts: between fragments, a contact deeper than a tenth of the halo needs the point
//     to have been in contact with the same body at the committed state;
// (f) renumbering: the memories hold committed body numbers, so a point ignored inside a body
//     stays ignored when a release renumbers that body (a piece split off);
// (g) released overlap: a point of (or on) a face released since the committed state that starts
//     inside its master within half a halo feels only the overlap beyond its start, which shrinks
//     with it as it rises and ends when it is out;
// (h) unpressed: between two particles, a new contact deeper than it moved relative to the face
//     (plus a tenth of the halo) did not press in, and feels only the overlap beyond its start:
//     here the face's end comes over a point in a blind spot (the mouth of an open link).
//
// (i) rigid bodies: a point of a face that joins the surface (a released crack face) already inside
//     a rigid body's halo feels only the penetration beyond its start, which shrinks with it as it
//     rises and ends when it is out (contact/RigidContact.hh faceJoined).
//
// The geometry is exact, so the checks are exact: which points are active, and whether any force
// is applied.
#include "PetscTestMain.hh"
#include "contact/ParticleContact.hh"
#include "contact/RigidContact.hh"

#include <algorithm>
#include <cmath>
#include <vector>

using namespace compax;

namespace {

constexpr double kHalo = 0.01;  // mm
// Each surface is slave once: the slave face's Gauss point on the long face, and the long face's
// Gauss point (0, 0) on the short face, whose gap is the same y. A contact is two active points.
constexpr int kPasses = 2;

// Master face from (1, 0) to (-1, 0): its body lies below y = 0 (body on the left of the face), its
// outward normal is +y. Slave face from (-0.1, y) to (0.1, y): body above, outward normal -y, one
// Gauss point at its middle (0, y), so the gap of the slave point is y.
struct TwoFaces {
  SurfaceMesh surf;
  ParticleContact<2> contact;
  explicit TwoFaces(bool sameParticle)
  {
    surf.nfn = 2;
    surf.nqp = 1;
    surf.faceNodes = {0, 1, 2, 3};
    surf.faceParticle = {0, sameParticle ? 0 : 1};
    surf.faceBody = {0, 1};  // two bodies: fragments of particle 0, or two particles
    surf.N = {0.5, 0.5};
    surf.dN = {-0.5, 0.5};
    surf.dS = {2.0 * 1.0, 2.0 * 0.1};
    surf.h = {2.0, 0.2};
    surf.facePrev = {-1, -1};
    surf.faceNext = {-1, -1};
    ParticleContact<2>::Settings s;
    s.law = ContactLawType::Halo;
    s.penalty = 1e-3;
    s.halo = kHalo;
    s.selfParticle = {1, 1};  // fragments of a brittle particle may touch
    contact.setup(&surf, s, {1e5, 1e5}, {0, 0}, {0.0}, 1);
  }
  // The master face was inside its particle at the committed state and is released now (its link
  // just failed).
  void ReleaseMaster()
  {
    surf.active = {0, 1};
    contact.commit();
    surf.active[0] = 1;
  }
  // Node coordinates with the slave face at height y.
  static std::vector<double> At(double y) { return {1.0, 0.0, -1.0, 0.0, -0.1, y, 0.1, y}; }
  // Evaluates at slave height y against the committed height yn; returns the result and the
  // largest residual entry.
  ParticleContact<2>::Result Evaluate(double y, double yn, double &rmax)
  {
    const std::vector<double> x = At(y), xn = At(yn);
    std::vector<double> R(x.size(), 0.0);
    ParticleContact<2>::Result res;
    EXPECT_EQ(contact.evaluate(x.data(), xn.data(), R.data(), nullptr, res), 0);
    rmax = 0.0;
    for (double r : R) rmax = std::max(rmax, std::abs(r));
    return res;
  }
};

// Requirement (a): an ignored point just past the barrier that rises to just above it stays
// ignored between fragments.
TEST(FragmentContact, IgnoredPointStaysIgnoredWhileInside)
{
  TwoFaces t(true);
  double rmax;
  // At 1.2 halos deep since the committed state: past the barrier without pressing through it.
  ParticleContact<2>::Result r = t.Evaluate(-1.2 * kHalo, -1.2 * kHalo, rmax);
  EXPECT_TRUE(r.admissible);
  EXPECT_EQ(r.active, 0);
  t.contact.commit();
  // Up to 0.999 halos: without the memory this is a contact at the barrier (ratio 0.999).
  r = t.Evaluate(-0.999 * kHalo, -1.2 * kHalo, rmax);
  EXPECT_TRUE(r.admissible);
  EXPECT_EQ(r.active, 0);
  EXPECT_EQ(r.maxPenetrationRatio, 0.0);
  EXPECT_EQ(rmax, 0.0);
  t.contact.commit();
  // Still inside, and committed inside: still ignored.
  r = t.Evaluate(-0.5 * kHalo, -0.999 * kHalo, rmax);
  EXPECT_EQ(r.active, 0);
  t.contact.commit();
  // Out of the body the memory ends; coming back through the halo, the point is a contact.
  r = t.Evaluate(0.5 * kHalo, -0.5 * kHalo, rmax);
  EXPECT_EQ(r.active, 0);
  t.contact.commit();
  r = t.Evaluate(-0.05 * kHalo, 0.5 * kHalo, rmax);
  EXPECT_EQ(r.active, kPasses);
  t.contact.commit();
  r = t.Evaluate(-0.3 * kHalo, -0.05 * kHalo, rmax);
  EXPECT_EQ(r.active, kPasses);
  EXPECT_NEAR(r.maxPenetrationRatio, 0.3, 1e-12);
  EXPECT_GT(rmax, 0.0);
}

// Requirement (b): arriving 0.6 halos deep from off the face: ignored between fragments, a
// contact between particles.
TEST(FragmentContact, DeepArrivalIgnoredBetweenFragmentsOnly)
{
  for (bool same : {true, false}) {
    TwoFaces t(same);
    // Committed state: the slave point 2.5 to the side, off the master face (no valid projection).
    const std::vector<double> x = TwoFaces::At(-0.6 * kHalo);
    std::vector<double> xn = x;
    for (int n : {2, 3}) xn[2 * n] += 2.5;
    ParticleContact<2>::Result r;
    ASSERT_EQ(t.contact.evaluate(x.data(), xn.data(), nullptr, nullptr, r), 0);
    EXPECT_EQ(r.active, same ? 0 : kPasses) << (same ? "fragments" : "particles");
  }
}

// Requirement (c): a point that approached through the halo (a contact from its first tenth on) is a
// contact up to the barrier.
TEST(FragmentContact, ApproachThroughTheHaloIsAContact)
{
  for (bool same : {true, false}) {
    TwoFaces t(same);
    double rmax;
    ParticleContact<2>::Result r = t.Evaluate(-0.05 * kHalo, 0.1 * kHalo, rmax);
    EXPECT_EQ(r.active, kPasses);
    t.contact.commit();
    r = t.Evaluate(-0.4 * kHalo, -0.05 * kHalo, rmax);
    EXPECT_EQ(r.active, kPasses);
    t.contact.commit();
    r = t.Evaluate(-0.9 * kHalo, -0.4 * kHalo, rmax);
    EXPECT_TRUE(r.admissible);
    EXPECT_EQ(r.active, kPasses);
    EXPECT_NEAR(r.maxPenetrationRatio, 0.9, 1e-12);
    EXPECT_GT(rmax, 0.0);
  }
}

// Requirement (d): behind a face released since the committed state (its link just failed), a
// point 0.7 halos deep is ignored, for fragments and for particles alike, and stays ignored while
// inside; the same point behind a face that was already active is a contact.
TEST(FragmentContact, PointBehindAReleasedFaceIsIgnored)
{
  for (bool same : {true, false}) {
    TwoFaces t(same);
    double rmax;
    t.ReleaseMaster();
    ParticleContact<2>::Result r = t.Evaluate(-0.7 * kHalo, -0.7 * kHalo, rmax);
    EXPECT_TRUE(r.admissible);
    EXPECT_EQ(r.active, 0) << (same ? "fragments" : "particles");
    EXPECT_EQ(rmax, 0.0);
    t.contact.commit();
    // Active at the committed state now, but the point was ignored inside: it stays ignored.
    r = t.Evaluate(-0.6 * kHalo, -0.7 * kHalo, rmax);
    EXPECT_EQ(r.active, 0) << (same ? "fragments" : "particles");
    t.contact.commit();
    // Out, and back through the halo: a contact.
    r = t.Evaluate(0.2 * kHalo, -0.6 * kHalo, rmax);
    t.contact.commit();
    r = t.Evaluate(-0.05 * kHalo, 0.2 * kHalo, rmax);
    t.contact.commit();
    r = t.Evaluate(-0.3 * kHalo, -0.05 * kHalo, rmax);
    EXPECT_EQ(r.active, kPasses) << (same ? "fragments" : "particles");
    // Control: the same depth behind a face active all along, reached through the halo, is a
    // contact.
    TwoFaces c(same);
    c.Evaluate(-0.05 * kHalo, -0.05 * kHalo, rmax);
    c.contact.commit();
    c.Evaluate(-0.4 * kHalo, -0.05 * kHalo, rmax);
    c.contact.commit();
    r = c.Evaluate(-0.7 * kHalo, -0.4 * kHalo, rmax);
    EXPECT_EQ(r.active, kPasses) << (same ? "fragments" : "particles");
    EXPECT_NEAR(r.maxPenetrationRatio, 0.7, 1e-12);
  }
}

// Requirement (e): between fragments, a point deeper than a tenth of the halo on a face whose
// projection was valid and within the halo at the committed state, but that was not in contact
// with that body then (its nearest master was another face, in front of it), is ignored (0.97 and
// 0.15 halos); a new contact within the first tenth (0.05 halos) is a contact. Between particles
// all three are contacts.
TEST(FragmentContact, NewContactBetweenFragmentsStartsAtTheHaloEdge)
{
  for (bool same : {true, false})
    for (double depth : {0.97, 0.15, 0.05}) {
      TwoFaces t(same);
      double rmax;
      const ParticleContact<2>::Result r = t.Evaluate(-depth * kHalo, -depth * kHalo, rmax);
      EXPECT_TRUE(r.admissible);
      EXPECT_EQ(r.active, same && depth > 0.1 ? 0 : kPasses) << (same ? "fragments" : "particles") << " at " << depth;
    }
}

// Requirement (f): an ignored point stays ignored when its master's body is renumbered at a commit
// (CohesiveZone::updateBodies numbers a piece by its first cell, so the piece that splits off gets a
// new number). Here a point 0.7 halos behind a just released face of another particle (ignored by
// rule (d)) stays ignored at 0.6 after the master's body became body 5; without the committed
// numbers it is a contact 0.6 halos deep from no motion. Measured before the fix on the Brazilian
// disc in dynamic steps: at the split the contact energy rose from 9e-5 to 0.015 N mm/mm in one step.
TEST(FragmentContact, IgnoredPointStaysIgnoredWhenItsBodyIsRenumbered)
{
  TwoFaces t(false);
  double rmax;
  t.ReleaseMaster();
  ParticleContact<2>::Result r = t.Evaluate(-0.7 * kHalo, -0.7 * kHalo, rmax);
  EXPECT_EQ(r.active, 0);
  t.contact.commit();
  t.surf.faceBody = {5, 1};  // the master's piece split off and is body 5 now
  r = t.Evaluate(-0.6 * kHalo, -0.7 * kHalo, rmax);
  EXPECT_TRUE(r.admissible);
  EXPECT_EQ(r.active, 0);
  EXPECT_EQ(rmax, 0.0);
  t.contact.commit();
  // And on, with the new number committed.
  r = t.Evaluate(-0.5 * kHalo, -0.6 * kHalo, rmax);
  EXPECT_EQ(r.active, 0);
}

// Requirement (g): a point 0.3 halos behind a face released since the committed state (shallower
// than the 0.5 at which it is ignored) carries no force where it starts, 0.1 halos of penetration
// when pressed 0.1 further, none when it rises back to 0.25, then 0.05 at 0.3 (its offset followed
// it down to 0.25), and none once out; back in through the halo it is an ordinary contact. Between
// two particles (a crack face of one released inside the other's surface): between fragments of one
// particle rule (e) ignores a new contact deeper than a tenth of the halo before this one applies.
TEST(FragmentContact, ReleasedOverlapIsNotFelt)
{
  {
    TwoFaces t(false);
    double rmax;
    t.ReleaseMaster();
    ParticleContact<2>::Result r = t.Evaluate(-0.3 * kHalo, -0.3 * kHalo, rmax);
    EXPECT_TRUE(r.admissible);
    EXPECT_EQ(r.active, 0);
    EXPECT_EQ(rmax, 0.0);
    r = t.Evaluate(-0.4 * kHalo, -0.3 * kHalo, rmax);
    EXPECT_EQ(r.active, kPasses);
    EXPECT_NEAR(r.maxPenetrationRatio, 0.1, 1e-12);
    EXPECT_GT(rmax, 0.0);
    t.contact.commit();
    r = t.Evaluate(-0.25 * kHalo, -0.4 * kHalo, rmax);
    EXPECT_EQ(r.active, 0);
    t.contact.commit();
    r = t.Evaluate(-0.3 * kHalo, -0.25 * kHalo, rmax);
    EXPECT_NEAR(r.maxPenetrationRatio, 0.05, 1e-12);
    t.contact.commit();
    r = t.Evaluate(0.1 * kHalo, -0.3 * kHalo, rmax);
    EXPECT_EQ(r.active, 0);
    t.contact.commit();
    r = t.Evaluate(-0.05 * kHalo, 0.1 * kHalo, rmax);
    EXPECT_EQ(r.active, kPasses);
    EXPECT_NEAR(r.maxPenetrationRatio, 0.05, 1e-12);
  }
}

// Requirement (h): between two particles, a point 0.3 halos below the master's line and just
// beyond its end at the committed state (no projection: off the face, not in contact) that is
// under the face's end after 1e-3 mm of relative motion carries no force where it starts (0.3
// halos of depth against 0.1 + 0.1 of motion), 0.1 halos of penetration when pressed 0.1
// further; a point that moves in from 3.5e-3 mm off the end (more than its depth) is a contact
// 0.3 halos deep. Without the rule, the first is a contact 0.3 halos deep from a motion of a third
// of that (measured on case 2 at f_t = 0.2 MPa: 0.44 halos after 1e-7 mm, the energy guard's stop).
TEST(FragmentContact, UnpressedNewContactFeelsOnlyItsFurtherOverlap)
{
  // The slave face's Gauss point at (x, y): its nodes 0.1 to either side.
  auto at = [](double x, double y) { return std::vector<double>{1.0, 0.0, -1.0, 0.0, x - 0.1, y, x + 0.1, y}; };
  for (double from : {-1.0005, -1.0035}) {
    TwoFaces t(false);
    std::vector<double> x = at(from, -0.3 * kHalo), xn = x, R(x.size(), 0.0);
    ParticleContact<2>::Result r;
    ASSERT_EQ(t.contact.evaluate(x.data(), xn.data(), R.data(), nullptr, r), 0);
    EXPECT_EQ(r.active, 0);  // off the master's end (x = -1)
    t.contact.commit();
    x = at(-0.9995, -0.3 * kHalo);
    ASSERT_EQ(t.contact.evaluate(x.data(), xn.data(), R.data(), nullptr, r), 0);
    double rmax = 0.0;
    for (double v : R) rmax = std::max(rmax, std::abs(v));
    if (from > -1.001) {
      EXPECT_EQ(r.active, 0);
      EXPECT_EQ(rmax, 0.0);
      t.contact.commit();
      xn = x;
      x = at(-0.9995, -0.4 * kHalo);
      ASSERT_EQ(t.contact.evaluate(x.data(), xn.data(), R.data(), nullptr, r), 0);
      EXPECT_EQ(r.active, 1);
      EXPECT_NEAR(r.maxPenetrationRatio, 0.1, 1e-9);
    } else {
      EXPECT_EQ(r.active, 1);
      EXPECT_NEAR(r.maxPenetrationRatio, 0.3, 1e-9);
      EXPECT_GT(rmax, 0.0);
    }
  }
}

// A face from (0.1, y) to (-0.1, y), its body above (outward normal -y), one Gauss point at its
// middle, over a rigid floor along y = 0 (normal +y): the point's gap is y.
struct FaceOverFloor {
  SurfaceMesh surf;
  std::vector<RigidBody<2>> bodies{1};
  RigidContact<2> contact;
  test::ScopedOptions options{"-rigid_floor_segment -1,0,1,0 -rigid_floor_normal 0,1"};
  FaceOverFloor()
  {
    surf.nfn = 2;
    surf.nqp = 1;
    surf.faceNodes = {0, 1};
    surf.faceParticle = {0};
    surf.faceBody = {0};
    surf.N = {0.5, 0.5};
    surf.dN = {-0.5, 0.5};
    surf.dS = {0.2};
    surf.h = {0.2};
    surf.facePrev = {-1};
    surf.faceNext = {-1};
    surf.active = {1};
    EXPECT_EQ(bodies[0].setFromOptions(PETSC_COMM_SELF, "floor"), 0);
    ContactLaw law;
    law.k = 1e2, law.t = kHalo;
    contact.setup(&surf, &bodies, {law});
  }
  static std::vector<double> At(double y) { return {0.1, y, -0.1, y}; }
  // The floor's push on the face (+y: the residual holds minus it) at height y, and the contact
  // energy.
  double Force(double y, double &energy)
  {
    const std::vector<double> x = At(y);
    std::vector<double> R(x.size(), 0.0);
    RigidContact<2>::Result res;
    EXPECT_EQ(contact.evaluate(x.data(), 0.0, R.data(), nullptr, res), 0);
    EXPECT_TRUE(res.admissible);
    energy = res.energy;
    return -(R[1] + R[3]);
  }
  void Commit(double y)
  {
    const std::vector<double> x = At(y);
    EXPECT_EQ(contact.commit(x.data(), 0.0), 0);
  }
};

// Requirement (i): a face that joins 0.8 halos deep in a rigid floor feels nothing there; pressed
// 0.1 halos further it feels the law's force at 0.1 halos; risen to 0.5 halos and committed, its
// offset is 0.5 halos; out of the floor the offset is gone, so coming back 0.3 halos deep it feels
// the full 0.3. Without the rule it would feel 0.8 halos at once, k 0.8/0.2 = 4 k of pressure.
TEST(FragmentContact, FaceJoiningInsideARigidHaloFeelsOnlyItsFurtherPenetration)
{
  FaceOverFloor c;
  double e;
  const double dS = 0.2;
  auto law = [&](double pen) { return 1e2 * pen / (kHalo - pen) * dS; };  // the halo law's force
  c.surf.active[0] = 0;
  c.Commit(-0.8 * kHalo);
  c.surf.active[0] = 1;
  c.contact.faceJoined(FaceOverFloor::At(-0.8 * kHalo).data(), 0.0, 0, true);
  EXPECT_EQ(c.Force(-0.8 * kHalo, e), 0.0);
  EXPECT_EQ(e, 0.0);
  EXPECT_NEAR(c.Force(-0.9 * kHalo, e), law(0.1 * kHalo), 1e-12 * law(0.1 * kHalo));
  c.Commit(-0.5 * kHalo);
  EXPECT_EQ(c.Force(-0.5 * kHalo, e), 0.0);
  EXPECT_NEAR(c.Force(-0.7 * kHalo, e), law(0.2 * kHalo), 1e-12 * law(0.2 * kHalo));
  c.Commit(0.2 * kHalo);
  EXPECT_NEAR(c.Force(-0.3 * kHalo, e), law(0.3 * kHalo), 1e-12 * law(0.3 * kHalo));
  // A face withdrawn from the surface takes its offsets with it.
  c.contact.faceJoined(FaceOverFloor::At(-0.3 * kHalo).data(), 0.0, 0, false);
  c.contact.faceJoined(FaceOverFloor::At(-0.3 * kHalo).data(), 0.0, 0, true);
  EXPECT_EQ(c.Force(-0.3 * kHalo, e), 0.0);
}

}  // namespace
