#include "solver/scene/BedFile.hh"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "utils/Format.hh"
#include "utils/Options.hh"

namespace compax {

namespace {

struct Row {
  std::string id;  // the file's id (LAMMPS) or line number (CSV)
  std::array<double, 3> c{0.0, 0.0, 0.0};
  double r = 0.0;
  std::string material;
};

std::string Trim(const std::string &s)
{
  const size_t a = s.find_first_not_of(" \t\r"), b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

std::vector<std::string> Fields(const std::string &line, char sep)
{
  std::vector<std::string> f;
  if (sep == ',') {
    std::stringstream in(line);
    for (std::string x; std::getline(in, x, ',');) f.push_back(Trim(x));
  } else {
    std::istringstream in(line);
    for (std::string x; in >> x;) f.push_back(x);
  }
  return f;
}

bool Real(const std::string &s, double &v)
{
  char *end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return !s.empty() && end && *end == '\0' && std::isfinite(v);
}

PetscErrorCode ReadCsv(MPI_Comm comm, const std::string &file, std::istream &in, int dim, std::vector<Row> &rows)
{
  PetscFunctionBeginUser;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    const std::string t = Trim(line);
    if (t.empty() || t[0] == '#') continue;
    const std::vector<std::string> f = Fields(t, ',');
    double first;
    if (rows.empty() && !Real(f[0], first)) continue;  // the header
    PetscCheck(f.size() == (size_t)dim + 1 || f.size() == (size_t)dim + 2, comm, PETSC_ERR_USER_INPUT,
               "-particles_file %s, line %d: %d fields, expected %s, r[, material]", file.c_str(), n, (int)f.size(),
               dim == 2 ? "x, y" : "x, y, z");
    // Every particle has a material, or none has (the options then give them).
    PetscCheck(rows.empty() || rows[0].material.empty() == (f.size() == (size_t)dim + 1), comm, PETSC_ERR_USER_INPUT,
               "-particles_file %s, line %d: %d fields where the first particle's line has %d", file.c_str(), n,
               (int)f.size(), rows[0].material.empty() ? dim + 1 : dim + 2);
    Row row;
    row.id = "at line " + std::to_string(n);
    for (int d = 0; d <= dim; ++d) {
      double v;
      PetscCheck(Real(f[d], v), comm, PETSC_ERR_USER_INPUT, "-particles_file %s, line %d: '%s' is not a number",
                 file.c_str(), n, f[d].c_str());
      (d < dim ? row.c[d] : row.r) = v;
    }
    if (f.size() == (size_t)dim + 2) row.material = f[dim + 1];
    rows.push_back(row);
  }
  PetscFunctionReturn(0);
}

// The last complete frame of a LAMMPS dump.
PetscErrorCode ReadLammps(MPI_Comm comm, const std::string &file, std::istream &in, int dim,
                          const std::map<std::string, std::string> &types, std::vector<Row> &rows)
{
  std::string line;
  long count = -1;
  int n = 0;
  PetscFunctionBeginUser;
  while (std::getline(in, line)) {
    ++n;
    if (line.rfind("ITEM: NUMBER OF ATOMS", 0) == 0) {
      PetscCheck(std::getline(in, line) && (count = std::strtol(line.c_str(), nullptr, 10)) > 0, comm,
                 PETSC_ERR_USER_INPUT, "-particles_file %s, line %d: no atom count after ITEM: NUMBER OF ATOMS",
                 file.c_str(), n + 1);
      ++n;
      continue;
    }
    if (line.rfind("ITEM: ATOMS", 0) != 0) continue;
    const std::vector<std::string> names = Fields(line.substr(11), ' ');
    std::map<std::string, size_t> col;
    for (size_t i = 0; i < names.size(); ++i) col[names[i]] = i;
    for (const char *need : {"id", "type", "x", "y", "z", "radius"})
      PetscCheck(col.count(need) || (dim == 2 && std::string(need) == "z"), comm, PETSC_ERR_USER_INPUT,
                 "-particles_file %s, line %d: ITEM: ATOMS has no column '%s' (needed: id type x y%s radius)",
                 file.c_str(), n, need, dim == 3 ? " z" : "");
    PetscCheck(count > 0, comm, PETSC_ERR_USER_INPUT,
               "-particles_file %s, line %d: ITEM: ATOMS before ITEM: NUMBER OF ATOMS", file.c_str(), n);
    rows.clear();
    const char *axis[] = {"x", "y", "z"};
    for (long a = 0; a < count; ++a) {
      PetscCheck((bool)std::getline(in, line), comm, PETSC_ERR_USER_INPUT,
                 "-particles_file %s: the last frame ends after %ld of its %ld atoms", file.c_str(), a, count);
      ++n;
      const std::vector<std::string> f = Fields(line, ' ');
      PetscCheck(f.size() == names.size(), comm, PETSC_ERR_USER_INPUT,
                 "-particles_file %s, line %d: %d fields, the ATOMS line names %d", file.c_str(), n, (int)f.size(),
                 (int)names.size());
      Row row;
      row.id = f[col["id"]];
      bool ok = Real(f[col["radius"]], row.r);
      for (int d = 0; d < dim; ++d) ok = ok && Real(f[col[axis[d]]], row.c[d]);
      PetscCheck(ok, comm, PETSC_ERR_USER_INPUT, "-particles_file %s, line %d: a coordinate or radius is not a number",
                 file.c_str(), n);
      if (!types.empty()) {
        auto it = types.find(f[col["type"]]);
        PetscCheck(it != types.end(), comm, PETSC_ERR_USER_INPUT,
                   "-particles_type_materials has no material for type %s (particle %s of %s)",
                   f[col["type"]].c_str(), row.id.c_str(), file.c_str());
        row.material = it->second;
      }
      rows.push_back(row);
    }
  }
  PetscFunctionReturn(0);
}

// Both ids of the pair that overlaps most, and the factor on the file's radii that would clear every
// overlap (shrink: the factor already applied).
PetscErrorCode CheckOverlaps(MPI_Comm comm, const std::string &file, int dim, const std::vector<Row> &rows,
                             bool shrunk, double shrink)
{
  int a = -1, b = -1;
  double worst = 1.0;  // min over overlapping pairs of distance / sum of radii
  PetscFunctionBeginUser;
  for (size_t i = 0; i < rows.size(); ++i)
    for (size_t j = i + 1; j < rows.size(); ++j) {
      double d2 = 0.0;
      for (int d = 0; d < dim; ++d) d2 += (rows[i].c[d] - rows[j].c[d]) * (rows[i].c[d] - rows[j].c[d]);
      const double ratio = std::sqrt(d2) / (rows[i].r + rows[j].r);
      if (ratio < worst) {
        worst = ratio;
        a = (int)i;
        b = (int)j;
      }
    }
  // As Scene's check: touching is allowed, to round-off.
  PetscCheck(worst >= 1.0 - 1e-9, comm, PETSC_ERR_USER_INPUT,
             "-particles_file %s: particles %s and %s overlap%s: -particles_file_shrink %s or less clears every "
             "overlap",
             file.c_str(), rows[a].id.c_str(), rows[b].id.c_str(), shrunk ? " after -particles_file_shrink" : "",
             FormatReal(std::floor(shrink * worst * 1e6) / 1e6).c_str());
  PetscFunctionReturn(0);
}

}  // namespace

PetscErrorCode ReadBedFile(MPI_Comm comm, int dim, std::vector<ParticleDesc> &particles, bool &materials)
{
  char file[PETSC_MAX_PATH_LEN] = "";
  PetscReal shrink = 1.0;
  PetscBool hasFile = PETSC_FALSE, hasShrink = PETSC_FALSE;
  std::vector<std::string> typeList;
  const char *pre = "particles_";
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, pre, "Bed from a file", "scene");
  PetscCall(PetscOptionsString("-file", "layout file: a CSV of x,y[,z],r[,material] or a LAMMPS dump", nullptr, file,
                               file, sizeof(file), &hasFile));
  PetscCall(PetscOptionsReal("-file_shrink", "layout file: factor on every radius (removes a DEM bed's overlaps)",
                             nullptr, shrink, &shrink, &hasShrink));
  PetscCall(OptionsStringList(comm, pre, "-type_materials", "layout file, LAMMPS dump: type:material,...", nullptr,
                              typeList, nullptr));
  PetscOptionsEnd();
  PetscCheck(hasFile, comm, PETSC_ERR_USER_INPUT, "-particles_layout file needs -particles_file");
  PetscCheck(shrink > 0.0 && shrink <= 1.0, comm, PETSC_ERR_USER_INPUT,
             "-particles_file_shrink = %s must lie in (0, 1]", FormatReal(shrink).c_str());
  std::map<std::string, std::string> types;
  for (const std::string &t : typeList) {
    const size_t colon = t.find(':');
    PetscCheck(colon != std::string::npos && colon > 0 && colon + 1 < t.size(), comm, PETSC_ERR_USER_INPUT,
               "-particles_type_materials: '%s' is not type:material", t.c_str());
    types[t.substr(0, colon)] = t.substr(colon + 1);
  }
  std::ifstream in(file);
  PetscCheck(in, comm, PETSC_ERR_FILE_OPEN, "-particles_file %s: cannot be read", file);
  std::string first;
  std::getline(in, first);
  in.seekg(0);
  std::vector<Row> rows;
  const bool lammps = Trim(first) == "ITEM: TIMESTEP";
  PetscCheck(lammps || types.empty(), comm, PETSC_ERR_USER_INPUT,
             "-particles_type_materials has no effect: -particles_file %s is not a LAMMPS dump", file);
  if (lammps) PetscCall(ReadLammps(comm, file, in, dim, types, rows));
  else PetscCall(ReadCsv(comm, file, in, dim, rows));
  PetscCheck(!rows.empty(), comm, PETSC_ERR_USER_INPUT, "-particles_file %s has no particles", file);
  for (Row &r : rows) {
    PetscCheck(r.r > 0.0, comm, PETSC_ERR_USER_INPUT, "-particles_file %s: particle %s has radius %s", file,
               r.id.c_str(), FormatReal(r.r).c_str());
    r.r *= shrink;
  }
  PetscCall(CheckOverlaps(comm, file, dim, rows, hasShrink, shrink));
  materials = true;
  particles.assign(rows.size(), ParticleDesc());
  for (size_t i = 0; i < rows.size(); ++i) {
    particles[i].center = rows[i].c;
    particles[i].radius = rows[i].r;
    particles[i].material = rows[i].material;
    materials = materials && !rows[i].material.empty();
  }
  PetscFunctionReturn(0);
}

}  // namespace compax
