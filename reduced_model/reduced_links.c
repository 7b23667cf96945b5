/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Preset links: the free light-side string as K rigid links that share the
 * free length l in fixed fractions (the nodes at (j / K)^2 of l) as the
 * string winds and unwinds; the wrap, the hanging side, the capstan and the events are the
 * massive preset's. docs/reduced_links.md derives what is computed here:
 *
 * Generalised coordinates phi_1..phi_K (the links' angles) and y; l = L +
 * (y - y0) - r (phi_1 - theta0), the wrap sigma = pi + phi_1. The kinetic
 * energy T = 1/2 x'^T M(q) x' of the whole string and both bobs, and V, give
 * Lagrange's equations; they are evaluated in Kane's form, the virtual power
 * of the material accelerations, with the one term the form needs at each
 * node between two links: material passes through the node (the nodes sit at
 * fixed fractions of l, not on the material) and turns there, which takes the
 * force lambda w^2 (e_{j+1} - e_j) at the flow speed w = (1 - W_j) l'.
 * Friction does no virtual work in the angles (turning a link at fixed y
 * moves no wrapped string), so the K angle equations are friction-free; the
 * y equation is the capstan of the heavy, moving string (reduced_massive.c)
 * with the tension at the tangent point T_r = -R_F, R_F the free side's part
 * of Lagrange's y equation.
 *
 * The free side's sums are written in the coordinates (phi, l), where each
 * link's Jacobian is a few vectors (Lambda_k, gamma_j below), and the
 * equations are solved there in O(K) (free_inertia: the mass matrix of a
 * serial chain in absolute angles is diagonal plus semiseparable), y'' from
 * l'' = y'' - r phi_1''. */
#include "reduced_links.h"

#include <math.h>
#include <string.h>

#include "reduced_massive.h"

int lp_links_default_count(double string_mass, double heavy_mass) {
  return heavy_mass > 0 && string_mass < LP_LINKS_STRAIGHT_BELOW * heavy_mass ? 1 : 8;
}

void lp_links_params_from(const lp_scenario *sc, lp_reduced_params *p) {
  lp_massive_params_from(sc, p);
  p->links = sc->reduced.links > 0
                 ? sc->reduced.links
                 : lp_links_default_count(p->lambda_string * p->string_length, p->M);
  p->links_atol = sc->reduced.links_atol > 0 ? sc->reduced.links_atol : sc->reduced.atol;
}

void lp_links_abs_tolerances(const lp_reduced_params *p, double atol, double *each) {
  const int K = p->links;
  each[LP_Y] = each[LP_Y_DOT] = atol;
  for (int k = 1; k <= K; k++)
    each[lp_links_angle(K, k)] = each[lp_links_rate(K, k)] = p->links_atol;
}

int lp_links_state_size(const lp_reduced_params *p) { return 2 * (p->links + 1); }

void lp_links_release_state(const lp_scenario *sc, const lp_reduced_params *p, double *s) {
  const int K = p->links;
  s[LP_Y] = sc->y0;
  s[LP_Y_DOT] = sc->y_dot0;
  for (int k = 1; k <= K; k++) {
    s[lp_links_angle(K, k)] = sc->theta0;
    s[lp_links_rate(K, k)] = sc->theta_dot0;
  }
}

typedef struct vec2 {
  double x, y;
} vec2;

static inline vec2 v2(double x, double y) { return (vec2){x, y}; }
static inline vec2 add(vec2 a, vec2 b) { return v2(a.x + b.x, a.y + b.y); }
static inline vec2 scaled(double c, vec2 a) { return v2(c * a.x, c * a.y); }
static inline vec2 axpy(vec2 acc, double c, vec2 a) { return v2(acc.x + c * a.x, acc.y + c * a.y); }
static inline double dot(vec2 a, vec2 b) { return a.x * b.x + a.y * b.y; }

/* The free side at one state: its geometry and the sums Lagrange's equations
 * need. Units: lengths m, rates 1/s; e along a link, t = de/dphi across it. */
typedef struct free_chain {
  int K;
  double l, l_dot;           /* free length, dl/dt */
  double len[LP_LINKS_MAX];  /* link j's length, w_j l */
  double frac[LP_LINKS_MAX]; /* w_j, the share of l link j holds */
  double flow[LP_LINKS_MAX]; /* 1 - W_j, W_j the share up to the start of link j: its material
                                slides out along it at flow[j] l' */
  vec2 e[LP_LINKS_MAX], t[LP_LINKS_MAX];
  double w[LP_LINKS_MAX]; /* the links' angular rates */
  /* Lambda_k: d(material velocity)/d(phi_k') of every point beyond link k
   * (a t_k, and the tangent point's own motion r e_1 for k = 1); gamma_j:
   * d(velocity)/dl' of link j's material; gamma_bob the light bob's. */
  vec2 lever[LP_LINKS_MAX], gamma[LP_LINKS_MAX], gamma_bob;
} free_chain;

/* The share of l each link holds: the nodes sit at W_j = (j / K)^2 of the
 * free length from the tangent point, so that the links are short where the
 * bend forms and the capstan grips. Equal links (W_j = j / K) converge as
 * 1 / K; these as 1 / K^2 (docs/reduced_links.md, "Convergence in K"). */
static void link_shares(int K, double *w) {
  for (int j = 0; j < K; j++)
    w[j] = (2.0 * j + 1.0) / ((double)K * K);
}

static void chain_of(const lp_reduced_params *p, const double *s, double y_dot, free_chain *c) {
  const int K = p->links;
  c->K = K;
  c->l = lp_free_length(p, s[LP_THETA], s[LP_Y]);
  c->l_dot = y_dot - p->r * s[LP_THETA_DOT];
  link_shares(K, c->frac);
  vec2 before = v2(0, 0); /* sum of w_i e_i over the links before j */
  double upto = 0;
  for (int k = 0; k < K; k++) {
    double phi = s[lp_links_angle(K, k + 1)];
    c->len[k] = c->frac[k] * c->l;
    c->flow[k] = 1.0 - upto;
    c->e[k] = v2(sin(phi), -cos(phi));
    c->t[k] = v2(cos(phi), sin(phi));
    c->w[k] = s[lp_links_rate(K, k + 1)];
    c->lever[k] = scaled(c->len[k], c->t[k]);
    c->gamma[k] = axpy(before, c->flow[k], c->e[k]);
    before = axpy(before, c->frac[k], c->e[k]);
    upto += c->frac[k];
  }
  c->lever[0] = axpy(c->lever[0], p->r, c->e[0]);
  c->gamma_bob = before;
}

/* Lagrange's equations of the free side in the coordinates (phi_1..phi_K, l):
 * the velocity terms h and the generalised gravity force grav (index K is
 * l's); the mass matrix is free_inertia's, below. */
typedef struct free_terms {
  double h[LP_LINKS_MAX + 1], grav[LP_LINKS_MAX + 1];
} free_terms;

/* The mass matrix written out, mass[i][j] (i, j <= K, K the index of l): the
 * kinetic energy's, for lp_links_energy. The equations of motion use the
 * same matrix in its structured form (free_inertia), so that the energy's
 * constancy checks the one against the other. */
typedef struct free_mass {
  double mass[LP_LINKS_MAX + 1][LP_LINKS_MAX + 1];
} free_mass;

static void mass_matrix(const lp_reduced_params *p, const free_chain *c, free_mass *f) {
  const int K = c->K;
  const double lam = p->lambda_string, m = p->m, r = p->r;
  /* beyond the link k: the string's mass and its sum of a_j gamma_j */
  vec2 beyond[LP_LINKS_MAX];
  double mass_beyond[LP_LINKS_MAX];
  vec2 acc = v2(0, 0);
  double macc = 0;
  for (int k = K - 1; k >= 0; k--) {
    beyond[k] = acc;
    mass_beyond[k] = macc;
    acc = axpy(acc, c->len[k], c->gamma[k]);
    macc += lam * c->len[k];
  }
  double gg = 0;
  for (int q = 0; q < K; q++) {
    double a = c->len[q];
    for (int pp = 0; pp <= q; pp++) {
      double v = (mass_beyond[q] + m) * dot(c->lever[pp], c->lever[q]);
      if (pp < q)
        v += lam * 0.5 * a * a * dot(c->lever[pp], c->t[q]);
      else
        v += lam * a * a * a / 3 + (q == 0 ? lam * a * r * r : 0);
      f->mass[pp][q] = f->mass[q][pp] = v;
    }
    double v = lam * (dot(c->lever[q], beyond[q]) + 0.5 * a * a * dot(c->t[q], c->gamma[q])) +
               m * dot(c->lever[q], c->gamma_bob);
    if (q == 0)
      v += lam * a * r;
    f->mass[q][K] = f->mass[K][q] = v;
    gg += a * dot(c->gamma[q], c->gamma[q]);
  }
  f->mass[K][K] = lam * gg + m * dot(c->gamma_bob, c->gamma_bob);
}

/* The velocity terms, Kane's form: each coordinate's Jacobian against the
 * material accelerations at zero generalised accelerations, plus the turning
 * of the material flow at the nodes between links. */
static void velocity_terms(const lp_reduced_params *p, const free_chain *c, free_terms *f) {
  const int K = c->K;
  const double lam = p->lambda_string, m = p->m, r = p->r, ld = c->l_dot;
  vec2 link_int[LP_LINKS_MAX], link_mom[LP_LINKS_MAX]; /* Int a dxi, Int xi a dxi over link j */
  vec2 base = scaled(r * c->w[0] * c->w[0], c->t[0]);  /* the tangent point's centripetal part */
  for (int j = 0; j < K; j++) {
    double wj = c->w[j], a = c->len[j];
    /* at the start of link j: the nodes before it, then the Coriolis term of
     * the material sliding out along it */
    vec2 cj = axpy(base, 2 * c->flow[j] * ld * wj, c->t[j]);
    vec2 centripetal = scaled(wj * wj, c->e[j]);
    link_int[j] = axpy(scaled(a, cj), -0.5 * a * a, centripetal);
    link_mom[j] = axpy(scaled(0.5 * a * a, cj), -a * a * a / 3, centripetal);
    base = axpy(axpy(base, 2 * ld * c->frac[j] * wj, c->t[j]), -a * wj * wj, c->e[j]);
  }
  vec2 bob = base;
  /* the nodes' turning forces, lambda w^2 (e_{j+1} - e_j), w = (1 - W_{j+1}) l' */
  vec2 turn[LP_LINKS_MAX];
  for (int j = 0; j + 1 < K; j++) {
    double flow = c->flow[j + 1] * ld;
    turn[j] = scaled(lam * flow * flow, add(c->e[j + 1], scaled(-1, c->e[j])));
  }
  vec2 beyond = scaled(m, bob), turns = v2(0, 0);
  double hl = m * dot(c->gamma_bob, bob);
  for (int k = K - 1; k >= 0; k--) {
    if (k + 1 < K) {
      turns = add(turns, turn[k]);
      hl += dot(scaled(0.5, add(c->gamma[k], c->gamma[k + 1])), turn[k]);
    }
    double hk = dot(c->lever[k], add(beyond, turns)) + lam * dot(c->t[k], link_mom[k]);
    if (k == 0)
      hk += lam * r * dot(c->e[0], link_int[0]);
    f->h[k] = hk;
    hl += lam * dot(c->gamma[k], link_int[k]);
    beyond = axpy(beyond, lam, link_int[k]);
  }
  f->h[K] = hl;
}

static void gravity_terms(const lp_reduced_params *p, const free_chain *c, free_terms *f) {
  const int K = c->K;
  const double lam = p->lambda_string, m = p->m, g = p->g;
  vec2 sum_gamma = v2(0, 0);
  double mass_beyond = 0;
  for (int k = K - 1; k >= 0; k--) {
    double a = c->len[k];
    /* the weight's virtual power along (0, -g) */
    vec2 lever = axpy(scaled(mass_beyond + m, c->lever[k]), lam * 0.5 * a * a, c->t[k]);
    if (k == 0)
      lever = axpy(lever, lam * a * p->r, c->e[0]);
    f->grav[k] = -g * lever.y;
    sum_gamma = axpy(sum_gamma, a, c->gamma[k]);
    mass_beyond += lam * a;
  }
  f->grav[K] = -g * (lam * sum_gamma.y + m * c->gamma_bob.y);
}

/* The free side's mass matrix in (phi, l), held in the form its entries take
 * rather than as a table. For p < q, M_pq = Lambda_p . U_q with
 * U_q = (m_>q + m) Lambda_q + lambda a_q^2 / 2 t_q (everything beyond link q
 * moves with Lambda_q, link q's own string with xi t_q), and on the diagonal
 * M_qq = Lambda_q . U_q + D_q, D_q = -lambda a_q^3 / 6 (+ lambda a_1 r^2 for
 * q = 1): a diagonal-plus-semiseparable matrix of rank 2, the form every
 * serial chain's inertia takes in absolute angles. The l row is a border:
 * border[q] = M_ql, corner = M_ll. A linear system in it is solved in O(K)
 * by eliminating the links from the far end inwards, each step the inertia of
 * everything beyond link p as felt at its inner node (a symmetric 2 x 2
 * matrix: the articulated-body recursion of a planar chain), then a sweep out
 * from the rod; the l row by its Schur complement. mass_matrix above is the
 * same matrix written out, for the energy. */
typedef struct free_inertia {
  int K;
  vec2 lever[LP_LINKS_MAX], reach[LP_LINKS_MAX]; /* Lambda_q, U_q */
  double own[LP_LINKS_MAX];                      /* D_q */
  double border[LP_LINKS_MAX], corner;           /* M_ql, M_ll */
  /* the elimination: pivots s_p and couplings w_p (x_p = (b_p - Lambda_p . g) / s_p -
   * w_p . F / s_p), the border's solution A^-1 border and the l pivot */
  double pivot[LP_LINKS_MAX];
  vec2 couple[LP_LINKS_MAX];
  double border_solved[LP_LINKS_MAX], corner_pivot;
} free_inertia;

static void inertia_of(const lp_reduced_params *p, const free_chain *c, free_inertia *f) {
  const int K = c->K;
  const double lam = p->lambda_string, m = p->m, r = p->r;
  f->K = K;
  vec2 beyond = scaled(m, c->gamma_bob); /* lambda sum_{j>q} a_j gamma_j + m gamma_bob */
  double mass_beyond = 0, gg = 0;
  for (int q = K - 1; q >= 0; q--) {
    double a = c->len[q];
    f->lever[q] = c->lever[q];
    f->reach[q] = axpy(scaled(mass_beyond + m, c->lever[q]), lam * 0.5 * a * a, c->t[q]);
    f->own[q] = -lam * a * a * a / 6 + (q == 0 ? lam * a * r * r : 0);
    f->border[q] = dot(c->lever[q], beyond) + lam * 0.5 * a * a * dot(c->t[q], c->gamma[q]) +
                   (q == 0 ? lam * a * r : 0);
    beyond = axpy(beyond, lam * a, c->gamma[q]);
    mass_beyond += lam * a;
    gg += a * dot(c->gamma[q], c->gamma[q]);
  }
  f->corner = lam * gg + m * dot(c->gamma_bob, c->gamma_bob);
}

/* x = A^-1 b for the angle block A, from its elimination. */
static void solve_angles(const free_inertia *f, const double *b, double *x) {
  const int K = f->K;
  double alpha[LP_LINKS_MAX];
  vec2 g = v2(0, 0);
  for (int q = K - 1; q >= 0; q--) {
    alpha[q] = (b[q] - dot(f->lever[q], g)) / f->pivot[q];
    g = axpy(g, alpha[q], f->couple[q]);
  }
  vec2 F = v2(0, 0);
  for (int q = 0; q < K; q++) {
    x[q] = alpha[q] - dot(f->couple[q], F) / f->pivot[q];
    F = axpy(F, x[q], f->lever[q]);
  }
}

/* The elimination of the angle block and of the l row. 0, or -1 when a pivot
 * is not positive (the matrix of a kinetic energy is positive definite). */
static int factor_inertia(free_inertia *f) {
  const int K = f->K;
  double P[3] = {0, 0, 0}; /* the symmetric 2 x 2 inertia beyond: xx, xy, yy */
  for (int q = K - 1; q >= 0; q--) {
    vec2 L = f->lever[q];
    vec2 PL = v2(P[0] * L.x + P[1] * L.y, P[1] * L.x + P[2] * L.y);
    vec2 w = add(PL, f->reach[q]);
    double s = f->own[q] + dot(L, f->reach[q]) + dot(L, PL);
    if (!(s > 0))
      return -1;
    f->pivot[q] = s;
    f->couple[q] = w;
    P[0] -= w.x * w.x / s;
    P[1] -= w.x * w.y / s;
    P[2] -= w.y * w.y / s;
  }
  solve_angles(f, f->border, f->border_solved);
  double sigma = f->corner;
  for (int q = 0; q < K; q++)
    sigma -= f->border[q] * f->border_solved[q];
  if (!(sigma > 0))
    return -1;
  f->corner_pivot = sigma;
  return 0;
}

/* u = M^-1 v in (phi, l): v[0..K-1] the angles', v[K] l's. */
static void solve_free(const free_inertia *f, const double *v, double *u) {
  const int K = f->K;
  solve_angles(f, v, u);
  double ul = v[K];
  for (int q = 0; q < K; q++)
    ul -= f->border[q] * u[q];
  ul /= f->corner_pivot;
  for (int q = 0; q < K; q++)
    u[q] -= f->border_solved[q] * ul;
  u[K] = ul;
}

/* The accelerations of a mode: acc[0..K-1] the links' angular accelerations
 * (acc[0] phi_1''), acc[K] = y''; the tension at the tangent point. Solved in
 * (phi, l), where the heavy bob's y'' = w . u, w = (r, 0, .., 0, 1) (l'' =
 * y'' - r phi_1''), and the free side's pull at P is T_r = f_l - (M u)_l,
 * f = grav - h. While the heavy bob slides the capstan closes the system:
 *     H (y'' + g) = T_v = (T_r - lambda y'^2) E + lambda y'^2 - W y'' - lambda r g G,
 * E, W, G as reduced_massive.c, that is T_r = kappa y'' - s with
 *     kappa = (H + W) / E,  s = -(H g + lambda y'^2 (E - 1) + lambda r g G) / E,
 * or (M + kappa w w^T) u = f + s w: by Sherman-Morrison from M^-1 f and M^-1 w.
 * While it is stuck y'' = w . u = 0, T_r the constraint's multiplier:
 * M u + T_r w = f. In both, u = M^-1 f - T_r M^-1 w. */
static int solve_accelerations(const lp_reduced_params *p, lp_heavy_mode mode, const double *s,
                               double *acc, double *tension_light) {
  const int K = p->links;
  const int stuck = mode == LP_HEAVY_STUCK || p->heavy_fixed;
  const double y_dot = stuck ? 0.0 : s[LP_Y_DOT];
  free_chain c;
  free_terms f;
  free_inertia in;
  chain_of(p, s, y_dot, &c);
  velocity_terms(p, &c, &f);
  gravity_terms(p, &c, &f);
  inertia_of(p, &c, &in);
  if (factor_inertia(&in) != 0)
    return -1;
  double force[LP_LINKS_MAX + 1], w[LP_LINKS_MAX + 1] = {0};
  for (int i = 0; i <= K; i++)
    force[i] = f.grav[i] - f.h[i];
  w[0] = p->r;
  w[K] = 1;
  double a[LP_LINKS_MAX + 1], b[LP_LINKS_MAX + 1]; /* M^-1 f, M^-1 w */
  solve_free(&in, force, a);
  solve_free(&in, w, b);
  double wa = a[K] + p->r * a[0], wb = b[K] + p->r * b[0], tr, y_acc;
  if (stuck) {
    tr = wa / wb;
    y_acc = 0;
  } else {
    const double lam = p->lambda_string, g = p->g;
    double sigma = lp_wrap_angle(s[LP_THETA]);
    double H = p->M + lam * lp_massive_hanging_length(p, s[LP_THETA], c.l);
    double mu = lp_effective_mu(p, mode);
    double x = mu * sigma, e = exp(x);
    double kappa = (H + lam * p->r * sigma * lp_expm1_ratio(x)) / e;
    double sv = -(H * g + lam * y_dot * y_dot * expm1(x) +
                  lam * p->r * g * lp_massive_wrap_weight(mu, sigma)) /
                e;
    /* y'' = w . u with u = a + s b - kappa b (w . (a + s b)) / (1 + kappa w . b) */
    y_acc = (wa + sv * wb) / (1 + kappa * wb);
    tr = kappa * y_acc - sv;
  }
  /* u = a - tr b in both modes (M u = f - T_r w) */
  for (int q = 0; q < K; q++)
    acc[q] = a[q] - tr * b[q];
  acc[K] = y_acc;
  if (tension_light)
    *tension_light = tr;
  return 0;
}

/* accelerations with the run's memo of the last states solved (p->links_memo,
 * when the run loop gives one): the root functions ask for the tension at the
 * state the integrator has just evaluated the right-hand side at (Dormand-
 * Prince's last stage is its step's end), at an output time the root check,
 * the tracker and the row each ask at the same interpolated state, and while
 * the heavy bob is stuck the hold margins ask again. The solve is a pure
 * function of the state, the mode and the layer, so a kept solution is the
 * one a new solve would give, to the bit. */
static int accelerations(const lp_reduced_params *p, lp_heavy_mode mode, const double *s,
                         double *acc, double *tension_light) {
  lp_links_memo *memo = p->links_memo;
  const int K = p->links, n = lp_links_state_size(p);
  if (p->heavy_fixed)
    mode = LP_HEAVY_STUCK;
  for (int k = 0; memo && k < memo->count; k++) {
    const struct lp_links_solution *e = &memo->entry[k];
    if (e->mode == mode && e->layer == p->layer &&
        memcmp(e->state, s, (size_t)n * sizeof *s) == 0) {
      memcpy(acc, e->acc, (size_t)(K + 1) * sizeof *acc);
      if (tension_light)
        *tension_light = e->tension_light;
      return 0;
    }
  }
  double tr;
  if (solve_accelerations(p, mode, s, acc, &tr) != 0)
    return -1;
  if (tension_light)
    *tension_light = tr;
  if (memo) {
    struct lp_links_solution *e = &memo->entry[memo->next];
    e->mode = mode;
    e->layer = p->layer;
    memcpy(e->state, s, (size_t)n * sizeof *s);
    memcpy(e->acc, acc, (size_t)(K + 1) * sizeof *acc);
    e->tension_light = tr;
    memo->next = (memo->next + 1) % LP_LINKS_MEMO_SIZE;
    if (memo->count < LP_LINKS_MEMO_SIZE)
      memo->count++;
  }
  return 0;
}

double lp_links_heavy_accel(const lp_reduced_params *p, lp_heavy_mode mode, const double *s,
                            double *tension_light, double *tension_heavy) {
  if (p->heavy_fixed)
    mode = LP_HEAVY_STUCK;
  double acc[LP_LINKS_MAX + 1], tr = NAN;
  double a = accelerations(p, mode, s, acc, &tr) == 0 ? acc[p->links] : NAN;
  if (tension_light)
    *tension_light = tr;
  if (tension_heavy)
    *tension_heavy = p->heavy_fixed ? tr : p->M * (a + p->g);
  return a;
}

double lp_links_static_light_tension(const lp_reduced_params *p, const double *s) {
  double tr;
  lp_links_heavy_accel(p, LP_HEAVY_STUCK, s, &tr, NULL);
  return tr;
}

int lp_links_rhs(const lp_reduced_params *p, lp_heavy_mode mode, const double *s, double *ds) {
  if (p->heavy_fixed)
    mode = LP_HEAVY_STUCK;
  const int K = p->links, n = lp_links_state_size(p);
  double acc[LP_LINKS_MAX + 1];
  if (accelerations(p, mode, s, acc, NULL) != 0)
    return -1;
  for (int k = 1; k <= K; k++) {
    ds[lp_links_angle(K, k)] = s[lp_links_rate(K, k)];
    ds[lp_links_rate(K, k)] = acc[k - 1];
  }
  ds[LP_Y] = mode == LP_HEAVY_STUCK ? 0.0 : s[LP_Y_DOT];
  ds[LP_Y_DOT] = acc[K];
  for (int i = 0; i < n; i++)
    if (!isfinite(ds[i]))
      return -1;
  return 0;
}

/* The hanging side's weight against the rod's static grip (reduced_massive.c). */
static void hold_margins(const lp_reduced_params *p, const double *s, double mu_hold, double *down,
                         double *up) {
  lp_massive_hold_margins(p, s, lp_links_static_light_tension(p, s), mu_hold, down, up);
}

static lp_heavy_mode mode_from_rest(const lp_reduced_params *p, const double *s) {
  return lp_variant_mode_from_rest(&lp_variant_links, p, s);
}

double lp_links_energy(const lp_reduced_params *p, lp_heavy_mode mode, const double *s) {
  const int K = p->links;
  const double lam = p->lambda_string, g = p->g, r = p->r;
  double y_dot = mode == LP_HEAVY_STUCK || p->heavy_fixed ? 0.0 : s[LP_Y_DOT];
  free_chain c;
  free_mass f;
  chain_of(p, s, y_dot, &c);
  mass_matrix(p, &c, &f);
  double rate[LP_LINKS_MAX + 1]; /* in (phi, l): l' = y' - r phi_1' */
  for (int k = 0; k < K; k++)
    rate[k] = c.w[k];
  rate[K] = c.l_dot;
  double kinetic = 0;
  for (int i = 0; i <= K; i++)
    for (int j = 0; j <= K; j++)
      kinetic += 0.5 * rate[i] * f.mass[i][j] * rate[j];
  double sigma = lp_wrap_angle(s[LP_THETA]);
  double h = lp_massive_hanging_length(p, s[LP_THETA], c.l);
  kinetic += 0.5 * (p->M + lam * (h + r * sigma)) * y_dot * y_dot;
  /* heights: the tangent point at -r sin(phi_1), each link's centre of mass
   * half a link beyond its start */
  double node_y = -r * c.t[0].y, free_side = 0;
  for (int k = 0; k < K; k++) {
    free_side += lam * c.len[k] * (node_y + 0.5 * c.len[k] * c.e[k].y);
    node_y += c.len[k] * c.e[k].y;
  }
  free_side += p->m * node_y;
  double potential =
      -p->M * g * h - 0.5 * lam * g * h * h + lam * g * r * r * (1 - cos(sigma)) + g * free_side;
  return kinetic + potential;
}

void lp_links_nodes(const lp_reduced_params *p, const double *s, double *x, double *y) {
  const int K = p->links;
  double l = lp_free_length(p, s[LP_THETA], s[LP_Y]), w[LP_LINKS_MAX];
  link_shares(K, w);
  double px = -p->r * cos(s[LP_THETA]), py = -p->r * sin(s[LP_THETA]);
  x[0] = -px; /* DESIGN.md's frame mirrors the report's x */
  y[0] = py;
  for (int k = 1; k <= K; k++) {
    double phi = s[lp_links_angle(K, k)], a = w[k - 1] * l;
    px += a * sin(phi);
    py -= a * cos(phi);
    x[k] = -px;
    y[k] = py;
  }
}

void lp_links_chord(const lp_reduced_params *p, const double *s, double *theta, double *theta_dot) {
  const int K = p->links;
  double l = lp_free_length(p, s[LP_THETA], s[LP_Y]), w[LP_LINKS_MAX];
  link_shares(K, w);
  double l_dot = s[LP_Y_DOT] - p->r * s[LP_THETA_DOT];
  /* d = bob - P = a sum e_k, and its rate (the tangent point's motion along
   * e_1 is not the chord's) */
  double dx = 0, dy = 0, vx = 0, vy = 0;
  for (int k = 1; k <= K; k++) {
    double phi = s[lp_links_angle(K, k)], rate = s[lp_links_rate(K, k)];
    double sn = sin(phi), cs = cos(phi), a = w[k - 1] * l, a_dot = w[k - 1] * l_dot;
    dx += a * sn;
    dy -= a * cs;
    vx += a_dot * sn + a * rate * cs;
    vy += -a_dot * cs + a * rate * sn;
  }
  double phi1 = s[LP_THETA];
  /* the chord's angle from e_r(phi_1): atan2 of its components across and along */
  double along = dx * sin(phi1) - dy * cos(phi1), across = dx * cos(phi1) + dy * sin(phi1);
  *theta = phi1 + atan2(across, along);
  double d2 = dx * dx + dy * dy;
  /* e_r(theta) = (sin, -cos) = d / |d|: theta' = (d x d') / |d|^2 with x = (dx, dy) */
  *theta_dot = d2 > 0 ? (dx * vy - dy * vx) / d2 : s[LP_THETA_DOT];
}

static void light_bob(const lp_reduced_params *p, const double *s, double l, double *x, double *y,
                      double *theta, double *theta_dot) {
  (void)l;
  double nx[LP_LINKS_MAX + 1], ny[LP_LINKS_MAX + 1];
  lp_links_nodes(p, s, nx, ny);
  *x = nx[p->links];
  *y = ny[p->links];
  lp_links_chord(p, s, theta, theta_dot);
}

const lp_reduced_variant lp_variant_links = {
    "links",
    lp_links_params_from,
    lp_links_state_size,
    lp_links_release_state,
    lp_links_rhs,
    lp_links_heavy_accel,
    hold_margins,
    mode_from_rest,
    light_bob,
    lp_links_abs_tolerances,
    0,
};
