/* Wageningen B-series open-water polynomials (Oosterveld & van Oossanen
 * 1975) at Rn = 2e6, and their Reynolds-number correction.
 * K = sum C J^s (P/D)^t (A_E/A_0)^u Z^v. The 39 K_T and 47 K_Q terms are
 * the published coefficients (docs/theory.md section 6). */
#include <math.h>

#include "propulsion.h"

typedef struct term {
    double c;
    int s, t, u, v;
} term;

static const term kt_terms[39] = {
    {0.00880496, 0, 0, 0, 0},
    {-0.204554, 1, 0, 0, 0},
    {0.166351, 0, 1, 0, 0},
    {0.158114, 0, 2, 0, 0},
    {-0.147581, 2, 0, 1, 0},
    {-0.481497, 1, 1, 1, 0},
    {0.415437, 0, 2, 1, 0},
    {0.0144043, 0, 0, 0, 1},
    {-0.0530054, 2, 0, 0, 1},
    {0.0143481, 0, 1, 0, 1},
    {0.0606826, 1, 1, 0, 1},
    {-0.0125894, 0, 0, 1, 1},
    {0.0109689, 1, 0, 1, 1},
    {-0.133698, 0, 3, 0, 0},
    {0.00638407, 0, 6, 0, 0},
    {-0.00132718, 2, 6, 0, 0},
    {0.168496, 3, 0, 1, 0},
    {-0.0507214, 0, 0, 2, 0},
    {0.0854559, 2, 0, 2, 0},
    {-0.0504475, 3, 0, 2, 0},
    {0.010465, 1, 6, 2, 0},
    {-0.00648272, 2, 6, 2, 0},
    {-0.00841728, 0, 3, 0, 1},
    {0.0168424, 1, 3, 0, 1},
    {-0.00102296, 3, 3, 0, 1},
    {-0.0317791, 0, 3, 1, 1},
    {0.018604, 1, 0, 2, 1},
    {-0.00410798, 0, 2, 2, 1},
    {-0.000606848, 0, 0, 0, 2},
    {-0.0049819, 1, 0, 0, 2},
    {0.0025983, 2, 0, 0, 2},
    {-0.000560528, 3, 0, 0, 2},
    {-0.00163652, 1, 2, 0, 2},
    {-0.000328787, 1, 6, 0, 2},
    {0.000116502, 2, 6, 0, 2},
    {0.000690904, 0, 0, 1, 2},
    {0.00421749, 0, 3, 1, 2},
    {0.0000565229, 3, 6, 1, 2},
    {-0.00146564, 0, 3, 2, 2},
};

static const term kq_terms[47] = {
    {0.00379368, 0, 0, 0, 0},
    {0.00886523, 2, 0, 0, 0},
    {-0.032241, 1, 1, 0, 0},
    {0.00344778, 0, 2, 0, 0},
    {-0.0408811, 0, 1, 1, 0},
    {-0.108009, 1, 1, 1, 0},
    {-0.0885381, 2, 1, 1, 0},
    {0.188561, 0, 2, 1, 0},
    {-0.00370871, 1, 0, 0, 1},
    {0.00513696, 0, 1, 0, 1},
    {0.0209449, 1, 1, 0, 1},
    {0.00474319, 2, 1, 0, 1},
    {-0.00723408, 2, 0, 1, 1},
    {0.00438388, 1, 1, 1, 1},
    {-0.0269403, 0, 2, 1, 1},
    {0.0558082, 3, 0, 1, 0},
    {0.0161886, 0, 3, 1, 0},
    {0.00318086, 1, 3, 1, 0},
    {0.015896, 0, 0, 2, 0},
    {0.0471729, 1, 0, 2, 0},
    {0.0196283, 3, 0, 2, 0},
    {-0.0502782, 0, 1, 2, 0},
    {-0.030055, 3, 1, 2, 0},
    {0.0417122, 2, 2, 2, 0},
    {-0.0397722, 0, 3, 2, 0},
    {-0.00350024, 0, 6, 2, 0},
    {-0.0106854, 3, 0, 0, 1},
    {0.00110903, 3, 3, 0, 1},
    {-0.000313912, 0, 6, 0, 1},
    {0.0035985, 3, 0, 1, 1},
    {-0.00142121, 0, 6, 1, 1},
    {-0.00383637, 1, 0, 2, 1},
    {0.0126803, 0, 2, 2, 1},
    {-0.00318278, 2, 3, 2, 1},
    {0.00334268, 0, 6, 2, 1},
    {-0.00183491, 1, 1, 0, 2},
    {0.000112451, 3, 2, 0, 2},
    {-0.0000297228, 3, 6, 0, 2},
    {0.000269551, 1, 0, 1, 2},
    {0.00083265, 2, 0, 1, 2},
    {0.00155334, 0, 2, 1, 2},
    {0.000302683, 0, 6, 1, 2},
    {-0.0001843, 0, 0, 2, 2},
    {-0.000425399, 0, 3, 2, 2},
    {0.0000869243, 3, 3, 2, 2},
    {-0.0004659, 0, 6, 2, 2},
    {0.0000554194, 1, 6, 2, 2},
};

static double ipow(double x, int k)
{
    double r = 1.0;
    for (int i = 0; i < k; i++)
        r *= x;
    return r;
}

static double poly(const term *tm, int n, double j, double pd, double ae, double z)
{
    double sum = 0.0;
    for (int i = 0; i < n; i++)
        sum += tm[i].c * ipow(j, tm[i].s) * ipow(pd, tm[i].t) * ipow(ae, tm[i].u) * ipow(z, tm[i].v);
    return sum;
}

void ihi__bseries_cubic(double pd, double ae, int z, double kt[4], double kq[4])
{
    double zz = (double)z;
    for (int k = 0; k < 4; k++)
        kt[k] = kq[k] = 0.0;
    for (int i = 0; i < 39; i++)
        kt[kt_terms[i].s] += kt_terms[i].c * ipow(pd, kt_terms[i].t) * ipow(ae, kt_terms[i].u) *
                             ipow(zz, kt_terms[i].v);
    for (int i = 0; i < 47; i++)
        kq[kq_terms[i].s] += kq_terms[i].c * ipow(pd, kq_terms[i].t) * ipow(ae, kq_terms[i].u) *
                             ipow(zz, kq_terms[i].v);
}

void ihi__bseries_reynolds(double j, double pd, double ae, int z, double rn, double *dkt,
                           double *dkq)
{
    double zz = (double)z;
    double c = log10(rn) - 0.301, c2 = c * c, j2 = j * j, pd2 = pd * pd;
    double pd3 = pd2 * pd, pd6 = pd3 * pd3, ae2 = ae * ae;
    *dkt = 0.000353485 - 0.00333758 * ae * j2 - 0.00478125 * ae * pd * j +
           0.000257792 * c2 * ae * j2 + 0.0000643192 * c * pd6 * j2 -
           0.0000110636 * c2 * pd6 * j2 - 0.0000276305 * c2 * zz * ae * j2 +
           0.0000954 * c * zz * ae * pd * j + 0.0000032049 * c * zz * zz * ae * pd3 * j;
    *dkq = -0.000591412 + 0.00696898 * pd - 0.0000666654 * zz * pd6 + 0.0160818 * ae2 -
           0.000938091 * c * pd - 0.00059593 * c * pd2 + 0.0000782099 * c2 * pd2 +
           0.0000052199 * c * zz * ae * j2 - 0.00000088528 * c2 * zz * ae * pd * j +
           0.0000230171 * c * zz * pd6 - 0.00000184341 * c2 * zz * pd6 -
           0.00400252 * c * ae2 + 0.000220915 * c2 * ae2;
}

void ihi__bseries(double j, double pd, double ae, int z, double rn, double *kt, double *kq)
{
    double zz = (double)z;
    double t = poly(kt_terms, 39, j, pd, ae, zz);
    double q = poly(kq_terms, 47, j, pd, ae, zz);
    if (rn > 2e6) { /* Oosterveld & van Oossanen (1975) Reynolds correction */
        double dt, dq;
        ihi__bseries_reynolds(j, pd, ae, z, rn, &dt, &dq);
        t += dt;
        q += dq;
    }
    *kt = t;
    *kq = q;
}
