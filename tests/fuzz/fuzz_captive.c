/* libFuzzer harness: captive runs (every kind, imposed series included), the
 * closed-form ice resistance regressions, and the channel queries, all with
 * arguments from the input bytes. Any crash, sanitizer report, leak, or a
 * call that returns IHI_OK with a non-finite result aborts; a refusal with a
 * status is the library's job.
 *
 * Input layout (short inputs are padded with zeros): byte 0 picks the preset
 * hull, then the ice-field fields, the captive def, a regression call and
 * channel queries, each value read by take_double / take_byte.
 * Build: cmake -DCMAKE_C_COMPILER=clang -DIHI_BUILD_FUZZ=ON (see docs/api.md). */
#include "fuzz_input.h"

#define SERIES_MAX 6

static void check_captive(const ihi_captive_result *r)
{
    must_be_finite(r->mean, 3), must_be_finite(r->peak, 3), must_be_finite(r->std, 3);
    must_be_finite(r->mean_breaking, 3), must_be_finite(r->mean_buoyancy, 3);
    must_be_finite(r->mean_clearing, 3);
    if (r->steps < 0 || r->recorded < 0 || r->breaks < 0)
        abort();
}

static void check_resistance(const ihi_ice_resistance *r)
{
    const double v[] = {r->crushing, r->bending, r->submersion, r->total, r->c1, r->c2};
    must_be_finite(v, sizeof v / sizeof v[0]);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    src s = {data, size, 0};
    ihi_hull_def hd;
    if (!take_preset_hull_def(&s, &hd))
        return 0;
    ihi_hull *hull = NULL;
    if (ihi_hull_create(&hd, &hull) != IHI_OK)
        abort(); /* a preset always builds */
    ihi_hull_particulars p = {.struct_size = sizeof p};
    if (ihi_hull_get_particulars(hull, &p) != IHI_OK)
        abort();

    ihi_ice_field_def fd;
    ihi_ice_field_def_init(&fd);
    fd.thickness = 1.0 + take_double(&s, 0.95);
    fd.flexural_strength = 500e3 * (1.0 + take_double(&s, 0.9));
    fd.crushing_strength = 1.28e6 * (1.0 + take_double(&s, 0.9));
    fd.friction = fabs(take_double(&s, 0.9));
    fd.seed = take_byte(&s);
    uint8_t flags = take_byte(&s);
    if (flags & 1) {
        fd.extent = IHI_ICE_HALF_PLANE;
        fd.edge_x = p.x_fwd + take_double(&s, 30.0);
        fd.edge_nx = 1.0 + take_double(&s, 1.0), fd.edge_ny = take_double(&s, 1.0);
    }
    if (flags & 2)
        fd.params.pressure_area_exponent = take_double(&s, 0.5);
    if (flags & 4)
        fd.params.cusp_scatter = fabs(take_double(&s, 0.9));
    if (flags & 8)
        fd.params.coverage_distance = take_double(&s, 10.0);
    ihi_ice_field *field = NULL;
    if (ihi_ice_field_create(&fd, &field) != IHI_OK) {
        ihi_hull_destroy(hull);
        return 0;
    }

    /* a captive run of at most 400 steps (a longer one is valid, only slow) */
    ihi_captive_def cd;
    ihi_captive_def_init(&cd, take_byte(&s) % 8); /* 7 is not a kind */
    cd.speed = take_double(&s, 8.0);
    cd.amplitude = take_double(&s, 5.0);
    cd.yaw_amplitude = take_double(&s, 0.5);
    cd.period = take_double(&s, 60.0);
    cd.radius = take_double(&s, 500.0);
    cd.psi0 = take_double(&s, 3.2);
    cd.dt = 0.05 * (1.0 + take_double(&s, 0.99));
    cd.duration = take_double(&s, 20.0);
    cd.window_start = take_double(&s, 10.0);
    double st_[SERIES_MAX], sa[SERIES_MAX], sb[SERIES_MAX], sc[SERIES_MAX];
    int32_t ns = take_byte(&s) % (SERIES_MAX + 1);
    for (int32_t k = 0; k < ns; k++) {
        st_[k] = (k ? st_[k - 1] : 0.0) + take_double(&s, 5.0);
        sa[k] = take_double(&s, 6.0), sb[k] = take_double(&s, 2.0), sc[k] = take_double(&s, 0.1);
    }
    cd.series_t = st_, cd.series_a = sa, cd.series_b = sb, cd.series_c = sc;
    cd.series_count = ns;
    ihi_ice_forces rec[8];
    if (take_byte(&s) & 1) {
        for (int k = 0; k < 8; k++)
            rec[k].struct_size = sizeof rec[k];
        cd.record = rec, cd.record_capacity = 8;
    }
    if (isfinite(cd.duration) && isfinite(cd.dt) && cd.dt > 0.0 && cd.duration / cd.dt < 400.0) {
        ihi_captive_result r = {.struct_size = sizeof r};
        if (ihi_captive_run(hull, field, &cd, &r) == IHI_OK)
            check_captive(&r);
    }

    /* the regressions, with the hull's particulars perturbed */
    ihi_ice_resistance ir = {.struct_size = sizeof ir};
    double L = p.lwl * (1.0 + take_double(&s, 0.9)), B = p.beam * (1.0 + take_double(&s, 0.9));
    double T = p.draft_mean * (1.0 + take_double(&s, 0.9)), V = take_double(&s, 10.0);
    double phi = take_double(&s, 1.6), alpha = take_double(&s, 1.6), h = take_double(&s, 3.0);
    if (ihi_lindqvist_resistance(L, B, T, phi, alpha, h, fd.flexural_strength, 5e9, 0.3,
                                 fd.friction, 900.0, 1025.0, V, &ir) == IHI_OK)
        check_resistance(&ir);
    if (ihi_riska_resistance(L, B, T, take_double(&s, 100.0), take_double(&s, 50.0), phi, h, V,
                             &ir) == IHI_OK)
        check_resistance(&ir);

    /* the channel after the run: distance and edges over a small box */
    double qx = take_double(&s, 200.0), qy = take_double(&s, 200.0), dist;
    if (ihi_ice_field_distance(field, qx, qy, &dist) == IHI_OK && !isfinite(dist))
        abort();
    double box = fabs(take_double(&s, 50.0)), xy[4 * 64];
    int32_t count = 0;
    int32_t st = ihi_ice_field_get_edges(field, qx - box, qy - box, qx + box, qy + box, xy, 64,
                                         &count);
    if (st == IHI_OK || st == IHI_ERR_BUFFER_TOO_SMALL) {
        int32_t n = count < 64 ? count : 64;
        must_be_finite(xy, (size_t)(4 * n));
    }
    ihi_ice_field_destroy(field);
    ihi_hull_destroy(hull);
    return 0;
}
