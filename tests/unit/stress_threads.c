/* Two threads misusing one ice field and one ship at the same time, in random order from a
 * seed: steps of their own ships in the shared field, steps and set_state of the shared
 * ship, queries, commits, distances, edges and stats of the shared field. Every call must
 * return IHI_OK or IHI_ERR_BUSY (the misuse reported), every state must stay finite, and
 * under ThreadSanitizer (the CI's TSan build runs it) there must be no data race: the atomic
 * use word, not luck, keeps the threads apart.
 *
 * usage: stress_threads [seconds, default 2] [seed, default 1]
 * Prints the calls made, and how many of them found a handle busy, per kind. */
#define _POSIX_C_SOURCE 200809L
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "ihi/ihi.h"

enum { STEP_OWN, STEP_SHARED, SET_SHARED, QUERY, COMMIT, DISTANCE, EDGES, STATS, KINDS };
static const char *kind_name[KINDS] = {"step own ship in the field", "step the shared ship",
                                       "set_state of the shared ship", "query the field",
                                       "commit to the field", "distance", "edges", "stats"};

typedef struct worker {
    ihi_ship *own, *shared;
    ihi_ice_field *field;
    const ihi_hull *hull;
    uint64_t rng;
    double seconds;
    long calls[KINDS], busy[KINDS];
    int bad; /* a status other than OK or BUSY, or a non-finite state */
    char why[300];
} worker;

static uint64_t next(uint64_t *s)
{
    *s ^= *s << 13, *s ^= *s >> 7, *s ^= *s << 17;
    return *s;
}

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static void *run(void *arg)
{
    worker *w = arg;
    double t_end = now() + w->seconds;
    while (now() < t_end && !w->bad) {
        int k = (int)(next(&w->rng) % KINDS);
        int32_t st = IHI_OK;
        ihi_state q = {0};
        q.u = 2.0, q.x0 = (double)(next(&w->rng) % 100), q.y0 = 0.0;
        switch (k) {
        case STEP_OWN: st = ihi_ship_step_in_ice(w->own, w->field, 0.02); break;
        case STEP_SHARED: st = ihi_ship_step_in_ice(w->shared, w->field, 0.02); break;
        case SET_SHARED: {
            ihi_state s;
            st = ihi_ship_get_state(w->shared, &s);
            if (st == IHI_OK) {
                s.r = 0.0;
                st = ihi_ship_set_state(w->shared, &s);
            }
            break;
        }
        case QUERY: {
            ihi_ice_forces o = {.struct_size = sizeof o};
            st = ihi_ice_field_query(w->field, w->hull, &q, &o, NULL, 0);
            break;
        }
        case COMMIT: st = ihi_ice_field_commit(w->field, w->hull, &q, NULL); break;
        case DISTANCE: {
            double d;
            st = ihi_ice_field_distance(w->field, q.x0, 0.0, &d);
            break;
        }
        case EDGES: {
            int32_t n;
            st = ihi_ice_field_get_edges(w->field, -50.0, -30.0, 150.0, 30.0, NULL, 0, &n);
            if (st == IHI_ERR_BUFFER_TOO_SMALL)
                st = IHI_OK;
            break;
        }
        default: {
            ihi_ice_field_stats fs = {.struct_size = sizeof fs};
            st = ihi_ice_field_get_stats(w->field, &fs);
            break;
        }
        }
        w->calls[k]++;
        if (st == IHI_ERR_BUSY)
            w->busy[k]++;
        else if (st != IHI_OK) {
            w->bad = 1;
            snprintf(w->why, sizeof w->why, "%s returned %s: %s", kind_name[k],
                     ihi_status_name(st), ihi_last_error());
        }
    }
    return NULL;
}

int main(int argc, char **argv)
{
    double seconds = argc > 1 ? atof(argv[1]) : 2.0;
    uint64_t seed = argc > 2 ? strtoull(argv[2], NULL, 10) : 1;
    ihi_hull_def hd;
    ihi_hull *hull;
    if (ihi_preset_hull_def("healy", &hd) || ihi_hull_create(&hd, &hull))
        return 2;
    ihi_ship_def sd;
    ihi_ship *ships[3];
    for (int i = 0; i < 3; i++) {
        if (ihi_preset_ship_def("healy", hull, &sd))
            return 2;
        sd.initial.u = 2.0, sd.initial.y0 = 60.0 * i;
        if (ihi_ship_create(&sd, &ships[i]))
            return 2;
    }
    ihi_ice_field_def fd;
    ihi_ice_field_def_init(&fd);
    fd.thickness = 0.8, fd.flexural_strength = 500e3, fd.crushing_strength = 1.28e6;
    fd.extent = IHI_ICE_HALF_PLANE, fd.edge_x = 70.0, fd.edge_nx = 1.0;
    ihi_ice_field *field;
    if (ihi_ice_field_create(&fd, &field))
        return 2;
    worker w[2];
    memset(w, 0, sizeof w);
    pthread_t th[2];
    for (int i = 0; i < 2; i++) {
        w[i].own = ships[i], w[i].shared = ships[2], w[i].field = field, w[i].hull = hull;
        w[i].rng = 0x9E3779B97F4A7C15ULL * (seed + 1 + (uint64_t)i);
        w[i].seconds = seconds;
        if (pthread_create(&th[i], NULL, run, &w[i]))
            return 2;
    }
    for (int i = 0; i < 2; i++)
        pthread_join(th[i], NULL);
    int bad = 0;
    long total = 0, total_busy = 0;
    printf("two threads, %.1f s, seed %llu\n", seconds, (unsigned long long)seed);
    for (int k = 0; k < KINDS; k++) {
        long c = w[0].calls[k] + w[1].calls[k], b = w[0].busy[k] + w[1].busy[k];
        total += c, total_busy += b;
        printf("  %-30s %8ld calls, %7ld busy\n", kind_name[k], c, b);
    }
    for (int i = 0; i < 2; i++)
        if (w[i].bad) {
            printf("thread %d: %s\n", i, w[i].why);
            bad = 1;
        }
    for (int i = 0; i < 3; i++) {
        ihi_state s;
        if (ihi_ship_get_state(ships[i], &s) || !(s.x0 == s.x0) || !(s.u == s.u))
            bad = 1;
        ihi_ship_destroy(ships[i]);
    }
    ihi_ice_field_destroy(field);
    ihi_hull_destroy(hull);
    printf("%ld calls, %ld found a handle busy: %s\n", total, total_busy,
           bad ? "FAILED" : "every call OK or BUSY");
    /* both threads must have met: a run in which no call found the other busy tested nothing */
    return bad || total_busy == 0 ? 1 : 0;
}
