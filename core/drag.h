/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Quadratic air drag on the bobs and on the string: pure functions that both
 * models call. SI units: kg, m, s, N; densities kg/m^3.
 *
 * A sphere (a bob) of radius r moving at v through still air of density rho:
 *   F = -(1/2) rho Cd pi r^2 |v| v.
 * A cylinder (the string, diameter d) per unit length, on the velocity
 * component normal to its axis (the cross-flow, or independence, principle;
 * the axial component carries only skin friction, left out):
 *   f = -(1/2) rho Cd d |v_n| v_n.
 * Quadratic drag holds at Reynolds numbers of about 1e3 to 2e5 for the sphere
 * (Cd ~ 0.47) and 1e2 to 2e5 for the cylinder (Cd ~ 1.0-1.2): a 8 mm bob at
 * 1-10 m/s has Re ~ 1e3-1e4, the 1 mm string 70-700. */
#ifndef LP_DRAG_H
#define LP_DRAG_H

/* A bob's radius: `radius` where it is > 0, else that of a sphere of this mass
 * and density, (3 mass / (4 pi density))^(1/3). */
double lp_bob_radius(double mass, double radius, double density);

/* The sphere's drag constant k = (1/2) rho Cd pi r^2 (kg/m): F = -k |v| v. */
double lp_drag_sphere_k(double air_density, double cd, double radius);
/* F = -k |v| v. */
void lp_drag_sphere_force(double k, const double v[3], double f[3]);

/* The cylinder's drag constant per unit length c = (1/2) rho Cd d (kg/m^2). */
double lp_drag_cylinder_c(double air_density, double cd, double diameter);
/* Force on a straight piece of cylinder of this length, unit axis `axis`,
 * moving at v: -c length |v_n| v_n, v_n = v - (v . axis) axis. */
void lp_drag_cylinder_force(double c, double length, const double axis[3], const double v[3],
                            double f[3]);

#endif
