/* The threading contract (include/ihi/common.h): independent simulations on
 * several threads give the same bits as the same simulations run one after
 * the other, including two ships that share one (read-only) hull. Built
 * with -fsanitize=thread in CI, where any data race fails the run.
 *
 * cmocka's assertions are not thread-safe, so the workers only record a
 * status and their results; the checks happen on the main thread. */
#include <pthread.h>

#include "test_util.h"

enum { JOBS = 6 };

typedef struct job {
    const char *preset;   /* ship preset */
    const ihi_hull *hull; /* shared between jobs of the same preset */
    double rudder_deg;
    double thickness; /* 0: open water */
    int steps;
    /* results */
    int32_t status;
    ihi_state final;
    ihi_ice_field_stats stats;
} job;

static int32_t run_job(job *j)
{
    ihi_ship_def sd;
    int32_t st = ihi_preset_ship_def(j->preset, j->hull, &sd);
    if (st)
        return st;
    sd.initial.u = 2.0;
    ihi_ship *s = NULL;
    if ((st = ihi_ship_create(&sd, &s)))
        return st;
    double P;
    if (!(st = ihi_preset_power(j->preset, &P)))
        st = ihi_ship_set_propulsion(s, IHI_PROPULSION_POWER, P);
    if (!st)
        st = ihi_ship_set_rudder_order(s, j->rudder_deg * 3.14159265358979323846 / 180.0);
    ihi_ice_field *f = NULL;
    if (!st && j->thickness > 0.0) {
        ihi_hull_particulars p = {.struct_size = sizeof p};
        ihi_ice_field_def fd;
        level_ice_def(&fd, j->thickness); /* no assertions: safe on a worker thread */
        fd.seed = 11, fd.extent = IHI_ICE_HALF_PLANE;
        if (!(st = ihi_hull_get_particulars(j->hull, &p))) {
            fd.edge_x = p.x_fwd - 1.0;
            st = ihi_ice_field_create(&fd, &f);
        }
    }
    for (int i = 0; !st && i < j->steps; i++)
        st = f ? ihi_ship_step_in_ice(s, f, 0.02) : ihi_ship_step(s, 0.02);
    if (!st)
        st = ihi_ship_get_state(s, &j->final);
    j->stats.struct_size = sizeof j->stats;
    if (!st && f)
        st = ihi_ice_field_get_stats(f, &j->stats);
    ihi_ice_field_destroy(f);
    ihi_ship_destroy(s);
    return st;
}

static void *worker(void *arg)
{
    job *j = arg;
    j->status = run_job(j);
    return NULL;
}

static void make_jobs(job *jobs, ihi_hull *healy, ihi_hull *mackinaw)
{
#define JOB(p, hl, rudder, h, n)                                                             \
    {.preset = p, .hull = hl, .rudder_deg = rudder, .thickness = h, .steps = n}
    const job proto[JOBS] = {
        JOB("healy", healy, 10.0, 0.8, 1500),
        JOB("healy", healy, -10.0, 0.8, 1500), /* same hull, other side */
        JOB("healy", healy, 0.0, 1.2, 1500),
        JOB("mackinaw", mackinaw, 5.0, 0.5, 1500),
        JOB("mackinaw", mackinaw, 0.0, 0.0, 3000), /* open water */
        JOB("healy", healy, 20.0, 0.0, 3000),
    };
#undef JOB
    memcpy(jobs, proto, sizeof proto);
}

static void threads_match_serial_bits(void **state)
{
    (void)state;
    ihi_hull *healy = preset_hull("healy"), *mackinaw = preset_hull("mackinaw");
    job serial[JOBS], parallel[JOBS];
    make_jobs(serial, healy, mackinaw);
    make_jobs(parallel, healy, mackinaw);
    for (int i = 0; i < JOBS; i++)
        worker(&serial[i]);
    pthread_t th[JOBS];
    for (int i = 0; i < JOBS; i++)
        assert_int_equal(pthread_create(&th[i], NULL, worker, &parallel[i]), 0);
    for (int i = 0; i < JOBS; i++)
        assert_int_equal(pthread_join(th[i], NULL), 0);
    for (int i = 0; i < JOBS; i++) {
        ASSERT_OK(serial[i].status);
        ASSERT_OK(parallel[i].status);
        print_message("job %d %-8s rudder %+5.1f h %.1f: x0 %.6f y0 %.6f psi %.6f "
                      "breaks %d\n",
                      i, serial[i].preset, serial[i].rudder_deg, serial[i].thickness,
                      serial[i].final.x0, serial[i].final.y0, serial[i].final.psi,
                      (int)serial[i].stats.breaks);
        assert_memory_equal(&serial[i].final, &parallel[i].final, sizeof serial[i].final);
        assert_int_equal(serial[i].stats.bytes, parallel[i].stats.bytes);
        assert_int_equal(serial[i].stats.tiles, parallel[i].stats.tiles);
        assert_int_equal(serial[i].stats.breaks, parallel[i].stats.breaks);
        assert_int_equal(serial[i].stats.commits, parallel[i].stats.commits);
        assert_true(isfinite(serial[i].final.x0) && isfinite(serial[i].final.psi));
    }
    /* the jobs are not trivially alike: ice slowed and broke, turns turned */
    assert_true(serial[0].stats.breaks > 0 && serial[3].stats.breaks > 0);
    assert_true(serial[0].final.psi > 0.0 && serial[1].final.psi < 0.0);
    ihi_hull_destroy(mackinaw);
    ihi_hull_destroy(healy);
}

typedef struct reader {
    const ihi_ice_edges *e;
    int rounds;
    double sum; /* of every coordinate, every round */
    int32_t status;
} reader;

static void *read_edges(void *arg)
{
    reader *r = arg;
    int32_t np = 0;
    r->status = ihi_ice_edges_info(r->e, &np, NULL, NULL);
    for (int k = 0; k < r->rounds && r->status == IHI_OK; k++)
        for (int32_t i = 0; i < np && r->status == IHI_OK; i++) {
            const double *xy;
            int32_t n;
            r->status = ihi_ice_edges_polyline(r->e, i, &xy, &n, NULL);
            for (int32_t q = 0; q < 2 * n; q++)
                r->sum += xy[q];
        }
    return NULL;
}

/* A snapshot of the edges is read on another thread while the field it came from steps on: a
 * renderer's thread. Under TSan any shared write would fail; the sums agree with a serial read. */
static void edges_snapshot_read_while_stepping(void **state)
{
    (void)state;
    ihi_hull *h = preset_hull("healy");
    ihi_hull_particulars p = {.struct_size = sizeof p};
    ASSERT_OK(ihi_hull_get_particulars(h, &p));
    ihi_ice_field_def fd;
    level_ice_def(&fd, 1.0);
    fd.extent = IHI_ICE_HALF_PLANE, fd.edge_x = p.x_fwd + 1.0;
    ihi_ice_field *f = NULL;
    ASSERT_OK(ihi_ice_field_create(&fd, &f));
    ihi_ship_def sd;
    ASSERT_OK(ihi_preset_ship_def("healy", h, &sd));
    sd.initial.u = 3.0;
    ihi_ship *s = NULL;
    ASSERT_OK(ihi_ship_create(&sd, &s));
    for (int i = 0; i < 500; i++)
        ASSERT_OK(ihi_ship_step_in_ice(s, f, 0.02));
    ihi_ice_edges *e = NULL;
    ASSERT_OK(ihi_ice_field_get_polylines(f, -100.0, -100.0, 200.0, 100.0, &e));
    reader serial = {e, 50, 0.0, 0}, other = {e, 50, 0.0, 0};
    read_edges(&serial);
    pthread_t th;
    assert_int_equal(pthread_create(&th, NULL, read_edges, &other), 0);
    for (int i = 0; i < 500; i++) /* the field steps on meanwhile */
        ASSERT_OK(ihi_ship_step_in_ice(s, f, 0.02));
    assert_int_equal(pthread_join(th, NULL), 0);
    ASSERT_OK(serial.status);
    ASSERT_OK(other.status);
    assert_true(serial.sum != 0.0);
    ASSERT_NEAR(other.sum, serial.sum, 0.0);
    ihi_ice_edges_destroy(e);
    ihi_ship_destroy(s);
    ihi_ice_field_destroy(f);
    ihi_hull_destroy(h);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(threads_match_serial_bits),
                                       cmocka_unit_test(edges_snapshot_read_while_stepping)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
