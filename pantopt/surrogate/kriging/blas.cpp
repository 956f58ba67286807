#include "pantopt/surrogate/kriging/blas.hpp"

#include <cstdlib>

#include "pantopt/core/error.hpp"

#ifdef PANTOPT_WITH_OPENBLAS
extern "C" {
void dpotrf_(const char* uplo, const int* n, double* a, const int* lda, int* info);
void dtrtri_(const char* uplo, const char* diag, const int* n, double* a, const int* lda,
             int* info);
void dlauum_(const char* uplo, const int* n, double* a, const int* lda, int* info);
void openblas_set_num_threads(int threads);
// cblas.h's values: CblasColMajor 102, CblasLeft 141, CblasLower 122, CblasNoTrans 111,
// CblasNonUnit 131 (declared here so that no BLAS header is needed at build time).
void cblas_dtrmm(int order, int side, int uplo, int trans, int diag, int m, int n, double alpha,
                 const double* a, int lda, double* b, int ldb);
}
#endif

namespace pantopt::surrogate::kriging {

namespace {

constexpr Eigen::Index kBlock = 64;

void invert_lower_eigen(Eigen::Ref<Eigen::MatrixXd> l) {
  const Eigen::Index n = l.rows();
  if (n <= kBlock) {
    Eigen::MatrixXd inverse = Eigen::MatrixXd::Identity(n, n);
    l.triangularView<Eigen::Lower>().solveInPlace(inverse);
    l.triangularView<Eigen::Lower>() = inverse;
    return;
  }
  const Eigen::Index n1 = n / 2, n2 = n - n1;
  auto a = l.topLeftCorner(n1, n1);
  auto b = l.bottomLeftCorner(n2, n1);
  auto c = l.bottomRightCorner(n2, n2);
  invert_lower_eigen(a);  // [A 0; B C]^-1 = [A^-1 0; -C^-1 B A^-1  C^-1]
  Eigen::MatrixXd product = b * a.triangularView<Eigen::Lower>();
  c.triangularView<Eigen::Lower>().solveInPlace(product);
  b = -product;
  invert_lower_eigen(c);
}

// Each block is overwritten only after its last use.
void lower_gram_eigen(Eigen::Ref<Eigen::MatrixXd> w) {
  const Eigen::Index n = w.rows();
  if (n <= kBlock) {
    const Eigen::MatrixXd lower = w.triangularView<Eigen::Lower>();
    w.triangularView<Eigen::Lower>() = lower.transpose() * lower;
    return;
  }
  const Eigen::Index n1 = n / 2, n2 = n - n1;
  auto w11 = w.topLeftCorner(n1, n1);
  auto w21 = w.bottomLeftCorner(n2, n1);
  auto w22 = w.bottomRightCorner(n2, n2);
  lower_gram_eigen(
      w11);  // [W11 0; W21 W22]' [W11 0; W21 W22] = [W11'W11 + W21'W21  .; W22'W21  W22'W22]
  w11.selfadjointView<Eigen::Lower>().rankUpdate(w21.transpose());
  w21 = w22.triangularView<Eigen::Lower>().transpose() * w21;  // Eigen evaluates via a temporary
  lower_gram_eigen(w22);
}

#ifdef PANTOPT_WITH_OPENBLAS
// OpenBLAS's LAPACK (C implementations: no hidden Fortran string lengths), multithreaded.
// OpenBLAS runs on one thread unless OPENBLAS_NUM_THREADS says otherwise: the likelihood starts
// and the pair loops already use both cores, and OpenBLAS's spinning threads were 5x slower than
// one thread on this shared 2-core machine under load (fit n = 1000, d = 3: 72 s against 13 s).
bool use_lapack(Eigen::Index n) {
  static const bool configured = [] {
    if (std::getenv("OPENBLAS_NUM_THREADS") == nullptr) openblas_set_num_threads(1);
    return true;
  }();
  (void)configured;
  return n >= kLapackMin;
}
int lapack_size(Eigen::Index n) { return static_cast<int>(n); }
#endif

}  // namespace

bool cholesky_lower(Eigen::MatrixXd& a) {
#ifdef PANTOPT_WITH_OPENBLAS
  if (use_lapack(a.rows())) {
    const int n = lapack_size(a.rows()), lda = lapack_size(a.outerStride());
    int info = 0;
    dpotrf_("L", &n, a.data(), &lda, &info);
    return info == 0;
  }
#endif
  Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>, Eigen::Lower> llt(a);
  return llt.info() == Eigen::Success;
}

void invert_lower(Eigen::Ref<Eigen::MatrixXd> l) {
#ifdef PANTOPT_WITH_OPENBLAS
  if (use_lapack(l.rows())) {
    const int n = lapack_size(l.rows()), lda = lapack_size(l.outerStride());
    int info = 0;
    dtrtri_("L", "N", &n, l.data(), &lda, &info);
    if (info != 0) throw Error("kriging: the Cholesky factor is singular (LAPACK dtrtri)");
    return;
  }
#endif
  invert_lower_eigen(l);
}

void lower_gram(Eigen::Ref<Eigen::MatrixXd> w) {
#ifdef PANTOPT_WITH_OPENBLAS
  if (use_lapack(w.rows())) {
    const int n = lapack_size(w.rows()), lda = lapack_size(w.outerStride());
    int info = 0;
    dlauum_("L", &n, w.data(), &lda, &info);
    return;
  }
#endif
  lower_gram_eigen(w);
}

void multiply_lower(const Eigen::MatrixXd& l, Eigen::Ref<Eigen::MatrixXd> b) {
#ifdef PANTOPT_WITH_OPENBLAS
  if (use_lapack(l.rows())) {
    cblas_dtrmm(102, 141, 122, 111, 131, lapack_size(b.rows()), lapack_size(b.cols()), 1.0,
                l.data(), lapack_size(l.outerStride()), b.data(), lapack_size(b.outerStride()));
    return;
  }
#endif
  b = l.triangularView<Eigen::Lower>() * b;
}

const char* linear_algebra() {
#ifdef PANTOPT_WITH_OPENBLAS
  return std::getenv("OPENBLAS_NUM_THREADS") == nullptr
             ? "OpenBLAS (dpotrf, dtrtri, dlauum, dtrmm; 1 thread) from n = 128, Eigen below"
             : "OpenBLAS (dpotrf, dtrtri, dlauum, dtrmm; OPENBLAS_NUM_THREADS) from n = 128, "
               "Eigen below";
#else
  return "Eigen";
#endif
}

}  // namespace pantopt::surrogate::kriging
