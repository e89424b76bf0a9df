/* The base layer of fretwear's internals: messages, the one node-count
 * limit, root bracketing and the LAPACK routines. Every other internal
 * header builds on this one; it includes only the public header.
 *
 * Internally everything is in the paper's dimensionless units (6.1) with the
 * corrections listed in docs/internals.md (s-bar = s/(mu R), k_t-bar =
 * pi E* / (2 k_t)), further rescaled by the closed-form initial half-width
 * a(0) so that lengths and pressures are O(1) in the linear systems:
 * x = a0 X, p = a0 P, w = a0^2 W, s = a0^2 S, K_w -> K_w a0, kappa -> kappa
 * a0, k_t -> k_t a0 (the equations (6.2)-(6.5) keep their form). The API
 * converts on the way in and out. */
#ifndef FW_BASE_H
#define FW_BASE_H

#include <stddef.h>
#include <gsl/gsl_math.h> /* M_PI under strict C99 */
#include "fretwear.h"

#define FW_MSG_LEN 256

/* The largest number of mesh elements (FW_NODES' upper bound; the
 * mesh-error companion needs 2n of them). */
#define FW_NODES_MAX 4000
#define FW_NODES_MIN 16 /* the smallest (FW_NODES' lower bound) */

/* v in the fewest significant digits that read back as v (0.6, not
 * 0.59999999999999998), into buf; returns buf. For messages. */
const char *fw_shortest(double v, char buf[32]);

/* Format a message into buf (FW_MSG_LEN bytes) and return status. */
int fw_error(char *buf, int status, const char *fmt, ...)
#ifdef __GNUC__
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* Root of f in [lo, hi] (f(lo), f(hi) finite, of opposite sign, checked);
 * what names the equation in messages. */
int fw_root_bracketed(double (*f)(double, void *), void *par, double lo,
                      double hi, double *root, const char *what, char *msg);

/* LAPACK and BLAS, as LAPACK's own lapack.h declares them for gfortran-built libraries
 * (LAPACK_FORTRAN_STRLEN_END): a character argument is followed by its
 * length, a size_t passed after the last argument. */
void dgesv_(const int *n, const int *nrhs, double *a, const int *lda,
            int *ipiv, double *b, const int *ldb, int *info);
void dgetrs_(const char *trans, const int *n, const int *nrhs,
             const double *a, const int *lda, const int *ipiv, double *b,
             const int *ldb, int *info, size_t trans_len);
void dgetrf_(const int *m, const int *n, double *a, const int *lda,
             int *ipiv, int *info);
void dgetri_(const int *n, double *a, const int *lda, const int *ipiv,
             double *work, const int *lwork, int *info);
/* BLAS: y = alpha A x + beta y (A m x n, column-major). */
void dgemv_(const char *trans, const int *m, const int *n,
            const double *alpha, const double *a, const int *lda,
            const double *x, const int *incx, const double *beta, double *y,
            const int *incy, size_t trans_len);
/* BLAS: C = alpha A B + beta C (column-major; transa, transb "N"/"T"). */
void dgemm_(const char *transa, const char *transb, const int *m,
            const int *n, const int *k, const double *alpha, const double *a,
            const int *lda, const double *b, const int *ldb, const double *beta,
            double *c, const int *ldc, size_t transa_len, size_t transb_len);

#endif
