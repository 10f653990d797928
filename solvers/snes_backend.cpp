// PETSc SNES adapter: Newton with a backtracking line search on a 1D DMDA (one unknown per grid
// node, stencil width = the model's half bandwidth), the model's Jacobian assembled into the
// DMDA's AIJ matrix, and either LU ("direct") or GMRES preconditioned with ILU(0) ("krylov";
// for the tridiagonal model ILU(0) is the exact factorisation, so GMRES converges in one step).
// Convergence uses the same test as the KINSOL adapter: max_i |F_i| <= tolerance.

// PETSc is initialised once per process on first use (serial: PETSC_COMM_SELF objects) and
// finalised at exit. Debian's PETSc is built on OpenMPI, which refuses to run as root unless
// told otherwise; CI runs as root, so the two OMPI_ALLOW_RUN_AS_ROOT variables are set (without
// overriding a value the user gave) before MPI starts.
#include <petscdmda.h>
#include <petscsnes.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include "solvers/nonlinear_system.hpp"

namespace shaker::hydro {

namespace {

void finalize_petsc() {
  PetscBool finalized = PETSC_FALSE;
  PetscFinalized(&finalized);
  if (!finalized) PetscFinalize();
}

void ensure_petsc() {
  PetscBool initialized = PETSC_FALSE;
  PetscInitialized(&initialized);
  if (initialized) return;
  setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 0);
  setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 0);
  // shaker handles its own signals (checkpoints on SIGINT/SIGTERM): keep PETSc's handlers out.
  PetscOptionsSetValue(nullptr, "-no_signal_handler", nullptr);
  if (PetscInitializeNoArguments() != 0) throw std::runtime_error("snes: PetscInitialize failed");
  PetscPushErrorHandler(PetscReturnErrorHandler, nullptr);  // errors come back as codes, silently
  std::atexit(finalize_petsc);
}

void check(PetscErrorCode code, const char* what) {
  if (code != 0) throw std::runtime_error(std::string("snes: ") + what + " failed (PETSc error " + std::to_string(static_cast<int>(code)) + ")");
}

struct Context {
  const BandSystem* system;
  BandMatrix band;
  std::vector<double>* history;
  double tolerance;
  int max_iterations;
};

PetscErrorCode form_function(SNES snes, Vec x, Vec f, void* data) {
  auto* ctx = static_cast<Context*>(data);
  const PetscScalar* xa = nullptr;
  PetscScalar* fa = nullptr;
  if (VecGetArrayRead(x, &xa) || VecGetArray(f, &fa)) return 1;
  bool ok = false;
  try {
    ok = ctx->system->residual(xa, fa);
  } catch (...) {
    ok = false;
  }
  if (VecRestoreArrayRead(x, &xa) || VecRestoreArray(f, &fa)) return 1;
  if (!ok) SNESSetFunctionDomainError(snes);
  return 0;
}

PetscErrorCode form_jacobian(SNES snes, Vec x, Mat J, Mat P, void* data) {
  auto* ctx = static_cast<Context*>(data);
  const PetscScalar* xa = nullptr;
  if (VecGetArrayRead(x, &xa)) return 1;
  bool ok = false;
  try {
    ok = ctx->system->jacobian(xa, ctx->band);
  } catch (...) {
    ok = false;
  }
  if (VecRestoreArrayRead(x, &xa)) return 1;
  if (!ok) {
    SNESSetJacobianDomainError(snes);
    return 0;
  }
  const int n = ctx->band.size(), bw = ctx->band.bandwidth();
  std::vector<PetscInt> cols(static_cast<std::size_t>(2 * bw + 1));
  std::vector<PetscScalar> vals(cols.size());
  for (int i = 0; i < n; ++i) {
    PetscInt nc = 0;
    for (int j = std::max(0, i - bw); j <= std::min(n - 1, i + bw); ++j) {
      cols[static_cast<std::size_t>(nc)] = j;
      vals[static_cast<std::size_t>(nc)] = ctx->band.at(i, j);
      ++nc;
    }
    const PetscInt row = i;
    if (MatSetValues(P, 1, &row, nc, cols.data(), vals.data(), INSERT_VALUES)) return 1;
  }
  if (MatAssemblyBegin(P, MAT_FINAL_ASSEMBLY) || MatAssemblyEnd(P, MAT_FINAL_ASSEMBLY)) return 1;
  if (J != P && (MatAssemblyBegin(J, MAT_FINAL_ASSEMBLY) || MatAssemblyEnd(J, MAT_FINAL_ASSEMBLY))) return 1;
  return 0;
}

PetscErrorCode converged(SNES snes, PetscInt it, PetscReal, PetscReal, PetscReal fnorm,
                         SNESConvergedReason* reason, void* data) {
  auto* ctx = static_cast<Context*>(data);
  Vec f = nullptr;
  if (SNESGetFunction(snes, &f, nullptr, nullptr)) return 1;
  PetscReal finf = 0;
  if (VecNorm(f, NORM_INFINITY, &finf)) return 1;
  if (!std::isfinite(fnorm) || !std::isfinite(finf)) finf = std::numeric_limits<double>::infinity();
  ctx->history->push_back(finf);
  *reason = SNES_CONVERGED_ITERATING;
  if (!std::isfinite(finf)) *reason = SNES_DIVERGED_FNORM_NAN;
  else if (finf <= ctx->tolerance) *reason = SNES_CONVERGED_FNORM_ABS;
  else if (it >= ctx->max_iterations) *reason = SNES_DIVERGED_MAX_IT;
  return 0;
}

template <class T, PetscErrorCode (*Destroy)(T*)>
struct Owned {
  T obj = nullptr;
  ~Owned() {
    if (obj) Destroy(&obj);
  }
};

class SnesBackend final : public NonlinearBackend {
 public:
  SnesBackend() { ensure_petsc(); }
  BackendKind kind() const override { return BackendKind::snes; }

  SolveResult solve(const BandSystem& system, std::vector<double>& u, const SolveSettings& s) override {
    const int n = system.size(), bw = system.half_bandwidth();
    SolveResult result;
    Context ctx{&system, BandMatrix(n, bw), &result.history, s.tolerance, s.max_iterations};

    Owned<DM, DMDestroy> da;
    check(DMDACreate1d(PETSC_COMM_SELF, DM_BOUNDARY_NONE, n, 1, bw, nullptr, &da.obj), "DMDACreate1d");
    check(DMSetUp(da.obj), "DMSetUp");
    Owned<Vec, VecDestroy> x, r;
    check(DMCreateGlobalVector(da.obj, &x.obj), "DMCreateGlobalVector");
    check(VecDuplicate(x.obj, &r.obj), "VecDuplicate");
    Owned<Mat, MatDestroy> J;
    check(DMCreateMatrix(da.obj, &J.obj), "DMCreateMatrix");
    Owned<SNES, SNESDestroy> snes;
    check(SNESCreate(PETSC_COMM_SELF, &snes.obj), "SNESCreate");
    check(SNESSetDM(snes.obj, da.obj), "SNESSetDM");
    check(SNESSetType(snes.obj, SNESNEWTONLS), "SNESSetType");
    check(SNESSetFunction(snes.obj, r.obj, form_function, &ctx), "SNESSetFunction");
    check(SNESSetJacobian(snes.obj, J.obj, J.obj, form_jacobian, &ctx), "SNESSetJacobian");
    check(SNESSetTolerances(snes.obj, 0.0, 0.0, 0.0, s.max_iterations, -1), "SNESSetTolerances");
    check(SNESSetConvergenceTest(snes.obj, converged, &ctx, nullptr), "SNESSetConvergenceTest");
    SNESLineSearch ls = nullptr;
    check(SNESGetLineSearch(snes.obj, &ls), "SNESGetLineSearch");
    check(SNESLineSearchSetType(ls, SNESLINESEARCHBT), "SNESLineSearchSetType");
    KSP ksp = nullptr;
    PC pc = nullptr;
    check(SNESGetKSP(snes.obj, &ksp), "SNESGetKSP");
    check(KSPGetPC(ksp, &pc), "KSPGetPC");
    if (s.linear == LinearSolverKind::direct) {
      check(KSPSetType(ksp, KSPPREONLY), "KSPSetType");
      check(PCSetType(pc, PCLU), "PCSetType");
    } else {
      check(KSPSetType(ksp, KSPGMRES), "KSPSetType");
      check(PCSetType(pc, PCILU), "PCSetType");
      check(KSPSetTolerances(ksp, 1e-13, 0.0, 1e30, 200), "KSPSetTolerances");
    }

    PetscScalar* xa = nullptr;
    check(VecGetArray(x.obj, &xa), "VecGetArray");
    for (int i = 0; i < n; ++i) xa[i] = u[static_cast<std::size_t>(i)];
    check(VecRestoreArray(x.obj, &xa), "VecRestoreArray");

    check(SNESSolve(snes.obj, nullptr, x.obj), "SNESSolve");
    SNESConvergedReason reason = SNES_CONVERGED_ITERATING;
    check(SNESGetConvergedReason(snes.obj, &reason), "SNESGetConvergedReason");
    PetscInt its = 0;
    check(SNESGetIterationNumber(snes.obj, &its), "SNESGetIterationNumber");
    result.iterations = static_cast<int>(its);
    result.message = SNESConvergedReasons[reason];

    const PetscScalar* xr = nullptr;
    check(VecGetArrayRead(x.obj, &xr), "VecGetArrayRead");
    for (int i = 0; i < n; ++i) u[static_cast<std::size_t>(i)] = xr[i];
    check(VecRestoreArrayRead(x.obj, &xr), "VecRestoreArrayRead");
    std::vector<double> f(static_cast<std::size_t>(n));
    result.residual = system.residual(u.data(), f.data()) ? max_norm(f) : std::numeric_limits<double>::infinity();
    if (result.history.empty() || result.history.back() != result.residual) result.history.push_back(result.residual);
    result.converged = reason > 0 && result.residual <= s.tolerance;
    return result;
  }
};

}  // namespace

std::unique_ptr<NonlinearBackend> make_snes_backend() { return std::make_unique<SnesBackend>(); }

}  // namespace shaker::hydro
