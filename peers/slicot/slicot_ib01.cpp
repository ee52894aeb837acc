#include "peers/slicot/slicot_ib01.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <stdexcept>

#include "reference/ident/detail/stopwatch.hpp"
#include "reference/ident/experiment_checks.hpp"

// SLICOT 5.0 entry points (gfortran: every argument by reference, INTEGER = int, LOGICAL = int,
// then one hidden size_t length per CHARACTER argument, in order). Argument lists from the
// routines' own documentation (IB01AD.f, IB01BD.f, IB01CD.f).
extern "C" {
void ib01ad_(const char* meth,
             const char* alg,
             const char* jobd,
             const char* batch,
             const char* conct,
             const char* ctrl,
             const int* nobr,
             const int* m,
             const int* l,
             const int* nsmp,
             const double* u,
             const int* ldu,
             const double* y,
             const int* ldy,
             int* n,
             double* r,
             const int* ldr,
             double* sv,
             const double* rcond,
             const double* tol,
             int* iwork,
             double* dwork,
             const int* ldwork,
             int* iwarn,
             int* info,
             std::size_t,
             std::size_t,
             std::size_t,
             std::size_t,
             std::size_t,
             std::size_t);
void ib01bd_(const char* meth,
             const char* job,
             const char* jobck,
             const int* nobr,
             const int* n,
             const int* m,
             const int* l,
             const int* nsmpl,
             double* r,
             const int* ldr,
             double* a,
             const int* lda,
             double* c,
             const int* ldc,
             double* b,
             const int* ldb,
             double* d,
             const int* ldd,
             double* q,
             const int* ldq,
             double* ry,
             const int* ldry,
             double* s,
             const int* lds,
             double* k,
             const int* ldk,
             const double* tol,
             int* iwork,
             double* dwork,
             const int* ldwork,
             int* bwork,
             int* iwarn,
             int* info,
             std::size_t,
             std::size_t,
             std::size_t);
void ib01cd_(const char* jobx0,
             const char* comuse,
             const char* job,
             const int* n,
             const int* m,
             const int* l,
             const int* nsmp,
             const double* a,
             const int* lda,
             const double* b,
             const int* ldb,
             const double* c,
             const int* ldc,
             const double* d,
             const int* ldd,
             double* u,
             const int* ldu,
             const double* y,
             const int* ldy,
             double* x0,
             double* v,
             const int* ldv,
             const double* tol,
             int* iwork,
             double* dwork,
             const int* ldwork,
             int* iwarn,
             int* info,
             std::size_t,
             std::size_t,
             std::size_t);

/// Replaces LAPACK's XERBLA for every process that links this library: the reference one may STOP
/// the program, this one prints the routine and argument and returns, so that the caller sees INFO
/// < 0 (SLICOT and LAPACK routines return right after calling XERBLA).
void xerbla_(const char* name, const int* info, std::size_t length) {
  std::fprintf(stderr,
               "xerbla: %.*s: parameter %d has an illegal value\n",
               static_cast<int>(length),
               name,
               *info);
}
}

namespace locoid::slicot {
namespace {

int to_int(Eigen::Index v) { return static_cast<int>(v); }

// Column-major N x channels copy (SLICOT's layout: one column per channel); at least 1 x 1 so
// that a pointer and LD >= 1 exist for m = 0.
Eigen::MatrixXd samples_by_channels(const Eigen::MatrixXd& x) {
  if (x.rows() == 0) return Eigen::MatrixXd::Zero(std::max<Eigen::Index>(x.cols(), 1), 1);
  return x.transpose();
}

std::string failure(const char* routine, int info) {
  return std::string(routine) + " returned INFO = " + std::to_string(info);
}

// IB01BD's minimum LDWORK for JOB = A, JOBCK = N as its code checks it (the 5.0 docs' formulas
// differ from the code for some METH/JOBCK pairs: notes/SLICOT.md 3). LDUNN = (l s - l) n.
int ib01bd_min_workspace(SlicotMethod method, int n, int m, int l, int s) {
  const bool moesp = method == SlicotMethod::kMoesp, n4sid = method == SlicotMethod::kN4sid;
  const int ls = l * s, ms = m * s, ldunn = (ls - l) * n, nn = n * n, npl = n + l;
  const int id = n4sid ? n : 0;
  int minwrk = ldunn + 4 * n;
  if (!n4sid) minwrk = std::max({minwrk, 2 * ldunn + 2 * n, ldunn + nn + 7 * n});  // A and C
  int iaw = 0;
  if (m > 0 || !moesp) {
    minwrk = std::max(minwrk, 2 * ldunn + nn + id + 7 * n);
    if (moesp)
      minwrk = std::max(
          {minwrk, ldunn + n + 6 * ms, ldunn + n + std::max(l + ms, ls + std::max(3 * ls, m))});
  } else if (!n4sid) {
    iaw = n + nn;
  }
  if (!moesp) {  // N4SID's B, D (and A, C for METH = N) keep an l s x n block in front
    minwrk = std::max({minwrk,
                       ldunn + iaw + 2 * n + std::max(5 * n, ls + 2 * ms + l),
                       id + 4 * (ms + n),
                       id + ms + n + npl});
    if (m > 0)
      minwrk = std::max(minwrk, ms * npl * (m * npl + 1) + std::max(npl * npl, 4 * m * npl + 1));
    minwrk += ls * n;
  }
  return minwrk;
}

}  // namespace

SlicotResult slicot_ib01(std::span<const Experiment> experiments,
                         Eigen::Index n_in,
                         Eigen::Index s_in,
                         SlicotAlgorithm algorithm,
                         SlicotMethod method) {
  check_experiments(experiments, "slicot_ib01");
  if (!(s_in >= 2 && n_in >= 0 && n_in < s_in))
    throw std::invalid_argument(
        "slicot_ib01: expected s >= 2 and 0 <= n < s, got n = " + std::to_string(n_in) +
        ", s = " + std::to_string(s_in) + " (hint: IB01BD needs more block rows than states)");
  SlicotResult out;
  detail::Stopwatch clock;
  const int m = to_int(experiments.front().u.rows()), l = to_int(experiments.front().y.rows());
  const int s = to_int(s_in);
  const int nr = 2 * (m + l) * s;
  const int ldr = std::max(nr, 3 * m * s);
  Eigen::Index longest = 0, total = 0;
  for (const Experiment& e : experiments) {
    longest = std::max(longest, e.samples());
    total += e.samples();
  }
  // ALG = Q: (NS + 2) NR is SLICOT's recommendation; 130 NR more lets DGEQRF run blocked
  // (../shared/notes/SLICOT.md 3). Far above every ALG = C minimum as well.
  const int ns = to_int(longest) - 2 * s + 1;
  const int ldwork_a = std::max((ns + 2) * nr + 130 * nr, 6 * (m + l) * s);
  std::vector<double> dwork(static_cast<std::size_t>(ldwork_a));  // kept across all batches
  std::vector<int> iwork(static_cast<std::size_t>((m + l) * s + 3));
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(ldr, nr);
  Eigen::VectorXd sv(l * s);
  // TOL = -1: with the order left to IB01AD it takes the largest log10 gap
  // (../shared/notes/SLICOT.md 7).
  const double rcond = 0, tol = 0, tol_order = n_in == 0 ? -1.0 : 0.0;
  const char alg = algorithm == SlicotAlgorithm::kQr ? 'Q' : 'C';
  // IB01AD's METH and JOBD for IB01BD's METH: JOBD = M keeps R_1c, R_2c for MOESP's B and D; the
  // combined method takes B and D from the N4SID blocks, which JOBD = N leaves in R.
  const char meth_a = method == SlicotMethod::kN4sid ? 'N' : 'M';
  const char jobd = method == SlicotMethod::kMoesp ? 'M' : 'N';
  const char meth_b = *to_string(method);
  int n_estimated = 0, iwarn = 0, info = 0;
  const std::size_t count = experiments.size();
  for (std::size_t j = 0; j < count; ++j) {
    const char batch = count == 1 ? 'O' : j == 0 ? 'F' : j + 1 == count ? 'L' : 'I';
    const Eigen::MatrixXd U = samples_by_channels(experiments[j].u);
    const Eigen::MatrixXd Y = experiments[j].y.transpose();
    const int nsmp = to_int(Y.rows()), ldu = to_int(U.rows()), ldy = nsmp;
    ib01ad_(&meth_a,
            &alg,
            &jobd,
            &batch,
            "N",
            "N",
            &s,
            &m,
            &l,
            &nsmp,
            U.data(),
            &ldu,
            Y.data(),
            &ldy,
            &n_estimated,
            R.data(),
            &ldr,
            sv.data(),
            &rcond,
            &tol_order,
            iwork.data(),
            dwork.data(),
            &ldwork_a,
            &iwarn,
            &info,
            1,
            1,
            1,
            1,
            1,
            1);
    if (info != 0) {
      out.info = info;
      out.message = failure("IB01AD", info) + " at experiment " + std::to_string(j) +
                    (info == 1 ? " (the fast algorithm failed; redo with ALG = Q)" : "");
      out.rfactor_seconds = clock.lap();
      return out;
    }
  }
  out.rfactor_seconds = clock.lap();
  out.singular_values = sv;
  const int n = n_in == 0 ? n_estimated : to_int(n_in);
  out.order = n;
  if (n <= 0 || n >= s) {
    out.info = kUnusableOrder;
    out.message = "IB01AD estimated order n = " + std::to_string(n) +
                  ", but IB01BD needs 0 < n < s = " + std::to_string(s) + " (hint: give the order)";
    return out;
  }

  // IB01BD, JOB = A, JOBCK = N: twice the minimum and 64 NR more ("should be larger" for good
  // performance).
  const int nsmpl = to_int(total);
  int ldwork_b = 2 * ib01bd_min_workspace(method, n, m, l, s) + 64 * nr;
  std::vector<double> dwork_b(static_cast<std::size_t>(ldwork_b));
  std::vector<int> iwork_b(static_cast<std::size_t>(std::max({l * s, m * s + n, m * (n + l)}) + n));
  int bwork = 0, one = 1;
  double dummy = 0;
  Eigen::MatrixXd A(n, n), C(l, n), B = Eigen::MatrixXd::Zero(n, std::max(m, 1)),
                                    D = Eigen::MatrixXd::Zero(l, std::max(m, 1));
  const int lda = n, ldc = l, ldb = n, ldd = l;
  ib01bd_(&meth_b,
          "A",
          "N",
          &s,
          &n,
          &m,
          &l,
          &nsmpl,
          R.data(),
          &ldr,
          A.data(),
          &lda,
          C.data(),
          &ldc,
          B.data(),
          &ldb,
          D.data(),
          &ldd,
          &dummy,
          &one,
          &dummy,
          &one,
          &dummy,
          &one,
          &dummy,
          &one,
          &tol,
          iwork_b.data(),
          dwork_b.data(),
          &ldwork_b,
          &bwork,
          &iwarn,
          &info,
          1,
          1,
          1);
  out.system_seconds = clock.lap();
  if (info != 0) {
    out.info = info;
    out.message = failure("IB01BD", info);
    return out;
  }
  out.model = {A, B.leftCols(m), C, D.leftCols(m)};

  // IB01CD per experiment: x0 with the identified (A, B, C, D) (COMUSE = U; N for m = 0).
  Eigen::MatrixXd V(n, n);
  Eigen::VectorXd x0(n);
  std::vector<int> iwork_c(static_cast<std::size_t>(n));
  for (std::size_t j = 0; j < count; ++j) {
    Eigen::MatrixXd U = samples_by_channels(experiments[j].u);
    const Eigen::MatrixXd Y = experiments[j].y.transpose();
    const int nsmp = to_int(Y.rows()), ldu = to_int(U.rows()), ldy = nsmp;
    const int ldw2 = nsmp * l * (n + 1) + 2 * n + std::max(2 * n * n, 4 * n);
    const int ldw3 = n * (n + 1) + 2 * n + std::max(n * l * (n + 1) + 2 * n * n + l * n, 4 * n);
    int ldwork_c = 2 + n * (n + m + l) + std::max({5 * n, 2, ldw2, ldw3});
    std::vector<double> dwork_c(static_cast<std::size_t>(ldwork_c));
    const char* comuse = m > 0 ? "U" : "N";
    ib01cd_("X",
            comuse,
            "D",
            &n,
            &m,
            &l,
            &nsmp,
            A.data(),
            &lda,
            B.data(),
            &ldb,
            C.data(),
            &ldc,
            D.data(),
            &ldd,
            U.data(),
            &ldu,
            Y.data(),
            &ldy,
            x0.data(),
            V.data(),
            &lda,
            &tol,
            iwork_c.data(),
            dwork_c.data(),
            &ldwork_c,
            &iwarn,
            &info,
            1,
            1,
            1);
    if (info != 0) {
      out.info = info;
      out.message = failure("IB01CD", info) + " at experiment " + std::to_string(j);
      out.x0_seconds = clock.lap();
      return out;
    }
    out.x0.push_back(x0);
  }
  out.x0_seconds = clock.lap();
  return out;
}

}  // namespace locoid::slicot
