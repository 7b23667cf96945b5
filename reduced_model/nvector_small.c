#include "nvector_small.h"

#include <math.h>

#define DATA(v) NV_DATA_S(v)
#define LEN(v) NV_LENGTH_S(v)

static void linear_sum(realtype a, N_Vector x, realtype b, N_Vector y, N_Vector z) {
  const realtype *xd = DATA(x), *yd = DATA(y);
  realtype *zd = DATA(z);
  for (sunindextype i = 0, n = LEN(x); i < n; i++)
    zd[i] = a * xd[i] + b * yd[i];
}

static void constant(realtype c, N_Vector z) {
  realtype *zd = DATA(z);
  for (sunindextype i = 0, n = LEN(z); i < n; i++)
    zd[i] = c;
}

static void prod(N_Vector x, N_Vector y, N_Vector z) {
  const realtype *xd = DATA(x), *yd = DATA(y);
  realtype *zd = DATA(z);
  for (sunindextype i = 0, n = LEN(x); i < n; i++)
    zd[i] = xd[i] * yd[i];
}

static void divide(N_Vector x, N_Vector y, N_Vector z) {
  const realtype *xd = DATA(x), *yd = DATA(y);
  realtype *zd = DATA(z);
  for (sunindextype i = 0, n = LEN(x); i < n; i++)
    zd[i] = xd[i] / yd[i];
}

static void scale(realtype c, N_Vector x, N_Vector z) {
  const realtype *xd = DATA(x);
  realtype *zd = DATA(z);
  for (sunindextype i = 0, n = LEN(x); i < n; i++)
    zd[i] = c * xd[i];
}

static void absolute(N_Vector x, N_Vector z) {
  const realtype *xd = DATA(x);
  realtype *zd = DATA(z);
  for (sunindextype i = 0, n = LEN(x); i < n; i++)
    zd[i] = fabs(xd[i]);
}

static void inverse(N_Vector x, N_Vector z) {
  const realtype *xd = DATA(x);
  realtype *zd = DATA(z);
  for (sunindextype i = 0, n = LEN(x); i < n; i++)
    zd[i] = 1.0 / xd[i];
}

static void add_const(N_Vector x, realtype b, N_Vector z) {
  const realtype *xd = DATA(x);
  realtype *zd = DATA(z);
  for (sunindextype i = 0, n = LEN(x); i < n; i++)
    zd[i] = xd[i] + b;
}

static realtype wsqr_sum(N_Vector x, N_Vector w) {
  const realtype *xd = DATA(x), *wd = DATA(w);
  realtype s = 0;
  for (sunindextype i = 0, n = LEN(x); i < n; i++) {
    realtype p = xd[i] * wd[i];
    s += p * p;
  }
  return s;
}

static realtype wrms_norm(N_Vector x, N_Vector w) {
  return sqrt(wsqr_sum(x, w) / (realtype)LEN(x));
}

static realtype max_norm(N_Vector x) {
  const realtype *xd = DATA(x);
  realtype m = 0;
  for (sunindextype i = 0, n = LEN(x); i < n; i++)
    m = fmax(m, fabs(xd[i]));
  return m;
}

static int linear_combination(int nv, realtype *c, N_Vector *x, N_Vector z) {
  sunindextype n = LEN(z);
  realtype *zd = DATA(z);
  realtype acc[16];
  if (n > 16) /* not a small vector after all: the library's own kernel */
    return N_VLinearCombination_Serial(nv, c, x, z);
  for (sunindextype i = 0; i < n; i++)
    acc[i] = c[0] * DATA(x[0])[i];
  for (int k = 1; k < nv; k++) {
    const realtype *xd = DATA(x[k]);
    for (sunindextype i = 0; i < n; i++)
      acc[i] += c[k] * xd[i];
  }
  for (sunindextype i = 0; i < n; i++)
    zd[i] = acc[i];
  return 0;
}

static int scale_add_multi(int nv, realtype *a, N_Vector x, N_Vector *y, N_Vector *z) {
  const realtype *xd = DATA(x);
  sunindextype n = LEN(x);
  for (int k = 0; k < nv; k++) {
    const realtype *yd = DATA(y[k]);
    realtype *zd = DATA(z[k]);
    for (sunindextype i = 0; i < n; i++)
      zd[i] = a[k] * xd[i] + yd[i];
  }
  return 0;
}

void lp_nvector_small_install(N_Vector v) {
  if (LEN(v) > 16)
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
