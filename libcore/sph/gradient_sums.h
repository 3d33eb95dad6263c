/* The gradient pass's pair sums of one fluid particle (forces.c), a
 * template included twice: GRADIENT_SPIN 0 (gradient_sums) and 1
 * (gradient_sums_spin, the elasto-plastic model, which also sums the
 * antisymmetric part of the velocity gradient). Two copies rather than one
 * with the spin's sums always in the SIMD reductions: unused reductions
 * change the compiler's vectorisation, and with it the lanes' partial
 * sums, of the models that do not need them. Include after forces.c's
 * helpers (load_block, keep, lane_mask, CHUNK). */
#if GRADIENT_SPIN
#define GRADIENT_SUMS gradient_sums_spin
#define GRADIENT_SIMD_FLUID                                                                   \
  _Pragma("omp simd reduction(+ : s00, s01, s02, s11, s12, s22, m00, m01, m02, m11, m12, m22, gr0, gr1, gr2, a01, a02, a12) reduction(min : near2)")
#define GRADIENT_SIMD_BOUNDARY                                                                \
  _Pragma("omp simd reduction(+ : s00, s01, s02, s11, s12, s22, m00, m01, m02, m11, m12, m22, gr0, gr1, gr2, a01, a02, a12)")
#else
#define GRADIENT_SUMS gradient_sums
#define GRADIENT_SIMD_FLUID                                                                   \
  _Pragma("omp simd reduction(+ : s00, s01, s02, s11, s12, s22, m00, m01, m02, m11, m12, m22, gr0, gr1, gr2) reduction(min : near2)")
#define GRADIENT_SIMD_BOUNDARY                                                                \
  _Pragma("omp simd reduction(+ : s00, s01, s02, s11, s12, s22, m00, m01, m02, m11, m12, m22, gr0, gr1, gr2)")
#endif

/* Sums of the gradient pass of fluid particle i: when viscous (a scene that
 * can have a viscous stress, lsph_sim.viscous) the symmetric part of the
 * velocity gradient, G + G^T (fluid and friction walls), else 0, and with
 * GRADIENT_SPIN (the elasto-plastic model) also its antisymmetric part
 * A = G - G^T (w: A_xy, A_xz, A_yz); with Marrone's
 * delta-SPH the density gradient gr and the symmetric renormalisation matrix
 * M; the squared distance to the nearest fluid neighbour. The loops run over
 * the padded lists (pairs.h) in blocks, one pair a lane; a pad gets F = 0. */
SPH_INLINE void GRADIENT_SUMS(lsph_sim *s, size_t i, const int kernel, const int marrone,
                              const int viscous, double S[3][3], double M[3][3], double gr[3],
                              double w[3], double *near2_out) {
  sph_fluid_state *f = &s->f;
  const sph_boundary_state *b = &s->b;
  sph_pairs *P = &s->pairs;
  const sph_kernel kc = s->k, *k = &kc; /* a copy: no store in the loops can alias it */
  const int wall_shear = !s->c.free_slip;
  const double xi = f->x[i], yi = f->y[i], zi = f->z[i];
  const double vxi = f->vx[i], vyi = f->vy[i], vzi = f->vz[i];
  const double ri = f->rho[i];
  double s00 = 0, s01 = 0, s02 = 0, s11 = 0, s12 = 0, s22 = 0;
  double m00 = 0, m01 = 0, m02 = 0, m11 = 0, m12 = 0, m22 = 0;
  double gr0 = 0, gr1 = 0, gr2 = 0;
  double a01 = 0, a02 = 0, a12 = 0;
  double near2 = INFINITY;
  const uint32_t *fj = sph_pairs_ff(P, i);
  const int nff = P->ff_n[i], eff = sph_pairs_padded(nff);
  const int64_t nff64 = nff;
  const double *pack = P->pack_r; /* its first line: x y z vx vy vz vol rho */
  for (int c0 = 0; c0 < eff; c0 += CHUNK) {
    const int cn = eff - c0 < CHUNK ? eff - c0 : CHUNK;
    double nb[8][CHUNK] __attribute__((aligned(64))); /* x y z vx vy vz vol rho */
    for (int t = 0; t < cn; t += SPH_PAIRS_BLOCK) load_block(pack, 24, fj + c0 + t, nb, t);
    double nF[CHUNK] __attribute__((aligned(64)));
    chunk_factors(k, kernel, xi, yi, zi, nb[0], nb[1], nb[2], nff64 - c0, cn, nF);
  GRADIENT_SIMD_FLUID
    for (int64_t t = 0; t < cn; t++) { /* 64-bit: no 32-bit lanes in the loop */
      const int64_t n = c0 + t;
      double dx = xi - nb[0][t], dy = yi - nb[1][t], dz = zi - nb[2][t];
      double r2 = dx * dx + dy * dy + dz * dz;
      near2 = n < nff64 && r2 < near2 ? r2 : near2;
      double F = nF[t];
      const uint64_t in = lane_mask(F != 0.0);
      double gx = keep(dx * F, in), gy = keep(dy * F, in), gz = keep(dz * F, in);
      double Vj = keep(nb[6][t], in);
      double ux = keep(Vj * (nb[3][t] - vxi), in), uy = keep(Vj * (nb[4][t] - vyi), in),
             uz = keep(Vj * (nb[5][t] - vzi), in);
      if (viscous) {
        s00 += ux * gx, s11 += uy * gy, s22 += uz * gz;
        s01 += ux * gy + uy * gx, s02 += ux * gz + uz * gx, s12 += uy * gz + uz * gy;
      }
      if (GRADIENT_SPIN) a01 += ux * gy - uy * gx, a02 += ux * gz - uz * gx, a12 += uy * gz - uz * gy;
      if (marrone) {
        double dr = keep(Vj * (nb[7][t] - ri), in);
        double wx = keep(Vj * dx, in), wy = keep(Vj * dy, in), wz = keep(Vj * dz, in);
        gr0 += dr * gx, gr1 += dr * gy, gr2 += dr * gz;
        m00 -= wx * gx, m01 -= wx * gy, m02 -= wx * gz;
        m11 -= wy * gy, m12 -= wy * gz, m22 -= wz * gz;
      }
    }
  }
  const double *bx = b->x, *by = b->y, *bz = b->z, *bvx = b->vx, *bvy = b->vy, *bvz = b->vz;
  const double *bvol = b->vol, *brho = b->rho;
  const double *bfr = P->b_friction;
  const double shear_on = wall_shear ? 1.0 : 0.0; /* a double: it enters the masks */
  const uint32_t *bj = sph_pairs_fb(P, i);
  const int nfb = P->fb_n[i], efb = sph_pairs_padded(nfb);
  const int64_t nfb64 = nfb;
  for (int c0 = 0; c0 < efb; c0 += CHUNK) {
    const int cn = efb - c0 < CHUNK ? efb - c0 : CHUNK;
    uint64_t jj[CHUNK];
    for (int t = 0; t < cn; t++) jj[t] = bj[c0 + t];
    double nF[CHUNK] __attribute__((aligned(64)));
    chunk_factors_gather(k, kernel, xi, yi, zi, bx, by, bz, jj, nfb64 - c0, cn, nF);
  GRADIENT_SIMD_BOUNDARY
    for (int64_t t = 0; t < cn; t++) { /* 64-bit: no 32-bit lanes in the loop */
      const size_t j = jj[t];
      double dx = xi - bx[j], dy = yi - by[j], dz = zi - bz[j];
      double F = nF[t];
      const uint64_t in = lane_mask(F != 0.0);
      const uint64_t shear = in & lane_mask(shear_on * bfr[j] != 0.0);
      double gx = keep(dx * F, in), gy = keep(dy * F, in), gz = keep(dz * F, in);
      double Vj = keep(bvol[j], in);
      double ux = keep(Vj * (bvx[j] - vxi), shear), uy = keep(Vj * (bvy[j] - vyi), shear),
             uz = keep(Vj * (bvz[j] - vzi), shear);
      if (viscous) {
        s00 += ux * gx, s11 += uy * gy, s22 += uz * gz;
        s01 += ux * gy + uy * gx, s02 += ux * gz + uz * gx, s12 += uy * gz + uz * gy;
      }
      if (GRADIENT_SPIN) a01 += ux * gy - uy * gx, a02 += ux * gz - uz * gx, a12 += uy * gz - uz * gy;
      if (marrone) {
        double dr = keep(Vj * (brho[j] - ri), in);
        double wx = keep(Vj * dx, in), wy = keep(Vj * dy, in), wz = keep(Vj * dz, in);
        gr0 += dr * gx, gr1 += dr * gy, gr2 += dr * gz;
        m00 -= wx * gx, m01 -= wx * gy, m02 -= wx * gz;
        m11 -= wy * gy, m12 -= wy * gz, m22 -= wz * gz;
      }
    }
  }
  S[0][0] = s00, S[0][1] = S[1][0] = s01, S[0][2] = S[2][0] = s02;
  S[1][1] = s11, S[1][2] = S[2][1] = s12, S[2][2] = s22;
  M[0][0] = m00, M[0][1] = M[1][0] = m01, M[0][2] = M[2][0] = m02;
  M[1][1] = m11, M[1][2] = M[2][1] = m12, M[2][2] = m22;
  gr[0] = gr0, gr[1] = gr1, gr[2] = gr2;
  w[0] = a01, w[1] = a02, w[2] = a12;
  *near2_out = near2;
}

#undef GRADIENT_SUMS
#undef GRADIENT_SIMD_FLUID
#undef GRADIENT_SIMD_BOUNDARY
