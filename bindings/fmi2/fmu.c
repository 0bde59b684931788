/* An FMI 2.0 co-simulation FMU of a ship in level ice (docs/fmu.md), over libihi's public API:
 * one ship in its own ice field per instance, stepped in equal internal RK4 substeps of at most
 * internal_step per communication step, its state saved and restored through the library's
 * snapshots (ihi_ship_save, ihi_ice_field_save). Errors are fmi2Error with the library's
 * message through the logger, never a crash or an abort. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2_types.h"
#include "ihi/ihi.h"
#include "variables.h"

enum { ST_INSTANTIATED, ST_INIT, ST_STEP, ST_TERMINATED, ST_ERROR };

/* value references as enum constants */
#define VR_ENUM(name, vr, ...) VR_##name = vr,
enum { IHI_FMU_VARIABLES(VR_ENUM) VR_COUNT = 64 };

typedef struct instance {
    fmi2CallbackFunctions cb;
    char name[128];
    int state, logging;
    double time;
    double real[VR_COUNT];
    int integer[VR_COUNT];
    char preset[64];
    ihi_hull *hull;
    ihi_ship *ship;
    ihi_ice_field *ice;
    double full_power;
} instance;

static void logmsg(instance *c, fmi2Status st, const char *cat, const char *fmt, ...)
{
    if (!c || !c->cb.logger)
        return;
    char msg[1024], esc[2100];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    size_t k = 0; /* the message is the logger's format: its % doubled */
    for (size_t i = 0; msg[i] && k + 2 < sizeof esc; i++) {
        if (msg[i] == '%')
            esc[k++] = '%';
        esc[k++] = msg[i];
    }
    esc[k] = '\0';
    c->cb.logger(c->cb.componentEnvironment, c->name, st, cat, esc);
}

static fmi2Status fail(instance *c, const char *fmt, ...)
{
    char msg[1024];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    logmsg(c, fmi2Error, "logStatusError", "%s", msg);
    return fmi2Error;
}

static void set_starts(instance *c)
{
    memset(c->real, 0, sizeof c->real);
    memset(c->integer, 0, sizeof c->integer);
#define START(name, vr, T, ...) START_##T(name, vr, __VA_ARGS__)
#define START_R(name, vr, caus, var, ini, unit, start, text)                                 \
    if ((start)[0])                                                                          \
        c->real[vr] = atof(start);
#define START_I(name, vr, caus, var, ini, unit, start, text)                                 \
    if ((start)[0])                                                                          \
        c->integer[vr] = atoi(start);
#define START_S(name, vr, caus, var, ini, unit, start, text)                                 \
    snprintf(c->preset, sizeof c->preset, "%s", start);
    IHI_FMU_VARIABLES(START)
#undef START
#undef START_R
#undef START_I
#undef START_S
}

static void free_model(instance *c)
{
    ihi_ice_field_destroy(c->ice);
    ihi_ship_destroy(c->ship);
    ihi_hull_destroy(c->hull);
    c->ice = NULL, c->ship = NULL, c->hull = NULL;
}

/* the outputs at the ship's state */
static fmi2Status outputs(instance *c)
{
    ihi_state s;
    ihi_forces f = IHI_OUT_INIT(ihi_forces);
    if (ihi_ship_get_state(c->ship, &s) != IHI_OK)
        return fail(c, "%s", ihi_last_error());
    if (ihi_ship_get_last_forces(c->ship, &f) != IHI_OK &&
        ihi_ship_query_forces_in_ice(c->ship, c->ice, NULL, &f) != IHI_OK)
        return fail(c, "%s", ihi_last_error());
    double *o = c->real;
    o[VR_x0] = s.x0, o[VR_y0] = s.y0, o[VR_psi] = s.psi;
    o[VR_u] = s.u, o[VR_v] = s.v, o[VR_r] = s.r;
    o[VR_speed] = hypot(s.u, s.v), o[VR_rudder] = s.rudder, o[VR_rps] = s.rps;
    for (int k = 0; k < 3; k++) {
        o[VR_ice_X + k] = f.ice[k];
        o[VR_breaking_X + k] = f.ice_breaking[k];
        o[VR_buoyancy_X + k] = f.ice_buoyancy[k];
        o[VR_clearing_X + k] = f.ice_clearing[k];
    }
    o[VR_delivered_power] = f.delivered_power + f.azimuth_power;
    ihi_ice_field_stats fs = IHI_OUT_INIT(ihi_ice_field_stats);
    ihi_ice_field_get_stats(c->ice, &fs);
    c->integer[VR_breaks] = fs.breaks;
    return fmi2OK;
}

static fmi2Status build_model(instance *c)
{
    free_model(c);
    ihi_hull_def hd;
    ihi_ship_def sd;
    ihi_ice_field_def fd;
    if (ihi_preset_hull_def(c->preset, &hd) || ihi_hull_create(&hd, &c->hull) ||
        ihi_preset_ship_def(c->preset, c->hull, &sd))
        return fail(c, "%s", ihi_last_error());
    sd.initial.u = c->real[VR_u0];
    if (ihi_ship_create(&sd, &c->ship) != IHI_OK)
        return fail(c, "%s", ihi_last_error());
    c->full_power = 0.0;
    if (ihi_preset_power(c->preset, &c->full_power) != IHI_OK)
        c->full_power = 0.0;
    ihi_hull_particulars p = IHI_OUT_INIT(ihi_hull_particulars);
    ihi_hull_get_particulars(c->hull, &p);
    ihi_ice_field_def_init(&fd);
    fd.thickness = c->real[VR_thickness];
    fd.flexural_strength = c->real[VR_flexural_strength];
    fd.crushing_strength = c->real[VR_crushing_strength];
    fd.friction = c->real[VR_friction];
    fd.seed = (uint64_t)c->integer[VR_seed];
    fd.extent = IHI_ICE_HALF_PLANE, fd.edge_x = p.x_fwd + c->real[VR_edge_ahead];
    if (ihi_ice_field_create(&fd, &c->ice) != IHI_OK)
        return fail(c, "%s", ihi_last_error());
    if (!(c->real[VR_internal_step] > 0.0))
        return fail(c, "internal_step must be > 0 s, got %g", c->real[VR_internal_step]);
    return outputs(c);
}

/* the inputs into the ship's orders */
static fmi2Status apply_inputs(instance *c)
{
    const double *i = c->real;
    if (ihi_ship_set_rudder_order(c->ship, i[VR_rudder_order]) != IHI_OK)
        return fail(c, "%s", ihi_ship_last_error(c->ship));
    int32_t st;
    if (c->integer[VR_propulsion_mode] == 0)
        st = ihi_ship_set_propulsion(c->ship, IHI_PROPULSION_RPS, i[VR_rps_order]);
    else if (c->integer[VR_propulsion_mode] == 1)
        st = ihi_ship_set_propulsion(c->ship, IHI_PROPULSION_POWER,
                                     i[VR_power_fraction] * c->full_power);
    else
        return fail(c, "propulsion_mode must be 0 (rps) or 1 (power), got %d",
                    c->integer[VR_propulsion_mode]);
    if (st != IHI_OK)
        return fail(c, "%s", ihi_ship_last_error(c->ship));
    if (ihi_ship_set_external_force(c->ship, i[VR_external_X], i[VR_external_Y],
                                    i[VR_external_N]) != IHI_OK)
        return fail(c, "%s", ihi_ship_last_error(c->ship));
    return fmi2OK;
}

/* ---- the fmi2 functions ---- */

FMI2_EXPORT const char *fmi2GetTypesPlatform(void) { return "default"; }
FMI2_EXPORT const char *fmi2GetVersion(void) { return "2.0"; }

FMI2_EXPORT fmi2Component fmi2Instantiate(fmi2String name, fmi2Type type, fmi2String guid,
                                          fmi2String location, const fmi2CallbackFunctions *cb,
                                          fmi2Boolean visible, fmi2Boolean logging)
{
    (void)location, (void)visible;
    if (!cb || type != fmi2CoSimulation || !guid || strcmp(guid, IHI_FMU_GUID) != 0) {
        if (cb && cb->logger)
            cb->logger(cb->componentEnvironment, name ? name : "", fmi2Error, "logStatusError",
                       "fmi2Instantiate: co-simulation only, with this FMU's GUID");
        return NULL;
    }
    instance *c = calloc(1, sizeof *c);
    if (!c)
        return NULL;
    memcpy((void *)&c->cb, cb, sizeof c->cb);
    snprintf(c->name, sizeof c->name, "%s", name ? name : "");
    c->logging = logging;
    set_starts(c);
    c->state = ST_INSTANTIATED;
    return c;
}

FMI2_EXPORT void fmi2FreeInstance(fmi2Component comp)
{
    instance *c = comp;
    if (!c)
        return;
    free_model(c);
    free(c);
}

FMI2_EXPORT fmi2Status fmi2SetDebugLogging(fmi2Component comp, fmi2Boolean on, size_t n,
                                           const fmi2String cats[])
{
    (void)n, (void)cats;
    if (!comp)
        return fmi2Error;
    ((instance *)comp)->logging = on;
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2SetupExperiment(fmi2Component comp, fmi2Boolean tol_defined,
                                           fmi2Real tol, fmi2Real start, fmi2Boolean stop_defined,
                                           fmi2Real stop)
{
    (void)tol_defined, (void)tol, (void)stop_defined, (void)stop;
    instance *c = comp;
    if (!c)
        return fmi2Error;
    if (c->state != ST_INSTANTIATED)
        return fail(c, "fmi2SetupExperiment is allowed only after fmi2Instantiate");
    c->time = start;
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2EnterInitializationMode(fmi2Component comp)
{
    instance *c = comp;
    if (!c)
        return fmi2Error;
    if (c->state != ST_INSTANTIATED)
        return fail(c, "fmi2EnterInitializationMode is allowed only after fmi2Instantiate");
    c->state = ST_INIT;
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2ExitInitializationMode(fmi2Component comp)
{
    instance *c = comp;
    if (!c)
        return fmi2Error;
    if (c->state != ST_INIT)
        return fail(c, "fmi2ExitInitializationMode is allowed only in initialization mode");
    fmi2Status st = build_model(c);
    if (st == fmi2OK)
        st = apply_inputs(c);
    c->state = st == fmi2OK ? ST_STEP : ST_ERROR;
    return st;
}

FMI2_EXPORT fmi2Status fmi2Terminate(fmi2Component comp)
{
    instance *c = comp;
    if (!c)
        return fmi2Error;
    if (c->state != ST_STEP && c->state != ST_INIT)
        return fail(c, "fmi2Terminate is allowed only in step or initialization mode");
    c->state = ST_TERMINATED;
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2Reset(fmi2Component comp)
{
    instance *c = comp;
    if (!c)
        return fmi2Error;
    free_model(c);
    set_starts(c);
    c->time = 0.0;
    c->state = ST_INSTANTIATED;
    return fmi2OK;
}

/* the kind and causality of a value reference, from the table */
typedef struct vinfo {
    char type, causality;
    int known;
} vinfo;
static vinfo info_of(fmi2ValueReference vr)
{
#define INFO(name, ref, T, caus, ...)                                                        \
    if (vr == (ref))                                                                         \
        return (vinfo){#T[0], #caus[0], 1};
    IHI_FMU_VARIABLES(INFO)
#undef INFO
    return (vinfo){0, 0, 0};
}

static fmi2Status check_vr(instance *c, fmi2ValueReference vr, char type, int set)
{
    vinfo v = info_of(vr);
    if (!v.known || v.type != type)
        return fail(c, "value reference %u is not a %s variable of this FMU", vr,
                    type == 'R' ? "Real" : type == 'I' ? "Integer" : "String");
    if (set && v.causality == 'O')
        return fail(c, "value reference %u is an output: it cannot be set", vr);
    if (set && v.causality == 'P' && c->state != ST_INSTANTIATED && c->state != ST_INIT)
        return fail(c, "value reference %u is a fixed parameter: set it before "
                       "fmi2ExitInitializationMode",
                    vr);
    if (c->state == ST_ERROR)
        return fail(c, "the instance is in error");
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2GetReal(fmi2Component comp, const fmi2ValueReference vr[], size_t n,
                                   fmi2Real value[])
{
    instance *c = comp;
    if (!c || (n && (!vr || !value)))
        return fmi2Error;
    for (size_t i = 0; i < n; i++) {
        if (check_vr(c, vr[i], 'R', 0) != fmi2OK)
            return fmi2Error;
        value[i] = c->real[vr[i]];
    }
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2GetInteger(fmi2Component comp, const fmi2ValueReference vr[],
                                      size_t n, fmi2Integer value[])
{
    instance *c = comp;
    if (!c || (n && (!vr || !value)))
        return fmi2Error;
    for (size_t i = 0; i < n; i++) {
        if (check_vr(c, vr[i], 'I', 0) != fmi2OK)
            return fmi2Error;
        value[i] = c->integer[vr[i]];
    }
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2GetBoolean(fmi2Component comp, const fmi2ValueReference vr[],
                                      size_t n, fmi2Boolean value[])
{
    (void)vr, (void)value;
    return n ? fail(comp, "this FMU has no Boolean variables") : fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2GetString(fmi2Component comp, const fmi2ValueReference vr[], size_t n,
                                     fmi2String value[])
{
    instance *c = comp;
    if (!c || (n && (!vr || !value)))
        return fmi2Error;
    for (size_t i = 0; i < n; i++) {
        if (check_vr(c, vr[i], 'S', 0) != fmi2OK)
            return fmi2Error;
        value[i] = c->preset;
    }
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2SetReal(fmi2Component comp, const fmi2ValueReference vr[], size_t n,
                                   const fmi2Real value[])
{
    instance *c = comp;
    if (!c || (n && (!vr || !value)))
        return fmi2Error;
    for (size_t i = 0; i < n; i++) {
        if (check_vr(c, vr[i], 'R', 1) != fmi2OK)
            return fmi2Error;
        if (!isfinite(value[i]))
            return fail(c, "value reference %u: %g is not finite", vr[i], value[i]);
        c->real[vr[i]] = value[i];
    }
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2SetInteger(fmi2Component comp, const fmi2ValueReference vr[],
                                      size_t n, const fmi2Integer value[])
{
    instance *c = comp;
    if (!c || (n && (!vr || !value)))
        return fmi2Error;
    for (size_t i = 0; i < n; i++) {
        if (check_vr(c, vr[i], 'I', 1) != fmi2OK)
            return fmi2Error;
        c->integer[vr[i]] = value[i];
    }
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2SetBoolean(fmi2Component comp, const fmi2ValueReference vr[],
                                      size_t n, const fmi2Boolean value[])
{
    (void)vr, (void)value;
    return n ? fail(comp, "this FMU has no Boolean variables") : fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2SetString(fmi2Component comp, const fmi2ValueReference vr[], size_t n,
                                     const fmi2String value[])
{
    instance *c = comp;
    if (!c || (n && (!vr || !value)))
        return fmi2Error;
    for (size_t i = 0; i < n; i++) {
        if (check_vr(c, vr[i], 'S', 1) != fmi2OK)
            return fmi2Error;
        if (!value[i] || strlen(value[i]) >= sizeof c->preset)
            return fail(c, "preset: a name of at most %d characters is needed",
                        (int)sizeof c->preset - 1);
        snprintf(c->preset, sizeof c->preset, "%s", value[i]);
    }
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2DoStep(fmi2Component comp, fmi2Real t, fmi2Real h,
                                  fmi2Boolean no_set_prior)
{
    (void)no_set_prior;
    instance *c = comp;
    if (!c)
        return fmi2Error;
    if (c->state != ST_STEP)
        return fail(c, "fmi2DoStep is allowed only in step mode (after "
                       "fmi2ExitInitializationMode)");
    if (!(h > 0.0) || fabs(t - c->time) > 1e-9 * (1.0 + fabs(t)))
        return fail(c, "fmi2DoStep at t = %.17g s with h = %g s: the instance is at t = %.17g s "
                       "and h must be > 0",
                    t, h, c->time);
    if (apply_inputs(c) != fmi2OK) {
        c->state = ST_ERROR;
        return fmi2Error;
    }
    /* equal substeps of at most internal_step */
    double dt_max = c->real[VR_internal_step];
    long n = (long)ceil(h / dt_max - 1e-9);
    if (n < 1)
        n = 1;
    double dt = h / (double)n;
    for (long k = 0; k < n; k++)
        if (ihi_ship_step_in_ice(c->ship, c->ice, dt) != IHI_OK) {
            c->state = ST_ERROR;
            return fail(c, "%s", ihi_ship_last_error(c->ship));
        }
    c->time = t + h;
    return outputs(c);
}

FMI2_EXPORT fmi2Status fmi2CancelStep(fmi2Component comp)
{
    return fail(comp, "fmi2CancelStep: steps are synchronous");
}

FMI2_EXPORT fmi2Status fmi2GetStatus(fmi2Component comp, const fmi2StatusKind s, fmi2Status *v)
{
    (void)s, (void)v;
    return fail(comp, "fmi2GetStatus: steps are synchronous");
}
FMI2_EXPORT fmi2Status fmi2GetRealStatus(fmi2Component comp, const fmi2StatusKind s, fmi2Real *v)
{
    instance *c = comp;
    if (c && s == fmi2LastSuccessfulTime && v) {
        *v = c->time;
        return fmi2OK;
    }
    return fail(c, "fmi2GetRealStatus: only fmi2LastSuccessfulTime");
}
FMI2_EXPORT fmi2Status fmi2GetIntegerStatus(fmi2Component comp, const fmi2StatusKind s,
                                            fmi2Integer *v)
{
    (void)s, (void)v;
    return fail(comp, "fmi2GetIntegerStatus: not provided");
}
FMI2_EXPORT fmi2Status fmi2GetBooleanStatus(fmi2Component comp, const fmi2StatusKind s,
                                            fmi2Boolean *v)
{
    (void)s, (void)v;
    return fail(comp, "fmi2GetBooleanStatus: not provided");
}
FMI2_EXPORT fmi2Status fmi2GetStringStatus(fmi2Component comp, const fmi2StatusKind s,
                                           fmi2String *v)
{
    (void)s, (void)v;
    return fail(comp, "fmi2GetStringStatus: not provided");
}

FMI2_EXPORT fmi2Status fmi2SetRealInputDerivatives(fmi2Component comp,
                                                   const fmi2ValueReference vr[], size_t n,
                                                   const fmi2Integer order[],
                                                   const fmi2Real value[])
{
    (void)vr, (void)n, (void)order, (void)value;
    return fail(comp, "fmi2SetRealInputDerivatives: not supported (canInterpolateInputs false)");
}
FMI2_EXPORT fmi2Status fmi2GetRealOutputDerivatives(fmi2Component comp,
                                                    const fmi2ValueReference vr[], size_t n,
                                                    const fmi2Integer order[], fmi2Real value[])
{
    (void)vr, (void)n, (void)order, (void)value;
    return fail(comp, "fmi2GetRealOutputDerivatives: not supported (maxOutputDerivativeOrder 0)");
}
FMI2_EXPORT fmi2Status fmi2GetDirectionalDerivative(fmi2Component comp,
                                                    const fmi2ValueReference u[], size_t nu,
                                                    const fmi2ValueReference z[], size_t nz,
                                                    const fmi2Real du[], fmi2Real dz[])
{
    (void)u, (void)nu, (void)z, (void)nz, (void)du, (void)dz;
    return fail(comp, "fmi2GetDirectionalDerivative: not supported");
}

/* ---- FMU state: the instance's values, mode and time, and the library's snapshots ---- */

#define STATE_MAGIC 0x49484946u /* "IHIF" */
typedef struct blob {
    unsigned magic;
    int state;
    double time;
    double real[VR_COUNT];
    int integer[VR_COUNT];
    char preset[64];
    size_t nship, nice; /* the snapshots that follow */
} blob;

static size_t blob_size(const blob *b) { return sizeof *b + b->nship + b->nice; }

FMI2_EXPORT fmi2Status fmi2GetFMUstate(fmi2Component comp, fmi2FMUstate *out)
{
    instance *c = comp;
    if (!c || !out)
        return fmi2Error;
    if (c->state != ST_STEP)
        return fail(c, "fmi2GetFMUstate: available in step mode");
    size_t ns, ni;
    if (ihi_ship_save(c->ship, NULL, 0, &ns) || ihi_ice_field_save(c->ice, NULL, 0, &ni))
        return fail(c, "%s", ihi_last_error());
    blob *b = *out && ((blob *)*out)->magic == STATE_MAGIC ? *out : NULL;
    if (b && (b->nship != ns || b->nice != ni)) { /* a reused state of another size */
        free(b);
        b = NULL;
    }
    if (!b)
        b = malloc(sizeof *b + ns + ni);
    if (!b)
        return fail(c, "out of memory for the FMU state (%zu bytes)", sizeof *b + ns + ni);
    b->magic = STATE_MAGIC, b->state = c->state, b->time = c->time;
    memcpy(b->real, c->real, sizeof b->real);
    memcpy(b->integer, c->integer, sizeof b->integer);
    memcpy(b->preset, c->preset, sizeof b->preset);
    b->nship = ns, b->nice = ni;
    unsigned char *p = (unsigned char *)(b + 1);
    if (ihi_ship_save(c->ship, p, ns, &ns) || ihi_ice_field_save(c->ice, p + ns, ni, &ni)) {
        free(b);
        return fail(c, "%s", ihi_last_error());
    }
    *out = b;
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2SetFMUstate(fmi2Component comp, fmi2FMUstate s)
{
    instance *c = comp;
    const blob *b = s;
    if (!c || !b || b->magic != STATE_MAGIC)
        return fail(c, "fmi2SetFMUstate: not a state of this FMU");
    if (c->state != ST_STEP || strcmp(b->preset, c->preset) != 0)
        return fail(c, "fmi2SetFMUstate: the instance must be in step mode with the state's "
                       "preset");
    const unsigned char *p = (const unsigned char *)(b + 1);
    if (ihi_ship_restore(c->ship, p, b->nship) != IHI_OK ||
        ihi_ice_field_restore(c->ice, p + b->nship, b->nice) != IHI_OK)
        return fail(c, "fmi2SetFMUstate: %s", ihi_last_error());
    c->time = b->time;
    memcpy(c->real, b->real, sizeof c->real);
    memcpy(c->integer, b->integer, sizeof c->integer);
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2FreeFMUstate(fmi2Component comp, fmi2FMUstate *s)
{
    (void)comp;
    if (s && *s) {
        free(*s);
        *s = NULL;
    }
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2SerializedFMUstateSize(fmi2Component comp, fmi2FMUstate s, size_t *n)
{
    const blob *b = s;
    if (!b || !n || b->magic != STATE_MAGIC)
        return fail(comp, "fmi2SerializedFMUstateSize: not a state of this FMU");
    *n = blob_size(b);
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2SerializeFMUstate(fmi2Component comp, fmi2FMUstate s, fmi2Byte out[],
                                             size_t n)
{
    const blob *b = s;
    if (!b || !out || b->magic != STATE_MAGIC || n < blob_size(b))
        return fail(comp, "fmi2SerializeFMUstate: not a state of this FMU, or %zu bytes short",
                    b ? blob_size(b) - (n < blob_size(b) ? n : blob_size(b)) : (size_t)0);
    memcpy(out, b, blob_size(b));
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2DeSerializeFMUstate(fmi2Component comp, const fmi2Byte in[], size_t n,
                                               fmi2FMUstate *s)
{
    blob head;
    if (!in || !s || n < sizeof head)
        return fail(comp, "fmi2DeSerializeFMUstate: %zu bytes are not a state of this FMU", n);
    memcpy(&head, in, sizeof head);
    if (head.magic != STATE_MAGIC || head.nship > n || head.nice > n ||
        blob_size(&head) != n || memchr(head.preset, 0, sizeof head.preset) == NULL)
        return fail(comp, "fmi2DeSerializeFMUstate: %zu bytes are not a state of this FMU", n);
    blob *b = malloc(n);
    if (!b)
        return fail(comp, "out of memory for the FMU state");
    memcpy(b, in, n);
    *s = b; /* the library's snapshots inside are checked when it is set */
    return fmi2OK;
}
