// A run's state as named byte blobs, written to and read from one HDF5 file by
// solver/output/CheckpointWriter.hh (checkpoint.h5: one uint8 dataset per key). Bytes, not typed datasets: a restart must continue bit for bit, so every
// double goes back exactly as it was (native byte order: a checkpoint is for the machine that
// wrote it, or one like it). Each component saves its own keys under its own prefix
// (Model::save, StageController::save, Recorder::save) and reads them back with the sizes checked.
#pragma once

#include <petscvec.h>

#include <algorithm>
#include <cstring>
#include <map>
#include <string>
#include <type_traits>
#include <vector>

namespace compax {

class StateArchive {
 public:
  // Values are their bytes: numbers, plain structs, fixed-size Eigen vectors (never pointers).
  template <class T>
  void put(const std::string &key, const std::vector<T> &v)
  {
    static_assert(std::is_standard_layout_v<T>, "archive plain values only");
    std::vector<unsigned char> &b = blobs_[key];
    b.resize(v.size() * sizeof(T));
    if (!v.empty()) std::memcpy(b.data(), v.data(), b.size());
  }
  template <class T>
  void put(const std::string &key, const T &x)
  {
    static_assert(std::is_trivially_copyable_v<T>, "archive plain values only");
    std::vector<unsigned char> &b = blobs_[key];
    b.resize(sizeof(T));
    std::memcpy(b.data(), &x, sizeof(T));
  }
  void put(const std::string &key, const std::string &s) { put(key, std::vector<char>(s.begin(), s.end())); }

  // The value of `key`; a missing key or one of another size is an error naming the file and key.
  template <class T>
  PetscErrorCode get(const std::string &key, std::vector<T> &v) const
  {
    static_assert(std::is_standard_layout_v<T>, "archive plain values only");
    const std::vector<unsigned char> *b = nullptr;
    PetscFunctionBeginUser;
    PetscCall(find(key, b));
    PetscCheck(b->size() % sizeof(T) == 0, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
               "checkpoint '%s': '%s' holds %zu bytes, not a whole number of %zu-byte values", path_.c_str(),
               key.c_str(), b->size(), sizeof(T));
    v.resize(b->size() / sizeof(T));
    if (!v.empty()) std::memcpy(static_cast<void *>(v.data()), b->data(), b->size());
    PetscFunctionReturn(0);
  }
  // ... of exactly `n` values (an array whose size the set-up fixed).
  template <class T>
  PetscErrorCode get(const std::string &key, std::vector<T> &v, size_t n) const
  {
    PetscFunctionBeginUser;
    PetscCall(get(key, v));
    PetscCheck(v.size() == n, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
               "checkpoint '%s': '%s' has %zu values where this run has %zu (another scene or mesh?)", path_.c_str(),
               key.c_str(), v.size(), n);
    PetscFunctionReturn(0);
  }
  template <class T>
  PetscErrorCode get(const std::string &key, T &x) const
  {
    static_assert(std::is_trivially_copyable_v<T>, "archive plain values only");
    const std::vector<unsigned char> *b = nullptr;
    PetscFunctionBeginUser;
    PetscCall(find(key, b));
    PetscCheck(b->size() == sizeof(T), PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
               "checkpoint '%s': '%s' holds %zu bytes, expected %zu", path_.c_str(), key.c_str(), b->size(), sizeof(T));
    std::memcpy(&x, b->data(), sizeof(T));
    PetscFunctionReturn(0);
  }
  PetscErrorCode get(const std::string &key, std::string &s) const
  {
    std::vector<char> c;
    PetscFunctionBeginUser;
    PetscCall(get(key, c));
    s.assign(c.begin(), c.end());
    PetscFunctionReturn(0);
  }

  // A vector's entries (sequential Vec).
  PetscErrorCode putVec(const std::string &key, Vec v)
  {
    const PetscScalar *x;
    PetscInt n;
    PetscFunctionBeginUser;
    PetscCall(VecGetLocalSize(v, &n));
    PetscCall(VecGetArrayRead(v, &x));
    put(key, std::vector<double>(x, x + n));
    PetscCall(VecRestoreArrayRead(v, &x));
    PetscFunctionReturn(0);
  }
  PetscErrorCode getVec(const std::string &key, Vec v) const
  {
    std::vector<double> values;
    PetscScalar *x;
    PetscInt n;
    PetscFunctionBeginUser;
    PetscCall(VecGetLocalSize(v, &n));
    PetscCall(get(key, values, (size_t)n));
    PetscCall(VecGetArray(v, &x));
    std::copy(values.begin(), values.end(), x);
    PetscCall(VecRestoreArray(v, &x));
    PetscFunctionReturn(0);
  }
  bool has(const std::string &key) const { return blobs_.count(key) > 0; }
  size_t bytes() const
  {
    size_t n = 0;
    for (const auto &kv : blobs_) n += kv.second.size();
    return n;
  }
  // For the file I/O: the blobs, and the file they came from (named in errors).
  std::map<std::string, std::vector<unsigned char>> &blobs() { return blobs_; }
  const std::map<std::string, std::vector<unsigned char>> &blobs() const { return blobs_; }
  void setPath(const std::string &path) { path_ = path; }

 private:
  PetscErrorCode find(const std::string &key, const std::vector<unsigned char> *&b) const
  {
    PetscFunctionBeginUser;
    const auto it = blobs_.find(key);
    PetscCheck(it != blobs_.end(), PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
               "checkpoint '%s' has no '%s' (written by another version of compax or for another scene?)",
               path_.c_str(), key.c_str());
    b = &it->second;
    PetscFunctionReturn(0);
  }
  std::map<std::string, std::vector<unsigned char>> blobs_;
  std::string path_;
};

}  // namespace compax
