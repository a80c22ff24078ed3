// Shared scaffolding for GoogleTest executables that need PETSc.
//
// Include this header in exactly one source file of a test executable (our unit tests are one file
// each): it defines main(), which initialises PETSc around RUN_ALL_TESTS(). Define
// COMPAX_TEST_NO_MAIN before including it to get only the helpers below.
#pragma once

#include <gtest/gtest.h>
#include <petscsys.h>

#include <string>

namespace compax::test {

// Records the message of the first (PETSC_ERROR_INITIAL) error raised while alive, instead of
// printing a traceback, so tests can assert the exact text a user would see.
class PetscErrorCapture {
 public:
  PetscErrorCapture() { PetscPushErrorHandler(&PetscErrorCapture::handler, this); }
  ~PetscErrorCapture() { PetscPopErrorHandler(); }
  PetscErrorCapture(const PetscErrorCapture &) = delete;
  PetscErrorCapture &operator=(const PetscErrorCapture &) = delete;

  const std::string &message() const { return message_; }
  PetscErrorCode code() const { return code_; }

 private:
  static PetscErrorCode handler(MPI_Comm, int, const char *, const char *, PetscErrorCode n,
                                PetscErrorType p, const char *mess, void *ctx) {
    auto *self = static_cast<PetscErrorCapture *>(ctx);
    if (p == PETSC_ERROR_INITIAL) {
      self->message_ = mess ? mess : "";
      self->code_ = n;
    }
    return n;
  }
  std::string message_;
  PetscErrorCode code_ = 0;
};

// Makes a fresh options database holding only the given options the default one for the
// lifetime of the object, so tests neither see command-line options nor leak options into each
// other.
class ScopedOptions {
 public:
  explicit ScopedOptions(const char *options) {
    PetscOptionsCreate(&options_);
    PetscOptionsInsertString(options_, options);
    PetscOptionsPush(options_);
  }
  ~ScopedOptions() {
    PetscOptionsPop();
    PetscOptionsDestroy(&options_);
  }
  ScopedOptions(const ScopedOptions &) = delete;
  ScopedOptions &operator=(const ScopedOptions &) = delete;

 private:
  PetscOptions options_ = nullptr;
};

}  // namespace compax::test

#ifndef COMPAX_TEST_NO_MAIN
int main(int argc, char **argv) {
  ::testing::InitGoogleTest(&argc, argv);
  PetscCall(PetscInitialize(&argc, &argv, nullptr, nullptr));
  const int status = RUN_ALL_TESTS();
  PetscCall(PetscFinalize());
  return status;
}
#endif
