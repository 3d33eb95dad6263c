"""Dam break (Martin & Moyce 1952, n^2 = 2) in PySPH, set up like lsph-case.

The same particles as `lsph-case dam-break --dim D --column A --dp DP
[--width W]` (libcore/terrain/box.c): a fluid column A wide and 2A high at
the left wall of a tank 4A long (3D: W wide, walls on both sides), particle
centres at (i + 1/2) dp, and three layers of wall particles at (k + 1/2) dp
outside the tank's inner faces, up to 2.6 A.  lsph's x-z plane is PySPH's
x-y plane in 2D (gravity along -y); in 3D the axes are the same (gravity
along -z).  The fluid starts with lsph's hydrostatic density through the
same Tait equation, the walls at rho0.

Physics: PySPH's WCSPHScheme (pysph.sph.scheme) with its defaults and the
choices its dam_break_2d/3d examples make: Tait EOS (gamma 7), continuity
over fluid and wall particles, Monaghan artificial viscosity (alpha 0.1,
beta 0), XSPH (eps 0.5), wall particles that carry density by continuity
with the Hughes-Graham correction (hg_correction=True), predictor-corrector
(PECIntegrator), adaptive time step (cfl 0.3, n_damp 50).  Kernel: the
scheme's default, the cubic spline, with h = 1.3 dp as in lsph. With --nu,
the scheme's LaminarViscosity (m_j 4 nu x.gradW / ((rho_i + rho_j)(r^2 +
0.01 h^2)) v_ij, Morris et al. 1997) over fluid and wall neighbours.

Timing: the wall time of the solver's time loop, from the first pre-step
callback to the last post-step callback (so the initial output, the first
acceleration evaluation and the final output are not in it); the one-time
compilation and the set-up happen before the loop.  At the end it prints one
line `bench fluid=N boundary=N steps=N loop_wall=S t=S` on stdout.

Run:  python3 pysph_dambreak.py --openmp --dim 2 --column 0.146 --dp 0.002 \
          --c0 16.92 --tf 0.1 -d OUTDIR
"""
import math
import time

import numpy as np

from pysph.base.kernels import CubicSpline
from pysph.base.utils import get_particle_array
from pysph.solver.application import Application
from pysph.sph.integrator import PECIntegrator
from pysph.sph.scheme import WCSPHScheme

RHO0 = 1000.0
G = 9.81
GAMMA = 7.0
HDX = 1.3
LAYERS = 3


def cells(length, dp):
    """Cells of dp along length, as lsph's box builder rounds them."""
    return max(1, int(round(length / dp)))


def tank_walls(dim, dp, size, wall_height, layers):
    """Wall particle centres outside a box [0, n dp] (per axis), open at the
    top, as lsph_box_tank places them: every (i + 1/2) dp lattice point up
    to `layers` cells outside a side or below the floor."""
    nx = cells(size[0], dp)
    ny = cells(size[1], dp) if dim == 3 else 1
    nz = cells(wall_height, dp)
    L = layers
    i = np.arange(-L, nx + L)
    k = np.arange(-L, nz)
    if dim == 3:
        j = np.arange(-L, ny + L)
        I, J, K = np.meshgrid(i, j, k, indexing="ij")
        inside = (I >= 0) & (I < nx) & (J >= 0) & (J < ny) & (K >= 0)
        I, J, K = I[~inside], J[~inside], K[~inside]
        return (I + 0.5) * dp, (J + 0.5) * dp, (K + 0.5) * dp
    I, K = np.meshgrid(i, k, indexing="ij")
    inside = (I >= 0) & (I < nx) & (K >= 0)
    I, K = I[~inside], K[~inside]
    return (I + 0.5) * dp, np.zeros(I.shape), (K + 0.5) * dp


def fluid_block(dim, dp, size):
    """Fluid centres of a block [0, size] (lsph_box_fluid) and its top."""
    nx, nz = cells(size[0], dp), cells(size[2], dp)
    ny = cells(size[1], dp) if dim == 3 else 1
    i, j, k = np.arange(nx), np.arange(ny), np.arange(nz)
    I, J, K = np.meshgrid(i, j, k, indexing="ij")
    x, z = (I.ravel() + 0.5) * dp, (K.ravel() + 0.5) * dp
    y = (J.ravel() + 0.5) * dp if dim == 3 else np.zeros(x.shape)
    return x, y, z, nz * dp


class DamBreak(Application):
    def add_user_options(self, group):
        group.add_argument("--dim", type=int, default=2, choices=[2, 3])
        group.add_argument("--column", type=float, default=0.146,
                           help="column width a (m); height 2a, tank 4a")
        group.add_argument("--dp", type=float, default=0.146 / 25,
                           help="particle spacing (m)")
        group.add_argument("--width", type=float, default=-1.0,
                           help="3D tank width (m; default the column width)")
        group.add_argument("--c0", type=float, default=-1.0,
                           help="speed of sound (m/s; default 10 sqrt(2 g a))")
        group.add_argument("--nu", type=float, default=0.0,
                           help="kinematic viscosity (m^2/s; default 0): the scheme's "
                           "LaminarViscosity, Morris et al. 1997's form, over fluid and wall")

    def consume_user_options(self):
        o = self.options
        self.dim, self.a, self.dp = o.dim, o.column, o.dp
        self.width = o.width if o.width > 0 else self.a
        self.c0 = o.c0 if o.c0 > 0 else 10.0 * math.sqrt(G * 2.0 * self.a)
        self.nu = o.nu
        self.h = HDX * self.dp
        self.t_first = self.t_last = None

    def create_scheme(self):
        # dim, c0, h0 and gravity are set from the options in configure_scheme
        return WCSPHScheme(["fluid"], ["boundary"], dim=2, rho0=RHO0, c0=1.0,
                           h0=1.0, hdx=HDX, gamma=GAMMA, alpha=0.1, beta=0.0,
                           hg_correction=True)

    def configure_scheme(self):
        g = {"gy": -G} if self.dim == 2 else {"gz": -G}
        self.scheme.configure(dim=self.dim, c0=self.c0, h0=self.h, nu=self.nu, **g)
        self.scheme.configure_solver(
            kernel=CubicSpline(dim=self.dim), integrator_cls=PECIntegrator,
            dt=0.125 * self.h / self.c0, adaptive_timestep=True, n_damp=50,
            pfreq=1 << 30)

    def create_particles(self):
        d, dp, a = self.dim, self.dp, self.a
        bx, by, bz = tank_walls(d, dp, (4 * a, self.width), 2.6 * a, LAYERS)
        fx, fy, fz, top = fluid_block(d, dp, (a, self.width, 2 * a))
        # hydrostatic start through the Tait EOS, as lsph-run does
        p = RHO0 * G * (top - fz)
        B = self.c0 ** 2 * RHO0 / GAMMA
        rho = RHO0 * (1.0 + p / B) ** (1.0 / GAMMA)
        vol = dp ** d
        if d == 2:   # lsph's x-z plane is PySPH's x-y plane
            fy, fz, by, bz = fz, 0 * fz, bz, 0 * bz
        fluid = get_particle_array(name="fluid", x=fx, y=fy, z=fz, h=self.h,
                                   m=RHO0 * vol, rho=rho)
        wall = get_particle_array(name="boundary", x=bx, y=by, z=bz, h=self.h,
                                  m=RHO0 * vol, rho=RHO0)
        self.scheme.setup_properties([fluid, wall])
        self.nfluid, self.nwall = fluid.get_number_of_particles(), \
            wall.get_number_of_particles()
        return [fluid, wall]

    def pre_step(self, solver):
        if self.t_first is None:
            self.t_first = time.perf_counter()

    def post_step(self, solver):
        self.t_last = time.perf_counter()


if __name__ == "__main__":
    app = DamBreak()
    app.run()
    s = app.solver
    wall = (app.t_last - app.t_first) if app.t_first is not None else 0.0
    print("bench fluid=%d boundary=%d steps=%d loop_wall=%.6f t=%.9g"
          % (app.nfluid, app.nwall, s.count, wall, s.t))
