/* A consumer of the public headers, compiled by CI as C11 and as C++17, each with -Wpedantic
 * -Werror: the headers and the README's idioms (IHI_OUT_INIT for output structs, IHI_DEG for
 * angles) must be valid in both languages. It is compiled, not run. */
#include "ihi/ihi.h"

int consumer(void);

int consumer(void)
{
    ihi_hull_def hd;
    ihi_hull_def_init(&hd);
    hd.bow.stem_angle = 20.0 * IHI_DEG;
    ihi_hull *hull = NULL;
    if (ihi_hull_create(&hd, &hull) != IHI_OK)
        return 1;
    ihi_hull_particulars p = IHI_OUT_INIT(ihi_hull_particulars);
    ihi_hull_get_particulars(hull, &p);
    ihi_ship_def sd;
    ihi_ship_def_init(&sd);
    ihi_ship *ship = NULL;
    if (ihi_ship_create(&sd, &ship) != IHI_OK)
        return 1;
    ihi_ice_field_def fd;
    ihi_ice_field_def_init(&fd);
    fd.extent = IHI_ICE_HALF_PLANE;
    ihi_ice_field *ice = NULL;
    if (ihi_ice_field_create(&fd, &ice) != IHI_OK)
        return 1;
    ihi_state s0;
    ihi_ship_get_state(ship, &s0);
    ihi_ice_clear_result cr = IHI_OUT_INIT(ihi_ice_clear_result);
    ihi_ice_field_clear_hull(ice, hull, &s0, 1.0, &cr);
    ihi_ice_forces q = IHI_OUT_INIT(ihi_ice_forces);
    ihi_ice_field_query(ice, hull, &s0, &q, NULL, 0);
    ihi_forces f = IHI_OUT_INIT(ihi_forces);
    ihi_ship_step_in_ice(ship, ice, 0.01);
    ihi_ship_get_last_forces(ship, &f);
    ihi_captive_result cres = IHI_OUT_INIT(ihi_captive_result);
    ihi_run_result rres = IHI_OUT_INIT(ihi_run_result);
    ihi_ice_field_stats stats = IHI_OUT_INIT(ihi_ice_field_stats);
    ihi_ice_field_get_stats(ice, &stats);
    int32_t bad = IHI_ERR_NULL;
    (void)ihi_status_name(bad);
    (void)cres, (void)rres;
    ihi_ice_field_destroy(ice);
    ihi_ship_destroy(ship);
    ihi_hull_destroy(hull);
    return (int)(f.total[0] > 0.0);
}
