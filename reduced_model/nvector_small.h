/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Faster kernels for SUNDIALS serial vectors of a handful of elements: the
 * reduced model's state has four, and there the library's general loops and
 * special cases cost more than the arithmetic. Installed into a vector's ops
 * table (SUNDIALS' own extension point); clones inherit them. The vector stays
 * an ordinary serial N_Vector. */
#ifndef LP_NVECTOR_SMALL_H
#define LP_NVECTOR_SMALL_H

#include <nvector/nvector_serial.h>

void lp_nvector_small_install(N_Vector v);

#endif
