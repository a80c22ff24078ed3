#include "solver/scene/Scene.hh"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>
#include <utility>

#include "solver/scene/MixturePlacement.hh"
#include "utils/Options.hh"

namespace compax {

namespace {
// A number for a message: PETSc's %g prints integral values with a trailing '.' ("-1.").
std::string Num(double v) { return FormatReals({v}); }
}  // namespace

PetscErrorCode DefinedMaterials(std::vector<std::string> &names)
{
  char *all = nullptr;
  PetscFunctionBeginUser;
  PetscCall(PetscOptionsGetAll(nullptr, &all));
  std::istringstream in(all ? all : "");
  std::string tok;
  names.clear();
  const std::string pre = "-mat_", suf = "_model";
  while (in >> tok) {
    if (tok.size() > pre.size() + suf.size() && tok.compare(0, pre.size(), pre) == 0 &&
        tok.compare(tok.size() - suf.size(), suf.size(), suf) == 0)
      names.push_back(tok.substr(pre.size(), tok.size() - pre.size() - suf.size()));
  }
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  PetscCall(PetscFree(all));
  PetscFunctionReturn(0);
}

PetscErrorCode Scene::readParticles(MPI_Comm comm)
{
  const char *layouts[] = {"list", "rect", "hex"};
  PetscInt layout = 0, nx = 0, ny = 0, nz = 1;
  PetscReal radius = 0.0, gap = 0.0;
  std::vector<double> centers, radii, origin, velocity;
  PetscBool hasNz = PETSC_FALSE;
  std::vector<std::string> mats, pattern;
  PetscBool hasMats = PETSC_FALSE, hasPattern = PETSC_FALSE, hasCenters = PETSC_FALSE;
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, "particles_", "Particle placement", "scene");
  PetscCall(PetscOptionsEList("-layout", "How particles are placed", nullptr, layouts, 3,
                              layouts[layout], &layout, nullptr));
  PetscCall(OptionsRealArray(PetscOptionsObject, "-centers",
                             "layout list: particle centres x0,y0,x1,y1,... (x0,y0,z0,... in 3D) (mm)", nullptr, centers,
                             &hasCenters));
  PetscCall(OptionsRealArray(PetscOptionsObject, "-radii",
                             "layout list: radius of each particle, or one for all (mm)", nullptr,
                             radii, nullptr));
  PetscCall(PetscOptionsInt("-nx", "layout rect/hex: particles per row", nullptr, nx, &nx, nullptr));
  PetscCall(PetscOptionsInt("-ny", "layout rect/hex: number of rows", nullptr, ny, &ny, nullptr));
  PetscCall(PetscOptionsInt("-nz", "layout rect in 3D: number of layers (a simple-cubic lattice)", nullptr, nz, &nz,
                            &hasNz));
  PetscCall(PetscOptionsReal("-radius", "layout rect/hex: particle radius (mm)", nullptr, radius,
                             &radius, nullptr));
  PetscCall(PetscOptionsReal("-gap", "layout rect/hex: surface gap between neighbours (mm)", nullptr,
                             gap, &gap, nullptr));
  PetscCall(OptionsRealArray(PetscOptionsObject, "-origin",
                             "layout rect/hex: lower-left corner of the lattice's bounding box (mm; 0 by default)",
                             nullptr, origin, nullptr));
  PetscCall(OptionsStringList(PetscOptionsObject, "-material",
                              "Material of each particle, or one material for all", nullptr, mats,
                              &hasMats));
  PetscCall(OptionsRealArray(PetscOptionsObject, "-velocity",
                             "Initial velocity vx,vy of each particle, or one for all (mm/s; used by "
                             "explicit runs)", nullptr, velocity, nullptr));
  PetscCall(OptionsStringList(PetscOptionsObject, "-material_pattern",
                              "Materials assigned cyclically in particle order", nullptr, pattern,
                              &hasPattern));
  PetscOptionsEnd();

  particles.clear();
  PetscCheck(dim == 2 || layout != 2, comm, PETSC_ERR_USER_INPUT,
             "-particles_layout hex places discs in 2D: use -particles_layout rect (simple cubic) or list with "
             "-dimension 3");
  PetscCheck(dim == 3 || !hasNz, comm, PETSC_ERR_USER_INPUT,
             "-particles_nz stacks layers of spheres: it needs -dimension 3");
  if (origin.empty()) origin.assign(dim, 0.0);
  if (layout == 0) {
    PetscCheck(centers.size() % dim == 0, comm, PETSC_ERR_USER_INPUT,
               "-particles_centers has %d numbers, not a multiple of %d", (int)centers.size(), dim);
    const size_t n = centers.size() / dim;
    PetscCheck(radii.size() == 1 || radii.size() == n || n == 0, comm, PETSC_ERR_USER_INPUT,
               "-particles_radii has %d values for %d particles (give one, or one per particle)",
               (int)radii.size(), (int)n);
    PetscCheck(n == 0 || !radii.empty(), comm, PETSC_ERR_USER_INPUT,
               "-particles_radii is required with -particles_layout list");
    for (size_t i = 0; i < n; ++i) {
      ParticleDesc p;
      for (int d = 0; d < dim; ++d) p.center[d] = centers[dim * i + d];
      p.radius = radii.size() == 1 ? radii[0] : radii[i];
      particles.push_back(p);
    }
  } else {
    PetscCheck(nx >= 0 && ny >= 0, comm, PETSC_ERR_USER_INPUT,
               "-particles_nx and -particles_ny must be non-negative");
    PetscCheck(nz >= 1, comm, PETSC_ERR_USER_INPUT, "-particles_nz = %d must be at least 1", (int)nz);
    PetscCheck(origin.size() == (size_t)dim, comm, PETSC_ERR_USER_INPUT,
               "-particles_origin needs %d numbers", dim);
    PetscCheck(gap >= 0.0 && std::isfinite(gap), comm, PETSC_ERR_USER_INPUT,
               "-particles_gap = %s must be non-negative and finite", Num(gap).c_str());
    PetscCheck(nx * ny == 0 || (radius > 0.0 && std::isfinite(radius)), comm, PETSC_ERR_USER_INPUT,
               "-particles_radius = %s must be positive and finite (required by -particles_layout %s)",
               Num(radius).c_str(), layouts[layout]);
    const double pitch = 2 * radius + gap;
    for (PetscInt k = 0; k < nz; ++k)
      for (PetscInt j = 0; j < ny; ++j)
        for (PetscInt i = 0; i < nx; ++i) {
          ParticleDesc p;
          p.radius = radius;
          if (layout == 1) {
            // Square packing; in 3D its layers stacked straight above each other (simple cubic,
            // packing density π/6 = 0.524, the paper's "about 52%").
            p.center[0] = origin[0] + radius + i * pitch;
            p.center[1] = origin[1] + radius + j * pitch;
            if (dim == 3) p.center[2] = origin[2] + radius + k * pitch;
          } else {
            // Hexagonal: odd rows shifted by half a pitch, rows √3/2 pitch apart.
            p.center[0] = origin[0] + radius + i * pitch + (j % 2 ? 0.5 * pitch : 0.0);
            p.center[1] = origin[1] + radius + j * pitch * std::sqrt(3.0) / 2;
          }
          particles.push_back(p);
        }
  }
  const size_t n = particles.size();
  PetscCheck(velocity.empty() || velocity.size() == (size_t)dim || velocity.size() == dim * n, comm,
             PETSC_ERR_USER_INPUT,
             "-particles_velocity has %d numbers for %d particles (give %d, or %d per particle)",
             (int)velocity.size(), (int)n, dim, dim);
  for (size_t i = 0; i < n && !velocity.empty(); ++i)
    for (int d = 0; d < dim; ++d) {
      const double v = velocity.size() == (size_t)dim ? velocity[d] : velocity[dim * i + d];
      PetscCheck(std::isfinite(v), comm, PETSC_ERR_USER_INPUT, "-particles_velocity: %s is not finite",
                 Num(v).c_str());
      particles[i].velocity[d] = v;
    }
  PetscCheck(!(hasMats && hasPattern), comm, PETSC_ERR_USER_INPUT,
             "give either -particles_material or -particles_material_pattern, not both");
  if (hasPattern) {
    PetscCheck(!pattern.empty(), comm, PETSC_ERR_USER_INPUT, "-particles_material_pattern is empty");
    for (size_t i = 0; i < n; ++i) particles[i].material = pattern[i % pattern.size()];
  } else if (n > 0) {
    PetscCheck(hasMats && !mats.empty(), comm, PETSC_ERR_USER_INPUT,
               "-particles_material is required (one material, or one per particle)");
    PetscCheck(mats.size() == 1 || mats.size() == n, comm, PETSC_ERR_USER_INPUT,
               "-particles_material has %d names for %d particles (give one, or one per particle)",
               (int)mats.size(), (int)n);
    for (size_t i = 0; i < n; ++i) particles[i].material = mats.size() == 1 ? mats[0] : mats[i];
  }
  PetscCall(ApplyMixture(comm, particles));
  PetscFunctionReturn(0);
}

PetscErrorCode Scene::checkParticles(MPI_Comm comm) const
{
  PetscFunctionBeginUser;
  PetscCheck(!particles.empty(), comm, PETSC_ERR_USER_INPUT,
             "the scene has no particles (set -particles_layout with -particles_centers, or "
             "-particles_nx/-particles_ny)");
  for (size_t i = 0; i < particles.size(); ++i) {
    PetscCheck(particles[i].radius > 0.0 && std::isfinite(particles[i].radius), comm,
               PETSC_ERR_USER_INPUT, "particle %d: radius %s must be positive and finite", (int)i,
               Num(particles[i].radius).c_str());
    PetscCheck(std::find(materials.begin(), materials.end(), particles[i].material) != materials.end(),
               comm, PETSC_ERR_USER_INPUT,
               "particle %d: material '%s' is not defined (no -mat_%s_model; defined: %s)", (int)i,
               particles[i].material.c_str(), particles[i].material.c_str(),
               Join(materials, ", ").c_str());
  }
  // Touching is allowed, overlapping is not: a relative tolerance absorbs the round-off of the
  // lattice placement.
  for (size_t i = 0; i < particles.size(); ++i)
    for (size_t j = i + 1; j < particles.size(); ++j) {
      double d2 = 0.0;
      for (int d = 0; d < dim; ++d) {
        const double dx = particles[i].center[d] - particles[j].center[d];
        d2 += dx * dx;
      }
      const double rsum = particles[i].radius + particles[j].radius;
      PetscCheck(std::sqrt(d2) >= rsum * (1.0 - 1e-9), comm, PETSC_ERR_USER_INPUT,
                 "particles %d and %d overlap (centre distance %s < sum of radii %s)", (int)i, (int)j,
                 Num(std::sqrt(d2)).c_str(), Num(rsum).c_str());
    }
  PetscFunctionReturn(0);
}

PetscErrorCode Scene::setFromOptions(MPI_Comm comm)
{
  const char *laws[] = {"halo", "linear"};
  const char *kins[] = {"small", "finite"};
  PetscInt law = contact.law == ContactLawType::Halo ? 0 : 1;
  PetscInt kin = load.kinematics == Kinematics::Small ? 0 : 1;
  PetscInt order = mesh.order;
  PetscBool sym = mesh.symmetric ? PETSC_TRUE : PETSC_FALSE;
  PetscBool diag = mesh.diagonal_symmetry ? PETSC_TRUE : PETSC_FALSE;
  PetscBool elsFlag = PETSC_FALSE, selfFlag = contact.self ? PETSC_TRUE : PETSC_FALSE;
  PetscReal muAll = 0.0;
  char dir[PETSC_MAX_PATH_LEN];
  PetscInt dimension = dim;
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, "", "Scene", "scene");
  PetscCall(PetscOptionsInt("-dimension", "Space dimension: 2 (discs, plane strain) or 3 (spheres)", nullptr,
                            dimension, &dimension, nullptr));
  PetscOptionsEnd();
  PetscCheck(dimension == 2 || dimension == 3, comm, PETSC_ERR_USER_INPUT, "-dimension = %d must be 2 or 3",
             (int)dimension);
  dim = (int)dimension;
  PetscCall(DefinedMaterials(materials));
  PetscCall(readParticles(comm));
  double rmin = 0.0;
  for (const auto &p : particles) rmin = rmin == 0.0 ? p.radius : std::min(rmin, p.radius);

  PetscOptionsBegin(comm, "mesh_", "Particle meshes", "meshing");
  PetscCall(PetscOptionsReal("-h_surface", "Element size on particle surfaces (mm; 0: R/25)", nullptr,
                             mesh.h_surface, &mesh.h_surface, nullptr));
  PetscCall(PetscOptionsReal("-h_interior", "Element size inside particles (mm; 0: R/4)", nullptr,
                             mesh.h_interior, &mesh.h_interior, nullptr));
  PetscCall(PetscOptionsReal("-grading_distance",
                             "Depth over which the size grows from surface to interior (mm; 0: R/2)",
                             nullptr, mesh.grading_distance, &mesh.grading_distance, nullptr));
  PetscCall(PetscOptionsInt("-order", "Element order: 1 (linear) or 2 (quadratic)", nullptr, order,
                            &order, nullptr));
  PetscCall(PetscOptionsBool("-symmetric", "Mirror-symmetric particle meshes (quarter mirrored)",
                             nullptr, sym, &sym, nullptr));
  PetscCall(PetscOptionsBool("-diagonal_symmetry",
                             "Also mirror each disc mesh about the diagonal x = y (8-fold symmetric "
                             "meshes, for square packings under equal x and y loading)",
                             nullptr, diag, &diag, nullptr));
  PetscCall(PetscOptionsReal("-h_pole",
                             "3D: element size at the spheres' poles (0,0,+-R), where contacts along z "
                             "form (mm; 0: h_surface); the halo is a fraction of it",
                             nullptr, mesh.h_pole, &mesh.h_pole, nullptr));
  PetscCall(PetscOptionsReal("-pole_radius",
                             "3D: distance from a pole within which -mesh_h_pole holds; the size grows "
                             "to h_surface over as much again (mm)",
                             nullptr, mesh.pole_radius, &mesh.pole_radius, nullptr));
  PetscOptionsEnd();
  mesh.order = (int)order;
  mesh.symmetric = sym;
  mesh.diagonal_symmetry = diag;
  if (mesh.h_surface == 0.0) mesh.h_surface = rmin / 25;
  if (mesh.h_interior == 0.0) mesh.h_interior = std::max(rmin / 4, mesh.h_surface);

  PetscOptionsBegin(comm, "contact_", "Contact", "contact");
  PetscCall(PetscOptionsEList("-law", "Normal contact law: halo p = k x/(t-x), or linear p = (k/t) x",
                              nullptr, laws, 2, laws[law], &law, nullptr));
  PetscCall(PetscOptionsReal("-penalty", "Contact modulus k relative to Young's modulus E", nullptr,
                             contact.penalty, &contact.penalty, nullptr));
  PetscCall(PetscOptionsReal("-halo", "Halo thickness t relative to the surface element size",
                             nullptr, contact.halo, &contact.halo, nullptr));
  PetscCall(PetscOptionsInt("-quadrature", "Gauss points per surface face (0: order + 1, exact for the contact mass-like products)", nullptr,
                            contact.quadrature, &contact.quadrature, nullptr));
  PetscCall(PetscOptionsBool("-self", "Faces of one particle may touch each other (fragments)", nullptr,
                             selfFlag, &selfFlag, nullptr));
  const char *weightings[] = {"balanced", "unbiased"};
  PetscInt weighting = contact.unbiased ? 1 : 0;
  PetscCall(PetscOptionsEList("-weighting",
                              "Particle-particle half-passes: balanced (each loads both surfaces, "
                              "action = reaction) or unbiased (each loads its slave, patch-test exact)",
                              nullptr, weightings, 2, weightings[weighting], &weighting, nullptr));
  contact.unbiased = weighting == 1;
  PetscCall(PetscOptionsReal("-tangent_regularization",
                             "Spring on the tangential slip of each particle-particle contact point "
                             "over a load step, relative to k/t (holds frictionless rotations)",
                             nullptr, contact.tangent_regularization, &contact.tangent_regularization,
                             nullptr));
  PetscCall(PetscOptionsReal("-friction", "Coulomb friction coefficient between particles (all pairs)",
                             nullptr, muAll, &muAll, nullptr));
  PetscCall(PetscOptionsReal("-friction_penalty",
                             "Tangential (stick) penalty of Coulomb friction relative to the normal "
                             "penalty stiffness k/t",
                             nullptr, contact.friction_penalty, &contact.friction_penalty, nullptr));
  PetscCall(PetscOptionsReal("-damping",
                             "Normal damping c: traction c*v added while in contact, v the penetration "
                             "rate over the load step (MPa s/mm; 0: off)",
                             nullptr, contact.damping, &contact.damping, nullptr));
  PetscOptionsEnd();
  PetscCheck(contact.tangent_regularization >= 0.0 && std::isfinite(contact.tangent_regularization),
             comm, PETSC_ERR_USER_INPUT,
             "-contact_tangent_regularization = %s must be non-negative and finite",
             Num(contact.tangent_regularization).c_str());
  PetscCheck(contact.friction_penalty > 0.0 && std::isfinite(contact.friction_penalty), comm,
             PETSC_ERR_USER_INPUT, "-contact_friction_penalty = %s must be positive and finite",
             Num(contact.friction_penalty).c_str());
  PetscCheck(contact.damping >= 0.0 && std::isfinite(contact.damping), comm, PETSC_ERR_USER_INPUT,
             "-contact_damping = %s must be non-negative and finite", Num(contact.damping).c_str());
  contact.law = law == 0 ? ContactLawType::Halo : ContactLawType::Linear;
  contact.self = selfFlag;
  PetscCheck(muAll >= 0.0 && std::isfinite(muAll), comm, PETSC_ERR_USER_INPUT,
             "-contact_friction = %g must be non-negative", (double)muAll);
  {
    // Friction per material pair overrides the common value: -contact_friction_<a>_<b>.
    const size_t nm = materials.size();
    contact.particleFriction.assign(nm * nm, muAll);
    PetscOptionsBegin(comm, "contact_friction_", "Friction between particle materials", "contact");
    for (size_t a = 0; a < nm; ++a)
      for (size_t b = a; b < nm; ++b) {
        const std::string opt = "-" + materials[a] + "_" + materials[b];
        PetscReal mu = muAll;
        PetscBool set = PETSC_FALSE;
        PetscCall(PetscOptionsReal(opt.c_str(), "Coulomb friction coefficient between the two materials",
                                   nullptr, mu, &mu, &set));
        PetscCheck(mu >= 0.0 && std::isfinite(mu), comm, PETSC_ERR_USER_INPUT,
                   "-contact_friction%s = %g must be non-negative", opt.c_str(), (double)mu);
        contact.particleFriction[a * nm + b] = contact.particleFriction[b * nm + a] = mu;
      }
    PetscOptionsEnd();
  }

  PetscOptionsBegin(comm, "", "Load stepping and kinematics", "solver");
  PetscCall(PetscOptionsEList("-kinematics", "small strain, or finite strain (total Lagrangian)",
                              nullptr, kins, 2, kins[kin], &kin, nullptr));
  PetscCall(PetscOptionsReal("-load_t_end", "End of load time (0: last rigid-body history time)",
                             nullptr, load.t_end, &load.t_end, nullptr));
  PetscCall(PetscOptionsReal("-load_dt", "First load step (0: t_end/1000)", nullptr, load.dt, &load.dt,
                             nullptr));
  PetscCall(PetscOptionsReal("-load_dt_min", "Smallest load step before giving up (0: 1e-6 t_end)",
                             nullptr, load.dt_min, &load.dt_min, nullptr));
  PetscCall(PetscOptionsReal("-load_dt_max", "Largest load step (0: t_end/10)", nullptr, load.dt_max,
                             &load.dt_max, nullptr));
  PetscCall(PetscOptionsReal("-load_grow", "Step growth factor after an easy step", nullptr, load.grow,
                             &load.grow, nullptr));
  PetscCall(PetscOptionsReal("-load_cutback", "Step reduction factor after a failed step", nullptr,
                             load.cutback, &load.cutback, nullptr));
  PetscCall(PetscOptionsInt("-load_easy_its", "Newton iterations at or below which a step is easy",
                            nullptr, load.easy_its, &load.easy_its, nullptr));
  PetscCall(PetscOptionsInt("-load_max_steps",
                            "Accepted load steps after which the run stops, all output written", nullptr,
                            load.max_steps, &load.max_steps, nullptr));
  PetscCall(PetscOptionsReal("-load_max_wall_time",
                             "Wall time (s) after which the run stops at the end of the step, all output "
                             "written (0: off)", nullptr, load.max_wall_time, &load.max_wall_time, nullptr));
  PetscCall(PetscOptionsReal("-load_entry_factor",
                             "Shorten a step whose predicted penetration ratio exceeds this multiple "
                             "of the last accepted one (0: off)",
                             nullptr, load.entry_factor, &load.entry_factor, nullptr));
  PetscCall(PetscOptionsBool("-solver_energy_linesearch",
                             "Line search on the incremental potential (elastic + dissipated + contact "
                             "energy) instead of the residual norm",
                             nullptr, load.energy_linesearch ? PETSC_TRUE : PETSC_FALSE, &elsFlag, nullptr));
  PetscCall(PetscOptionsReal("-load_entry_floor",
                             "Predicted penetration ratio always allowed by the entry control", nullptr,
                             load.entry_floor, &load.entry_floor, nullptr));
  PetscCall(PetscOptionsReal("-solver_regularization",
                             "Spring to the last accepted state, relative to E/L^2 per unit volume: "
                             "removes the rigid modes of floating particles",
                             nullptr, load.regularization, &load.regularization, nullptr));
  PetscCall(PetscOptionsReal("-solver_stabilization",
                             "Viscous stabilisation eta of quasi-static steps: a dashpot eta*E/L^2*V*t_end "
                             "from each node to its last accepted position; carries Newton through "
                             "instabilities (0: off; its work is D_damping)",
                             nullptr, load.stabilization, &load.stabilization, nullptr));
  PetscCall(OptionsStringList(PetscOptionsObject, "-rigid_bodies", "Names of the rigid bodies",
                              nullptr, rigidBodies, nullptr));
  const std::string defDir = "out/" + name;
  PetscCall(PetscStrncpy(dir, defDir.c_str(), sizeof(dir)));
  PetscCall(PetscOptionsString("-output_dir", "Directory for results", nullptr, defDir.c_str(), dir,
                               sizeof(dir), nullptr));
  PetscCall(PetscOptionsInt("-output_fields_every", "Write fields every N recorded steps (history rows) and at the last",
                            nullptr, output.fields_every, &output.fields_every, nullptr));
  PetscBool pf = output.particle_forces ? PETSC_TRUE : PETSC_FALSE;
  PetscCall(PetscOptionsBool("-output_particle_forces",
                             "history.csv: each rigid body's force and contact width (area in 3D) on each "
                             "particle, columns <body>_p<k>_f<x|y|z> and <body>_p<k>_contact_width|area",
                             nullptr, pf, &pf, nullptr));
  output.particle_forces = pf;
  PetscOptionsEnd();
  load.kinematics = kin == 0 ? Kinematics::Small : Kinematics::Finite;
  output.dir = dir;

  PetscOptionsBegin(comm, "", "Die: compaction quantities", "solver");
  PetscCall(OptionsStringList(PetscOptionsObject, "-die_walls",
                              "Rigid bodies bounding the die (the particle sides of their faces): adds "
                              "relative density and die stresses to history.csv",
                              nullptr, die.walls, nullptr));
  PetscCall(PetscOptionsReal("-stop_relative_density",
                             "End the run after the first step whose relative density reaches this "
                             "(0: off; needs -die_walls)",
                             nullptr, die.stop_relative_density, &die.stop_relative_density, nullptr));
  PetscOptionsEnd();

  PetscOptionsBegin(comm, "fracture_", "Fracture of brittle particles", "solver");
  PetscCall(PetscOptionsReal("-stiffness",
                             "Elastic stiffness of the cohesive links K0 = alpha E/h, as alpha "
                             "(their compliance is about 1/alpha of the elements')",
                             nullptr, fracture.stiffness, &fracture.stiffness, nullptr));
  PetscOptionsEnd();
  PetscCheck(fracture.stiffness > 0.0 && std::isfinite(fracture.stiffness), comm, PETSC_ERR_USER_INPUT,
             "-fracture_stiffness = %s must be positive and finite", Num(fracture.stiffness).c_str());

  PetscCall(checkParticles(comm));
  PetscCheck(mesh.order == 1 || mesh.order == 2, comm, PETSC_ERR_USER_INPUT,
             "-mesh_order = %d must be 1 or 2", mesh.order);
  // The diagonal mirror acts on the quarter mesh that -mesh_symmetric builds.
  PetscCheck(mesh.symmetric || !mesh.diagonal_symmetry, comm, PETSC_ERR_USER_INPUT,
             "-mesh_diagonal_symmetry needs -mesh_symmetric true");
  PetscCheck(mesh.h_surface > 0.0 && mesh.h_interior >= mesh.h_surface &&
               std::isfinite(mesh.h_interior),
             comm, PETSC_ERR_USER_INPUT,
             "-mesh_h_surface = %s and -mesh_h_interior = %s: need 0 < h_surface <= h_interior, "
             "finite",
             Num(mesh.h_surface).c_str(), Num(mesh.h_interior).c_str());
  PetscCheck(mesh.h_pole == 0.0 || dim == 3, comm, PETSC_ERR_USER_INPUT,
             "-mesh_h_pole refines the poles of spheres: it needs -dimension 3");
  PetscCheck(mesh.h_pole == 0.0 || (mesh.h_pole > 0.0 && mesh.h_pole <= mesh.h_surface), comm, PETSC_ERR_USER_INPUT,
             "-mesh_h_pole = %s must be positive and at most -mesh_h_surface = %s", Num(mesh.h_pole).c_str(),
             Num(mesh.h_surface).c_str());
  PetscCheck(mesh.h_pole == 0.0 || (mesh.pole_radius > 0.0 && 2.0 * mesh.pole_radius <= rmin), comm,
             PETSC_ERR_USER_INPUT,
             "-mesh_pole_radius = %s must be positive and at most half the smallest radius (%s) with -mesh_h_pole",
             Num(mesh.pole_radius).c_str(), Num(0.5 * rmin).c_str());
  PetscCheck(mesh.grading_distance >= 0.0 && std::isfinite(mesh.grading_distance), comm,
             PETSC_ERR_USER_INPUT,
             "-mesh_grading_distance = %s must be non-negative and finite (0: R/2)",
             Num(mesh.grading_distance).c_str());
  PetscCheck(contact.penalty > 0.0 && std::isfinite(contact.penalty), comm, PETSC_ERR_USER_INPUT,
             "-contact_penalty = %s must be positive and finite", Num(contact.penalty).c_str());
  PetscCheck(contact.halo > 0.0 && std::isfinite(contact.halo), comm, PETSC_ERR_USER_INPUT,
             "-contact_halo = %s must be positive and finite", Num(contact.halo).c_str());
  // Gauss-Legendre rules exist for 1..6 points (solver/fem/ReferenceElement.cc).
  PetscCheck(contact.quadrature >= 0 && contact.quadrature <= 6, comm, PETSC_ERR_USER_INPUT,
             "-contact_quadrature = %d must be 0 (automatic) or 1..6", contact.quadrature);
  PetscCheck(!rigidBodies.empty(), comm, PETSC_ERR_USER_INPUT,
             "the scene has no rigid bodies (-rigid_bodies): nothing loads the particles");
  for (size_t b = 0; b < rigidBodies.size(); ++b)
    PetscCheck(std::find(rigidBodies.begin(), rigidBodies.begin() + b, rigidBodies[b]) ==
                 rigidBodies.begin() + b,
               comm, PETSC_ERR_USER_INPUT, "-rigid_bodies names '%s' twice", rigidBodies[b].c_str());
  // 0 selects the automatic value of each load-stepping time; nan or inf would never finish.
  const std::pair<const char *, double> times[] = {{"-load_t_end", load.t_end},
                                                   {"-load_dt", load.dt},
                                                   {"-load_dt_min", load.dt_min},
                                                   {"-load_dt_max", load.dt_max}};
  for (const auto &[opt, v] : times)
    PetscCheck(v >= 0.0 && std::isfinite(v), comm, PETSC_ERR_USER_INPUT,
               "%s = %s must be non-negative and finite (0: automatic)", opt, Num(v).c_str());
  PetscCheck(load.grow >= 1.0 && std::isfinite(load.grow) && load.cutback > 0.0 &&
               load.cutback < 1.0,
             comm, PETSC_ERR_USER_INPUT,
             "need 1 <= -load_grow < inf and 0 < -load_cutback < 1 (got %s and %s)",
             Num(load.grow).c_str(), Num(load.cutback).c_str());
  PetscCheck(load.easy_its >= 0, comm, PETSC_ERR_USER_INPUT, "-load_easy_its = %d must be non-negative",
             load.easy_its);
  load.energy_linesearch = elsFlag;
  PetscCheck(load.entry_factor >= 0.0 && load.entry_floor > 0.0, comm, PETSC_ERR_USER_INPUT,
             "need -load_entry_factor >= 0 and -load_entry_floor > 0");
  PetscCheck(load.max_steps >= 1, comm, PETSC_ERR_USER_INPUT, "-load_max_steps = %d must be at least 1",
             load.max_steps);
  PetscCheck(load.max_wall_time >= 0.0 && std::isfinite(load.max_wall_time), comm, PETSC_ERR_USER_INPUT,
             "-load_max_wall_time = %s must be non-negative and finite", FormatReals({load.max_wall_time}).c_str());
  PetscCheck(load.regularization >= 0.0 && std::isfinite(load.regularization), comm,
             PETSC_ERR_USER_INPUT, "-solver_regularization = %s must be non-negative and finite",
             Num(load.regularization).c_str());
  PetscCheck(load.stabilization >= 0.0 && std::isfinite(load.stabilization), comm,
             PETSC_ERR_USER_INPUT, "-solver_stabilization = %s must be non-negative and finite",
             Num(load.stabilization).c_str());
  for (size_t w = 0; w < die.walls.size(); ++w) {
    PetscCheck(std::find(rigidBodies.begin(), rigidBodies.end(), die.walls[w]) != rigidBodies.end(),
               comm, PETSC_ERR_USER_INPUT, "-die_walls: '%s' is not a rigid body (-rigid_bodies: %s)",
               die.walls[w].c_str(), Join(rigidBodies).c_str());
    PetscCheck(std::find(die.walls.begin(), die.walls.begin() + w, die.walls[w]) == die.walls.begin() + w,
               comm, PETSC_ERR_USER_INPUT, "-die_walls names '%s' twice", die.walls[w].c_str());
  }
  PetscCheck(die.stop_relative_density >= 0.0 && die.stop_relative_density <= 1.0, comm,
             PETSC_ERR_USER_INPUT, "-stop_relative_density = %s must be in [0, 1] (0: off)",
             Num(die.stop_relative_density).c_str());
  PetscCheck(die.stop_relative_density == 0.0 || !die.walls.empty(), comm, PETSC_ERR_USER_INPUT,
             "-stop_relative_density needs -die_walls (the rigid bodies that bound the die)");
  PetscCheck(!output.dir.empty(), comm, PETSC_ERR_USER_INPUT, "-output_dir must not be empty");
  PetscCheck(output.fields_every >= 1, comm, PETSC_ERR_USER_INPUT,
             "-output_fields_every = %d must be >= 1", output.fields_every);
  PetscFunctionReturn(0);
}

}  // namespace compax
