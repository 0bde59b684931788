/* Save, restore and clone a ship's state (docs/api.md, "Snapshots"): the state (pose,
 * velocities, actuators), the orders (rudder, propulsion mode and value, pitch), the external
 * force and the forces its last step found at its end. Everything else of a ship is what it
 * was created from, which a restore checks through a fingerprint; the caches (open-water
 * margins, the last rps solve) start over, which changes no result. */
#include <math.h>
#include <string.h>

#include "core/snapshot.h"
#include "ship_internal.h"

static const char MAGIC[8] = {'I', 'H', 'I', 'S', 'H', 'I', 'P', 0};

static uint64_t fingerprint(const ihi_ship *s)
{
    double c[] = {s->L, s->d, s->rho, s->m, s->xg, s->izg, s->mx, s->my, s->jz, s->u_floor,
                  s->max_dt, s->def.rudder.max_angle, s->def.propeller.max_rps};
    int32_t k[] = {ihi_hull_waterline_count(s->hull), s->def.azimuth_count, s->def.propeller.count,
                   s->def.propeller.model, s->def.propeller.pitch_control, s->def.rudder.count,
                   s->def.integrator, s->def.ice_coupling, s->def.resistance.model};
    uint64_t h = ihi__fnv1a(IHI__FNV_START, c, sizeof c);
    return ihi__fnv1a(h, k, sizeof k);
}

static void write_state(const void *h, ihi__wbuf *w)
{
    const ihi_ship *s = h;
    ihi__put(w, &s->st, sizeof s->st);
    ihi__put_f64(w, s->rudder_order);
    ihi__put_i32(w, s->prop_mode);
    ihi__put_f64(w, s->prop_value);
    ihi__put_f64(w, s->pitch_order);
    ihi__put(w, s->ext, sizeof s->ext);
    ihi__put_i32(w, s->last_ok);
    ihi__put(w, &s->last, sizeof s->last);
    ihi__put(w, &s->az, sizeof s->az); /* the azimuthing units' actuators and orders */
    ihi__put(w, s->az_order, sizeof s->az_order);
    ihi__put(w, s->az_value, sizeof s->az_value);
    ihi__put(w, s->az_mode, sizeof s->az_mode);
}

static int32_t ship_save(const ihi_ship *s, void *buf, size_t cap, size_t *size)
{
    return ihi__snap_save(s, write_state, buf, cap, size, MAGIC, fingerprint(s), "ship");
}

static int32_t ship_restore(ihi_ship *s, const void *buf, size_t size)
{
    ihi__rbuf r;
    TRY(ihi__snap_open(buf, size, MAGIC, fingerprint(s), "ship", &r));
    ihi_state st;
    double ext[3];
    ihi_forces last;
    ihi__get(&r, &st, sizeof st);
    double rudder = ihi__get_f64(&r);
    int32_t mode = ihi__get_i32(&r);
    double value = ihi__get_f64(&r), pitch = ihi__get_f64(&r);
    ihi__get(&r, ext, sizeof ext);
    int32_t last_ok = ihi__get_i32(&r);
    ihi__get(&r, &last, sizeof last);
    ihi__az_act az;
    double az_order[IHI_MAX_AZIMUTHS], az_value[IHI_MAX_AZIMUTHS];
    int32_t az_mode[IHI_MAX_AZIMUTHS];
    ihi__get(&r, &az, sizeof az);
    ihi__get(&r, az_order, sizeof az_order);
    ihi__get(&r, az_value, sizeof az_value);
    ihi__get(&r, az_mode, sizeof az_mode);
    if (r.bad || r.at != r.n)
        return ihi__fail(NULL, 0, IHI_ERR_INCONSISTENT,
                         "the saved ship's state has %zu bytes, %zu expected", r.n,
                         r.at + (r.bad ? 1 : 0));
    /* what the setters would accept, and forces the library could have found */
    TRY(ihi__ship_check_state(s->err, sizeof s->err, &st, &s->def));
    const ihi_propeller_def *p = &s->def.propeller;
    int ok = isfinite(rudder) && fabs(rudder) <= ihi__ship_steer_limit(s) &&
             (mode == IHI_PROPULSION_RPS || mode == IHI_PROPULSION_POWER ||
              mode == IHI_PROPULSION_THRUST) &&
             isfinite(value) && isfinite(pitch) && isfinite(ext[0]) && isfinite(ext[1]) &&
             isfinite(ext[2]) && (last_ok == 0 || last_ok == 1);
    if (ok && ihi__ship_cpp(s))
        ok = pitch >= p->min_pitch_ratio && pitch <= p->max_pitch_ratio;
    for (int32_t i = 0; ok && i < IHI_MAX_AZIMUTHS; i++) {
        const ihi_azimuth_def *a = &s->def.azimuth[i];
        int used = i < s->def.azimuth_count;
        double lim = used ? a->max_angle : 0.0, nmax = used ? a->max_rps : 0.0;
        ok = fabs(az.angle[i]) <= lim && fabs(az_order[i]) <= lim && fabs(az.rps[i]) <= nmax &&
             isfinite(az_value[i]) &&
             (az_mode[i] == IHI_PROPULSION_RPS ? fabs(az_value[i]) <= nmax
                                               : az_mode[i] == IHI_PROPULSION_POWER &&
                                                     az_value[i] >= 0.0);
    }
    if (ok && last_ok) {
        enum { NV = (offsetof(ihi_forces, ice_clearing) - offsetof(ihi_forces, hull)) /
                        sizeof(double) + 3 };
        ok = last.struct_size == sizeof last && ihi__all_finite4(last.hull, NV) &&
             isfinite(last.speed);
    }
    if (!ok)
        return ihi__fail(NULL, 0, IHI_ERR_INCONSISTENT,
                         "the saved ship's orders, external force or forces are malformed");
    s->st = st;
    s->rudder_order = rudder, s->prop_mode = mode, s->prop_value = value;
    s->pitch_order = pitch;
    memcpy(s->ext, ext, sizeof ext);
    s->last = last, s->last_ok = last_ok;
    s->az = az;
    memcpy(s->az_order, az_order, sizeof az_order);
    memcpy(s->az_value, az_value, sizeof az_value);
    memcpy(s->az_mode, az_mode, sizeof az_mode);
    /* the next step finds its first stage again (the same bits), in whatever field */
    s->last_ice = NULL, s->last_uid = 0, s->last_version = 0;
    s->cache.valid = 0, s->cache.memo_ok = 0;
    s->rps_memo.ok = 0;
    return IHI_OK;
}

static int32_t ship_clone(const ihi_ship *s, ihi_ship **out)
{
    if (!out)
        return ihi__fail(NULL, 0, IHI_ERR_NULL, "out is NULL");
    *out = NULL;
    unsigned char buf[IHI__SNAP_HEADER + 2 * sizeof(ihi_forces) + 512];
    size_t n;
    TRY(ship_save(s, buf, sizeof buf, &n));
    ihi_ship *c = NULL;
    int32_t st = ihi__ship_create(&s->def, &c);
    if (st == IHI_OK)
        st = ship_restore(c, buf, n);
    if (st != IHI_OK) {
        if (c)
            ihi__ship_put(c);
        return st;
    }
    *out = c;
    return IHI_OK;
}


int32_t ihi_ship_save(const ihi_ship *ship, void *buffer, size_t capacity, size_t *size)
{
    SHIP_CALL(ship, 0, ship_save(ship, buffer, capacity, size));
}

int32_t ihi_ship_restore(ihi_ship *ship, const void *buffer, size_t size)
{
    SHIP_CALL(ship, 1, ship_restore(ship, buffer, size));
}

int32_t ihi_ship_clone(const ihi_ship *ship, ihi_ship **out)
{
    SHIP_CALL(ship, 0, ship_clone(ship, out));
}
