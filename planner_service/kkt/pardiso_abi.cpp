// The Pardiso 4 calling convention that Ipopt 3.11 loads at run time (linear_solver
// "pardiso"), served by our KktLdlt. Debian's Ipopt installs no header for a linear solver
// of one's own; what it does is dlopen("libpardiso.so") and look up these names. So this
// library's SONAME is libpardiso.so and the planner links it: dlopen then finds the copy
// already loaded, by its SONAME, wherever it was installed. Only what Ipopt's interface uses is
// served: the symmetric indefinite type (-2), one matrix, phases 11, 22, 33 and their combinations,
// the release phases, and the inertia in IPARM(22) and IPARM(23).

#include "pardiso_abi.hpp"

#include <cstring>
#include <exception>
#include <new>
#include <vector>

#include "kkt_ldlt.hpp"

namespace {

using duo::planner::internal::KktLdlt;

// Error codes of the Pardiso manual that Ipopt distinguishes.
constexpr int kOk = 0;
constexpr int kInconsistentInput = -1;
constexpr int kNoMemory = -2;
constexpr int kZeroPivot = -4;
constexpr int kSymmetricIndefinite = -2;

struct Handle {
  KktLdlt ldlt;
};

Handle*& handle_of(void** pt) { return *reinterpret_cast<Handle**>(pt); }

void release(void** pt) {
  delete handle_of(pt);
  handle_of(pt) = nullptr;
}

int analyse(Handle& h, int n, const int* ia, const int* ja) {
  if (n < 0 || ia == nullptr || ja == nullptr || ia[0] != 1) return kInconsistentInput;
  // 0-based copies for the analysis only: KktLdlt keeps what it needs of the pattern.
  std::vector<int> row_begin(static_cast<std::size_t>(n) + 1);
  for (int r = 0; r <= n; ++r) row_begin[r] = ia[r] - 1;
  const int nnz = row_begin[n];
  if (nnz < 0) return kInconsistentInput;
  std::vector<int> columns(static_cast<std::size_t>(nnz));
  for (int k = 0; k < nnz; ++k) columns[k] = ja[k] - 1;
  h.ldlt.analyze(n, row_begin.data(), columns.data());
  return kOk;
}

int factorise(Handle& h, const double* a, int* iparm) {
  const KktLdlt::Factorization f = h.ldlt.factor(a);
  iparm[13] = 0;  // IPARM(14): perturbed pivots; this solver never perturbs
  iparm[21] = f.positive;
  iparm[22] = f.negative;
  return f.ok ? kOk : kZeroPivot;
}

int solve(const Handle& h, int nrhs, double* b, double* x, int* iparm) {
  if (nrhs < 0 || b == nullptr) return kInconsistentInput;
  h.ldlt.solve(b, nrhs);
  iparm[6] = 0;  // IPARM(7): iterative refinement steps
  // IPARM(6) = 1 (Ipopt's choice) asks for the solution in B; X gets it too for the others.
  if (x != nullptr && iparm[5] == 0)
    std::memcpy(x, b, sizeof(double) * static_cast<std::size_t>(nrhs) * h.ldlt.size());
  return kOk;
}

}  // namespace

#define DUO_EXPORT __attribute__((visibility("default")))

extern "C" {

DUO_EXPORT void pardiso_ipopt_newinterface() {}

DUO_EXPORT void pardisoinit(void* pt, const int* mtype, const int* /*solver*/, int* iparm,
                            double* dparm, int* error) {
  std::memset(pt, 0, 64 * sizeof(void*));
  std::memset(iparm, 0, 64 * sizeof(int));
  std::memset(dparm, 0, 64 * sizeof(double));
  *error = *mtype == kSymmetricIndefinite ? kOk : kInconsistentInput;
}

DUO_EXPORT void pardiso(void** pt, const int* /*maxfct*/, const int* /*mnum*/, const int* mtype,
                        const int* phase, const int* n, const double* a, const int* ia,
                        const int* ja, const int* /*perm*/, const int* nrhs, int* iparm,
                        const int* /*msglvl*/, double* b, double* x, int* error,
                        double* /*dparm*/) {
  try {
    if (*phase <= 0) {  // -1: everything, 0: the factors; this solver keeps them together
      release(pt);
      *error = kOk;
      return;
    }
    if (*mtype != kSymmetricIndefinite) {
      *error = kInconsistentInput;
      return;
    }
    const int first = *phase / 10, last = *phase % 10;
    if (first < 1 || last > 3 || first > last) {
      *error = kInconsistentInput;
      return;
    }
    if (handle_of(pt) == nullptr) handle_of(pt) = new Handle;
    Handle& h = *handle_of(pt);
    int rc = kOk;
    if (first <= 1) rc = analyse(h, *n, ia, ja);
    if (rc == kOk && first <= 2 && last >= 2) rc = factorise(h, a, iparm);
    if (rc == kOk && last >= 3) rc = solve(h, *nrhs, b, x, iparm);
    *error = rc;
  } catch (const std::bad_alloc&) {
    *error = kNoMemory;
  } catch (const std::exception&) {
    *error = kInconsistentInput;
  }
}

DUO_EXPORT int duo_kkt_ldlt_abi_version() { return kKktLdltAbiVersion; }

}  // extern "C"
