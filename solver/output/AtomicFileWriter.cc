#include "solver/output/AtomicFileWriter.hh"

#include <sys/stat.h>

#include <cerrno>
#include <filesystem>
#include <cstdio>
#include <cstring>

namespace compax {

PetscErrorCode WriteFileAtomically(const std::string &path, const std::string &content)
{
  PetscFunctionBeginUser;
  const std::string tmp = path + ".tmp";
  FILE *fp = std::fopen(tmp.c_str(), "wb");
  PetscCheck(fp, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "cannot write '%s': %s", tmp.c_str(),
             std::strerror(errno));
  const size_t n = std::fwrite(content.data(), 1, content.size(), fp);
  const int closed = std::fclose(fp);
  PetscCheck(n == content.size() && closed == 0, PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE,
             "cannot write '%s': %s", tmp.c_str(), std::strerror(errno));
  PetscCheck(std::rename(tmp.c_str(), path.c_str()) == 0, PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE,
             "cannot rename '%s' to '%s': %s", tmp.c_str(), path.c_str(), std::strerror(errno));
  PetscFunctionReturn(0);
}

PetscErrorCode MakeDirectories(const std::string &dir)
{
  PetscFunctionBeginUser;
  for (size_t pos = 1; pos <= dir.size(); ++pos) {
    if (pos != dir.size() && dir[pos] != '/') continue;
    const std::string sub = dir.substr(0, pos);
    if (mkdir(sub.c_str(), 0775) != 0 && errno != EEXIST)
      SETERRQ(PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "cannot create output directory '%s': %s",
              sub.c_str(), std::strerror(errno));
  }
  struct stat st;
  PetscCheck(stat(dir.c_str(), &st) == 0 && S_ISDIR(st.st_mode), PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN,
             "output directory '%s' is not a directory", dir.c_str());
  PetscFunctionReturn(0);
}

PetscErrorCode RemoveEarlierRun(const std::string &dir)
{
  static const char *outputs[] = {"history.csv", "summary.json", "packing.csv", "fields.xdmf", "fields.h5",
                                  "checkpoint.h5", "force_displacement.png", "von_mises.png"};
  PetscFunctionBeginUser;
  for (const char *name : outputs)
    for (const char *suffix : {"", ".tmp"}) {
      const std::string path = dir + "/" + name + suffix;
      PetscCheck(std::remove(path.c_str()) == 0 || errno == ENOENT, PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE,
                 "cannot remove '%s' left by an earlier run: %s", path.c_str(), std::strerror(errno));
    }
  // The data files the index fields.h5 links to (XdmfWriter.hh).
  std::error_code ec;
  const std::string data = dir + "/fields.d";
  std::filesystem::remove_all(data, ec);
  PetscCheck(!ec, PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "cannot remove '%s' left by an earlier run: %s",
             data.c_str(), ec.message().c_str());
  PetscFunctionReturn(0);
}

}  // namespace compax
