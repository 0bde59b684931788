/* The IHI ice-force solver's internal layout (THEORY 8). */
#ifndef IHI_ICE_INTERNAL_H
#define IHI_ICE_INTERNAL_H

#include "channel_geometry/channel.h"
#include "core/core.h"
#include "hull/hull_internal.h"
#include "ihi/ice.h"

typedef struct ihi__node_tmp {
    double px, py;      /* earth position */
    double d, h, area, fcr, fv, vn;
    int32_t contact, zone;
} ihi__node_tmp;

typedef struct ihi__zone {
    int32_t first, count; /* panels first .. first + count - 1 (mod n) */
    double area, fv, pf, cx, cy, vn, h, theta;
    int32_t failing;
} ihi__zone;

/* A shape of a commit: a cusp (disc) or a crush-clearing box. */
typedef struct ihi__shape {
    int32_t is_box;
    ihi__disc disc;
    ihi__box box;
    double r; /* bounding radius */
} ihi__shape;

struct ihi_ice_field {
    ihi_allocator alloc;
    ihi_ice_field_def def;  /* copy; table pointers point into owned copies */
    double *channel_copy, *grid_copy;
    size_t channel_bytes, grid_bytes;
    ihi__channel ch;
    double lc;              /* characteristic length at the nominal thickness */
    uint64_t rng;
    int32_t breaks, commits;
    /* scratch of one evaluation (the field is used by one thread at a time) */
    ihi__node_tmp *tmp;
    ihi__zone *zones;
    ihi__shape *shapes;
    int32_t scratch_cap;
    char err[IHI__MSG_CAP];
};

/* Evaluate the ice forces; fills the field's scratch (nodes and zones). */
IHI__HIDDEN int32_t ihi__ice_evaluate(const ihi_ice_field *f, const ihi_hull *h,
                                      const ihi_state *s, ihi_ice_forces *out, int32_t *nzones);
IHI__HIDDEN double ihi__ice_thickness(const ihi_ice_field *f, double x, double y);
IHI__HIDDEN double ihi__ice_strength_factor(const ihi_ice_field *f, double x, double y);
IHI__HIDDEN double ihi__char_length(double E, double h, double nu, double rho_w);

/* Buoyancy (THEORY 8.4) and clearing (8.5) of the broken ice around the hull. */
IHI__HIDDEN void ihi__ice_buoyancy(const ihi_ice_field *f, const ihi_hull *h, const ihi_state *s,
                                   double thickness, double coverage, double out[3]);
IHI__HIDDEN void ihi__ice_clearing(const ihi_ice_field *f, const ihi_hull *h, const ihi_state *s,
                                   double thickness, double coverage, double out[3]);

#endif
