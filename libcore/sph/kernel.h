/* SPH smoothing kernels, q = r/h, support 2h for both.
 *
 * Cubic spline, paper eq (4): W = alpha_d (2/3 - q^2 + q^3/2) for q < 1,
 * alpha_d (2 - q)^3 / 6 for 1 <= q < 2. For this form alpha_d = 15/(7 pi h^2)
 * in 2D and 3/(2 pi h^3) in 3D (the familiar 10/(7 pi h^2) and 1/(pi h^3)
 * belong to the same spline written as 1 - 3/2 q^2 + 3/4 q^3, which is 3/2
 * times this one); tests/unit/test_kernel.c checks the integral numerically.
 *
 * Wendland C2: W = alpha_d (1 - q/2)^4 (2q + 1), alpha_d = 7/(4 pi h^2) in 2D,
 * 21/(16 pi h^3) in 3D.
 *
 * lsph_kernel_f returns F(r) = (dW/dr)/r, so grad_i W_ij = (x_i - x_j) F. */
#ifndef LSPH_SPH_KERNEL_H
#define LSPH_SPH_KERNEL_H

#include <math.h>

#include "lsph/solver.h"

typedef struct sph_kernel {
  int type;        /* enum lsph_kernel_type */
  int dim;
  double h, inv_h, alpha;
  double support, support2;
} sph_kernel;

static inline void sph_kernel_init(sph_kernel *k, int type, int dim, double h) {
  k->type = type;
  k->dim = dim;
  k->h = h;
  k->inv_h = 1.0 / h;
  k->support = 2.0 * h;
  k->support2 = 4.0 * h * h;
  double hd = dim == 2 ? h * h : h * h * h;
  if (type == LSPH_KERNEL_WENDLAND)
    k->alpha = (dim == 2 ? 7.0 / (4.0 * M_PI) : 21.0 / (16.0 * M_PI)) / hd;
  else
    k->alpha = (dim == 2 ? 15.0 / (7.0 * M_PI) : 3.0 / (2.0 * M_PI)) / hd;
}

static inline double sph_kernel_w(const sph_kernel *k, double r) {
  double q = r * k->inv_h;
  if (q >= 2.0) return 0.0;
  if (k->type == LSPH_KERNEL_WENDLAND) {
    double a = 1.0 - 0.5 * q, a2 = a * a;
    return k->alpha * a2 * a2 * (2.0 * q + 1.0);
  }
  if (q < 1.0) return k->alpha * (2.0 / 3.0 - q * q + 0.5 * q * q * q);
  double b = 2.0 - q;
  return k->alpha * b * b * b / 6.0;
}

/* (dW/dr) / r, finite at r = 0. */
static inline double sph_kernel_f(const sph_kernel *k, double r) {
  double q = r * k->inv_h;
  if (q >= 2.0) return 0.0;
  double s = k->alpha * k->inv_h * k->inv_h;
  if (k->type == LSPH_KERNEL_WENDLAND) {
    double a = 1.0 - 0.5 * q;
    return -5.0 * s * a * a * a;
  }
  if (q < 1.0) return s * (-2.0 + 1.5 * q);
  double b = 2.0 - q;
  return -0.5 * s * b * b / q;
}

/* F at the squared distance r2 for the kernel type given (a constant where
 * the call is inlined), without branches so that a loop over pairs can be
 * vectorised: both pieces are computed and one selected; 0 beyond the
 * support and for a NaN r2. */
static inline double sph_kernel_f_r2(const sph_kernel *k, int type, double r2) {
  double q = sqrt(r2) * k->inv_h;
  double s = k->alpha * k->inv_h * k->inv_h;
  double F;
  if (type == LSPH_KERNEL_WENDLAND) {
    double a = 1.0 - 0.5 * q;
    F = -5.0 * s * a * a * a;
  } else {
    double b = 2.0 - q;
    double inner = s * (-2.0 + 1.5 * q), outer = -0.5 * s * b * b / q;
    F = q < 1.0 ? inner : outer;
  }
  return r2 < k->support2 && q < 2.0 ? F : 0.0;
}

#endif
