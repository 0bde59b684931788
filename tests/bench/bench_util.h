/* Shared by the benchmark programs: process CPU time, peak RSS, and the
 * scenario both ice programs use. */
#ifndef IHI_BENCH_UTIL_H
#define IHI_BENCH_UTIL_H

#include <sys/resource.h>
#include <time.h>

#include "ihi/ihi.h"

/* process CPU time: less disturbed than wall time by the other guests of a virtual machine */
static inline double cpu_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static inline double peak_rss_mib(void)
{
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    return ru.ru_maxrss / 1024.0;
}

/* The USCGC Healy preset at 2 m/s and full power, its stem 0.5 m short of
 * the edge of a half plane of 1.0 m level ice (sigma_f 500 kPa, sigma_c
 * 1.28 MPa, friction 0.1, seed 1), its ice forces coupled as given
 * (IHI_ICE_COUPLING_*). Returns the first failing status. */
static inline int32_t healy_at_the_ice_edge_coupled(ihi_hull **hull, ihi_ship **ship,
                                                    ihi_ice_field **field, int32_t coupling)
{
    *hull = NULL, *ship = NULL, *field = NULL;
    ihi_hull_def hd;
    ihi_ship_def sd;
    ihi_ice_field_def fd;
    ihi_hull_particulars hp = {.struct_size = sizeof hp};
    double P;
    int32_t st;
    if ((st = ihi_preset_hull_def("healy", &hd)) || (st = ihi_hull_create(&hd, hull)) ||
        (st = ihi_preset_ship_def("healy", *hull, &sd)))
        return st;
    sd.initial.u = 2.0;
    sd.ice_coupling = coupling;
    if ((st = ihi_ship_create(&sd, ship)) || (st = ihi_preset_power("healy", &P)) ||
        (st = ihi_ship_set_propulsion(*ship, IHI_PROPULSION_POWER, P)) ||
        (st = ihi_hull_get_particulars(*hull, &hp)))
        return st;
    ihi_ice_field_def_init(&fd);
    fd.thickness = 1.0, fd.flexural_strength = 500e3, fd.crushing_strength = 1.28e6;
    fd.friction = 0.1, fd.seed = 1;
    fd.extent = IHI_ICE_HALF_PLANE, fd.edge_x = hp.x_fwd + 0.5;
    return ihi_ice_field_create(&fd, field);
}

/* The same with the default coupling (every integrator stage). */
static inline int32_t healy_at_the_ice_edge(ihi_hull **hull, ihi_ship **ship,
                                            ihi_ice_field **field)
{
    return healy_at_the_ice_edge_coupled(hull, ship, field, IHI_ICE_COUPLING_STAGES);
}

#endif
