/* Hull forces: one polynomial with every term of the seed's eq. 2 (modulus
 * terms) and of the MMG standard (cubic terms). With q = 0.5 rho L d U^2:
 *   X_H = q (X'vv v'^2 + X'vr v' r' + X'rr r'^2 + X'vvvv v'^4)
 *   Y_H = q (Y'v v' + Y'r r' + Y'vvv v'^3 + Y'vvr v'^2 r' + Y'vrr v' r'^2 + Y'rrr r'^3
 *            + Y'v|v| v'|v'| + Y'r|r| r'|r'|)
 *   N_H = q L (same structure with N')
 * Writing rl = r L: q v'^a r'^b = 0.5 rho L d v^a rl^b U^(2-a-b). */
#include <math.h>

#include "hydrodynamics.h"

void ihi__hull_forces(const ihi_hydro_def *h, double rho, double L, double d, double u_floor,
                      double U, double v, double r, double out[3])
{
    double q0 = 0.5 * rho * L * d;
    double rl = r * L;
    double uf = U > u_floor ? U : u_floor;
    double inv = 1.0 / uf; /* for order-3 terms; order 4 uses inv^2 */
    double v2 = v * v, rl2 = rl * rl;
    double X = h->xvv * v2 + h->xvr * v * rl + h->xrr * rl2 + h->xvvvv * v2 * v2 * inv * inv;
    double lin_y = h->yv * v * U + h->yr * rl * U;
    double mod_y = h->yvav * v * fabs(v) + h->yrar * rl * fabs(rl);
    double cub_y = (h->yvvv * v2 * v + h->yvvr * v2 * rl + h->yvrr * v * rl2 + h->yrrr * rl2 * rl) * inv;
    double lin_n = h->nv * v * U + h->nr * rl * U;
    double mod_n = h->nvav * v * fabs(v) + h->nrar * rl * fabs(rl);
    double cub_n = (h->nvvv * v2 * v + h->nvvr * v2 * rl + h->nvrr * v * rl2 + h->nrrr * rl2 * rl) * inv;
    out[0] = q0 * X;
    out[1] = q0 * (lin_y + mod_y + cub_y);
    out[2] = q0 * L * (lin_n + mod_n + cub_n);
}

void ihi__hydro_to_primes(ihi_hydro_def *h, double rho, double L, double d)
{
    /* A term in v^a r^b (order p = a + b) of a force: X' = X U_ref^(p-2) / (0.5 rho L^(1+b) d);
     * of the moment: one more L. Added masses: on 0.5 rho L^2 d and 0.5 rho L^4 d. */
    double q = 0.5 * rho * L * d, U = h->u_ref;
    h->mx /= q * L;
    h->my /= q * L;
    h->jz /= q * L * L * L;
    h->xvv /= q;
    h->xvr /= q * L;
    h->xrr /= q * L * L;
    h->xvvvv *= U * U / q;
    h->yv /= q * U;
    h->yr /= q * U * L;
    h->yvvv *= U / q;
    h->yvvr *= U / (q * L);
    h->yvrr *= U / (q * L * L);
    h->yrrr *= U / (q * L * L * L);
    h->yvav /= q;
    h->yrar /= q * L * L;
    h->nv /= q * U * L;
    h->nr /= q * U * L * L;
    h->nvvv *= U / (q * L);
    h->nvvr *= U / (q * L * L);
    h->nvrr *= U / (q * L * L * L);
    h->nrrr *= U / (q * L * L * L * L);
    h->nvav /= q * L;
    h->nrar /= q * L * L * L;
    h->dimensional = 0;
}
