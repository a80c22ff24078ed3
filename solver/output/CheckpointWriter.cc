#include "solver/output/CheckpointWriter.hh"

#include <hdf5.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace compax {

namespace {

// HDF5's own error stack is silenced: failures are reported with the file named.
struct Quiet {
  H5E_auto2_t func = nullptr;
  void *data = nullptr;
  Quiet()
  {
    H5Eget_auto2(H5E_DEFAULT, &func, &data);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~Quiet() { H5Eset_auto2(H5E_DEFAULT, func, data); }
};

bool WriteBlob(hid_t file, const std::string &key, const std::vector<unsigned char> &b)
{
  const hsize_t n = b.size();
  // An empty dataset is still a key (an empty array is state too).
  const hid_t space = n ? H5Screate_simple(1, &n, nullptr) : H5Screate(H5S_NULL);
  if (space < 0) return false;
  const hid_t set = H5Dcreate2(file, key.c_str(), H5T_NATIVE_UCHAR, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  bool ok = set >= 0 && (!n || H5Dwrite(set, H5T_NATIVE_UCHAR, H5S_ALL, H5S_ALL, H5P_DEFAULT, b.data()) >= 0);
  if (set >= 0) ok = H5Dclose(set) >= 0 && ok;
  H5Sclose(space);
  return ok;
}

// Every dataset of the root group, by name.
herr_t ReadBlob(hid_t group, const char *name, const H5L_info_t *, void *op)
{
  auto &blobs = *static_cast<std::map<std::string, std::vector<unsigned char>> *>(op);
  const hid_t set = H5Dopen2(group, name, H5P_DEFAULT);
  if (set < 0) return -1;
  const hid_t space = H5Dget_space(set);
  const hssize_t n = space >= 0 ? H5Sget_simple_extent_npoints(space) : -1;
  std::vector<unsigned char> &b = blobs[name];
  b.resize(n > 0 ? (size_t)n : 0);
  const bool ok = n >= 0 && (n == 0 || H5Dread(set, H5T_NATIVE_UCHAR, H5S_ALL, H5S_ALL, H5P_DEFAULT, b.data()) >= 0);
  if (space >= 0) H5Sclose(space);
  H5Dclose(set);
  return ok ? 0 : -1;
}

}  // namespace

PetscErrorCode WriteArchive(const StateArchive &archive, const std::string &path)
{
  const std::string tmp = path + ".tmp";
  PetscFunctionBeginUser;
  bool ok;
  {
    Quiet quiet;
    const hid_t file = H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    PetscCheck(file >= 0, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "cannot create checkpoint file '%s'", tmp.c_str());
    ok = true;
    for (const auto &[key, b] : archive.blobs())
      if (!(ok = WriteBlob(file, key, b))) break;
    ok = H5Fclose(file) >= 0 && ok;
  }
  if (!ok) std::remove(tmp.c_str());
  PetscCheck(ok, PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "cannot write checkpoint file '%s' (disk full?)", tmp.c_str());
  PetscCheck(std::rename(tmp.c_str(), path.c_str()) == 0, PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE,
             "cannot rename '%s' to '%s'", tmp.c_str(), path.c_str());
  PetscFunctionReturn(0);
}

PetscErrorCode ReadArchive(const std::string &path, StateArchive &archive)
{
  PetscFunctionBeginUser;
  archive.blobs().clear();
  archive.setPath(path);
  Quiet quiet;
  errno = 0;
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const int openErrno = errno;
  PetscCheck(file >= 0, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "cannot open checkpoint file '%s' (%s)", path.c_str(),
             openErrno ? std::strerror(openErrno) : "not an HDF5 file");
  const herr_t status = H5Literate(file, H5_INDEX_NAME, H5_ITER_INC, nullptr, ReadBlob, &archive.blobs());
  H5Fclose(file);
  PetscCheck(status >= 0, PETSC_COMM_SELF, PETSC_ERR_FILE_READ, "cannot read checkpoint file '%s'", path.c_str());
  PetscFunctionReturn(0);
}

}  // namespace compax
