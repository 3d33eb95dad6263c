/* Kernels: normalisation (integral of W = 1) in 2D and 3D for both kernels,
 * and the gradient factor against finite differences of W. */
#include <math.h>

#include "../../libcore/sph/kernel.h"
#include "test_util.h"

static double integral(const sph_kernel *k) {
  /* midpoint rule on a fine lattice over the support */
  double s = k->support, d = s / 200.0, sum = 0;
  int n = 400;
  if (k->dim == 2) {
    for (int i = 0; i < n; i++)
      for (int j = 0; j < n; j++) {
        double x = -s + (i + 0.5) * d, z = -s + (j + 0.5) * d;
        sum += sph_kernel_w(k, sqrt(x * x + z * z)) * d * d;
      }
    return sum;
  }
  /* 3D: radial integral 4 pi r^2 W(r) dr, fine */
  int m = 200000;
  double dr = s / m;
  for (int i = 0; i < m; i++) {
    double r = (i + 0.5) * dr;
    sum += 4.0 * M_PI * r * r * sph_kernel_w(k, r) * dr;
  }
  return sum;
}

static double integral3_lattice(const sph_kernel *k) {
  double s = k->support, d = s / 60.0, sum = 0;
  int n = 120;
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++)
      for (int l = 0; l < n; l++) {
        double x = -s + (i + 0.5) * d, y = -s + (j + 0.5) * d, z = -s + (l + 0.5) * d;
        sum += sph_kernel_w(k, sqrt(x * x + y * y + z * z)) * d * d * d;
      }
  return sum;
}

int main(void) {
  const char *names[] = {"cubic", "wendland"};
  for (int type = 0; type < 2; type++)
    for (int dim = 2; dim <= 3; dim++) {
      sph_kernel k;
      double h = 0.37;
      sph_kernel_init(&k, type, dim, h);
      char what[64];
      snprintf(what, sizeof what, "%s %dD integral", names[type], dim);
      CHECK_CLOSE(integral(&k), 1.0, 1e-4, what);
      if (dim == 3) {
        snprintf(what, sizeof what, "%s 3D lattice integral", names[type]);
        CHECK_CLOSE(integral3_lattice(&k), 1.0, 2e-3, what);
      }
      /* gradient factor F = W'(r)/r against central differences */
      double worst = 0;
      for (int i = 1; i < 400; i++) {
        double r = k.support * i / 400.0, d = 1e-6 * h;
        if (fabs(r - h) < 2 * d || fabs(r - 2 * h) < 2 * d) continue;
        double fd = (sph_kernel_w(&k, r + d) - sph_kernel_w(&k, r - d)) / (2 * d);
        double an = sph_kernel_f(&k, r) * r;
        double scale = k.alpha / h;
        double err = fabs(fd - an) / scale;
        if (err > worst) worst = err;
      }
      snprintf(what, sizeof what, "%s %dD gradient vs finite differences", names[type], dim);
      CHECK(worst < 1e-6, "%s: relative error %g", what, worst);
      /* W decreases, F <= 0, and vanishes at the support */
      CHECK(sph_kernel_f(&k, 0.0) < 0, "%s %dD F(0) < 0", names[type], dim);
      CHECK(sph_kernel_w(&k, k.support) == 0.0, "%s %dD W(2h) = 0", names[type], dim);
    }
  /* the value the paper prints for 2D, 15/(7 pi h^2), is the one that
   * normalises its form of the spline; 10/(7 pi h^2) would integrate to 2/3 */
  sph_kernel k;
  sph_kernel_init(&k, LSPH_KERNEL_CUBIC, 2, 1.0);
  CHECK_CLOSE(k.alpha, 15.0 / (7.0 * M_PI), 1e-15, "2D cubic alpha_d");
  k.alpha = 10.0 / (7.0 * M_PI);
  CHECK_CLOSE(integral(&k), 2.0 / 3.0, 1e-4, "10/(7 pi h^2) integral");
  return test_summary("kernel");
}
