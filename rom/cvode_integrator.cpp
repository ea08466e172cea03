#include "rom/cvode_integrator.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cstdlib>
#include <string>

#include <fmt/format.h>

namespace wec::rom {

struct CvodeIntegrator::Impl {
  const OdeSystem* system = nullptr;
  Tolerances tol;
  SUNContext ctx = nullptr;
  N_Vector y = nullptr, atol = nullptr;
  SUNMatrix A = nullptr;
  SUNLinearSolver LS = nullptr;
  void* mem = nullptr;
  bool initialised = false;
};

namespace {
int rhs_callback(realtype t, N_Vector y, N_Vector ydot, void* data) {
  const auto* sys = static_cast<const OdeSystem*>(data);
  return sys->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot)) ? 0 : 1;  // 1: recoverable
}

// CVODE's own messages are folded into the IntegrationError we throw.
void silent_errors(int, const char*, const char*, char*, void*) {}

void check(int flag, const char* what) {
  if (flag < 0) throw IntegrationError(fmt::format("CVODE {} failed (flag {})", what, flag));
}
}  // namespace

CvodeIntegrator::CvodeIntegrator(const OdeSystem& system, const Tolerances& tol)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.system = &system;
  m.tol = tol;
  const auto n = static_cast<sunindextype>(system.size());
  check(SUNContext_Create(nullptr, &m.ctx), "context");
  m.y = N_VNew_Serial(n, m.ctx);
  m.atol = N_VNew_Serial(n, m.ctx);
  for (sunindextype i = 0; i < n; ++i)
    N_VGetArrayPointer(m.atol)[i] = tol.atol * system.atol_scale(static_cast<std::size_t>(i));
  N_VConst(0.0, m.y);
  m.A = SUNDenseMatrix(n, n, m.ctx);
  m.LS = SUNLinSol_Dense(m.y, m.A, m.ctx);
  m.mem = CVodeCreate(CV_BDF, m.ctx);
  if (!m.y || !m.A || !m.LS || !m.mem) throw IntegrationError("CVODE: out of memory");
}

CvodeIntegrator::~CvodeIntegrator() {
  Impl& m = *impl_;
  if (m.mem) CVodeFree(&m.mem);
  if (m.LS) SUNLinSolFree(m.LS);
  if (m.A) SUNMatDestroy(m.A);
  if (m.atol) N_VDestroy(m.atol);
  if (m.y) N_VDestroy(m.y);
  if (m.ctx) SUNContext_Free(&m.ctx);
}

void CvodeIntegrator::start(double t0, std::span<const double> y0) {
  Impl& m = *impl_;
  if (y0.size() != m.system->size()) throw IntegrationError("CVODE start: wrong state size");
  std::copy(y0.begin(), y0.end(), N_VGetArrayPointer(m.y));
  t_ = t0;
  if (!m.initialised) {
    check(CVodeInit(m.mem, rhs_callback, t0, m.y), "init");
    check(CVodeSVtolerances(m.mem, m.tol.rtol, m.atol), "tolerances");
    check(CVodeSetUserData(m.mem, const_cast<OdeSystem*>(m.system)), "user data");
    check(CVodeSetLinearSolver(m.mem, m.LS, m.A), "linear solver");
    check(CVodeSetMaxNumSteps(m.mem, m.tol.max_steps), "max steps");
    check(CVodeSetErrHandlerFn(m.mem, silent_errors, nullptr), "error handler");
    if (m.tol.max_step > 0) check(CVodeSetMaxStep(m.mem, m.tol.max_step), "max step");
    m.initialised = true;
  } else {
    check(CVodeReInit(m.mem, t0, m.y), "reinit");
  }
}

void CvodeIntegrator::advance(double t) {
  Impl& m = *impl_;
  if (t <= t_) return;
  realtype tret = t_;
  const int flag = CVode(m.mem, t, m.y, &tret, CV_NORMAL);
  if (flag < 0) {
    char* name = CVodeGetReturnFlagName(flag);  // malloc'd by SUNDIALS
    const std::string what(name ? name : "unknown");
    std::free(name);
    throw IntegrationError(
        fmt::format("CVODE failed at t = {:.6g} s on the way to {:.6g} s: {}", tret, t, what));
  }
  t_ = tret;
}

std::span<const double> CvodeIntegrator::state() const {
  return {N_VGetArrayPointer(impl_->y), impl_->system->size()};
}

long CvodeIntegrator::steps() const {
  long n = 0;
  CVodeGetNumSteps(impl_->mem, &n);
  return n;
}

}  // namespace wec::rom
