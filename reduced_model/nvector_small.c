/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "nvector_small.h"

#include <math.h>

#define DATA(v) NV_DATA_S(v)
#define LEN(v) NV_LENGTH_S(v)

/* The reduced model's state has four elements. A constant trip count lets the
 * compiler unroll the loop and drop its run-time length and overlap checks,
 * which for four elements cost more than the arithmetic. */
enum { STATE_N = 4 };
/* The largest state the kernels take: preset links at 64 links (2 (K + 1)),
 * LP_REDUCED_MAXSTATE. Beyond a handful the library's kernels still lose to
 * these: its fused linear combination spends some twenty instructions per
 * multiply-add on an 18-number state (preset links at K = 8). */
enum { SMALL_MAX = 130 };
#define FOR_EACH(i, n, stmt)                                                                       \
  do {                                                                                             \
    if ((n) == STATE_N) {                                                                          \
      for (sunindextype i = 0; i < STATE_N; i++)                                                   \
        stmt;                                                                                      \
    } else {                                                                                       \
      for (sunindextype i = 0, n_ = (n); i < n_; i++)                                              \
        stmt;                                                                                      \
    }                                                                                              \
  } while (0)

static void linear_sum(realtype a, N_Vector x, realtype b, N_Vector y, N_Vector z) {
  const realtype *xd = DATA(x), *yd = DATA(y);
  realtype *zd = DATA(z);
  FOR_EACH(i, LEN(x), zd[i] = a * xd[i] + b * yd[i]);
}

static void constant(realtype c, N_Vector z) {
  realtype *zd = DATA(z);
  FOR_EACH(i, LEN(z), zd[i] = c);
}

static void prod(N_Vector x, N_Vector y, N_Vector z) {
  const realtype *xd = DATA(x), *yd = DATA(y);
  realtype *zd = DATA(z);
  FOR_EACH(i, LEN(x), zd[i] = xd[i] * yd[i]);
}

static void divide(N_Vector x, N_Vector y, N_Vector z) {
  const realtype *xd = DATA(x), *yd = DATA(y);
  realtype *zd = DATA(z);
  FOR_EACH(i, LEN(x), zd[i] = xd[i] / yd[i]);
}

static void scale(realtype c, N_Vector x, N_Vector z) {
  const realtype *xd = DATA(x);
  realtype *zd = DATA(z);
  FOR_EACH(i, LEN(x), zd[i] = c * xd[i]);
}

static void absolute(N_Vector x, N_Vector z) {
  const realtype *xd = DATA(x);
  realtype *zd = DATA(z);
  FOR_EACH(i, LEN(x), zd[i] = fabs(xd[i]));
}

static void inverse(N_Vector x, N_Vector z) {
  const realtype *xd = DATA(x);
  realtype *zd = DATA(z);
  FOR_EACH(i, LEN(x), zd[i] = 1.0 / xd[i]);
}

static void add_const(N_Vector x, realtype b, N_Vector z) {
  const realtype *xd = DATA(x);
  realtype *zd = DATA(z);
  FOR_EACH(i, LEN(x), zd[i] = xd[i] + b);
}

static realtype wsqr_sum(N_Vector x, N_Vector w) {
  const realtype *xd = DATA(x), *wd = DATA(w);
  realtype s = 0;
  FOR_EACH(i, LEN(x), s += (xd[i] * wd[i]) * (xd[i] * wd[i]));
  return s;
}

static realtype wrms_norm(N_Vector x, N_Vector w) {
  return sqrt(wsqr_sum(x, w) / (realtype)LEN(x));
}

static realtype max_norm(N_Vector x) {
  const realtype *xd = DATA(x);
  realtype m = 0;
  FOR_EACH(i, LEN(x), m = fmax(m, fabs(xd[i])));
  return m;
}

static int linear_combination(int nv, realtype *c, N_Vector *x, N_Vector z) {
  sunindextype n = LEN(z);
  realtype *zd = DATA(z);
  realtype acc[SMALL_MAX];
  if (n > SMALL_MAX) /* not a small vector after all: the library's own kernel */
    return N_VLinearCombination_Serial(nv, c, x, z);
  const realtype *x0 = DATA(x[0]);
  FOR_EACH(i, n, acc[i] = c[0] * x0[i]);
  for (int k = 1; k < nv; k++) {
    const realtype *xd = DATA(x[k]);
    FOR_EACH(i, n, acc[i] += c[k] * xd[i]);
  }
  FOR_EACH(i, n, zd[i] = acc[i]);
  return 0;
}

static int scale_add_multi(int nv, realtype *a, N_Vector x, N_Vector *y, N_Vector *z) {
  const realtype *xd = DATA(x);
  sunindextype n = LEN(x);
  for (int k = 0; k < nv; k++) {
    const realtype *yd = DATA(y[k]);
    realtype *zd = DATA(z[k]);
    FOR_EACH(i, n, zd[i] = a[k] * xd[i] + yd[i]);
  }
  return 0;
}

void lp_nvector_small_install(N_Vector v) {
  if (LEN(v) > SMALL_MAX)
    return;
  N_Vector_Ops o = v->ops;
  o->nvlinearsum = linear_sum;
  o->nvconst = constant;
  o->nvprod = prod;
  o->nvdiv = divide;
  o->nvscale = scale;
  o->nvabs = absolute;
  o->nvinv = inverse;
  o->nvaddconst = add_const;
  o->nvwrmsnorm = wrms_norm;
  o->nvwsqrsumlocal = wsqr_sum;
  o->nvmaxnorm = max_norm;
  o->nvlinearcombination = linear_combination;
  o->nvscaleaddmulti = scale_add_multi;
}
