/* libFuzzer harness: hull, ice-field and ship defs and a control sequence,
 * all from the input bytes, then steps, queries and commits. Any crash,
 * sanitizer report, leak, or a call that returns IHI_OK with a non-finite
 * state or force aborts. Errors returned with a status are fine: that is the
 * library refusing bad input, which is its job.
 *
 * Input layout (short inputs are padded with zeros):
 *   byte 0: preset index; bytes 1..: 8-byte doubles and 1-byte opcodes read
 *   in turn (see take_double / take_byte).
 * Build: cmake -DCMAKE_C_COMPILER=clang -DIHI_BUILD_FUZZ=ON (see docs/api.md). */
#include "fuzz_input.h"

static void check_state(const ihi_ship *ship)
{
    ihi_state st;
    if (ihi_ship_get_state(ship, &st) != IHI_OK)
        abort();
    const double v[] = {st.t, st.x0, st.y0, st.psi, st.u, st.v, st.r, st.rudder, st.rps};
    must_be_finite(v, sizeof v / sizeof v[0]);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    src s = {data, size, 0};
    ihi_hull_def hd;
    const char *name = take_preset_hull_def(&s, &hd);
    if (!name)
        return 0;
    uint8_t flags = take_byte(&s);
    if (flags & 1)
        hd.lpp *= 1.0 + take_double(&s, 0.5);
    if (flags & 2)
        hd.beam *= 1.0 + take_double(&s, 0.5);
    if (flags & 4)
        hd.draft_fore = take_double(&s, 20.0);
    ihi_hull *hull = NULL;
    if (ihi_hull_create(&hd, &hull) != IHI_OK)
        return 0;

    ihi_ship_def sd;
    if (ihi_preset_ship_def(name, hull, &sd) != IHI_OK)
        abort();
    sd.initial.u = take_double(&s, 8.0);
    sd.initial.v = take_double(&s, 2.0);
    sd.initial.r = take_double(&s, 0.05);
    ihi_ship *ship = NULL;
    if (ihi_ship_create(&sd, &ship) != IHI_OK) {
        ihi_hull_destroy(hull);
        return 0;
    }

    ihi_ice_field_def fd;
    ihi_ice_field_def_init(&fd);
    fd.thickness = take_double(&s, 3.0);
    fd.flexural_strength = 500e3 * (1.0 + take_double(&s, 0.9));
    fd.crushing_strength = 1.28e6;
    fd.friction = fabs(take_double(&s, 0.5));
    fd.seed = take_byte(&s);
    if (take_byte(&s) & 1) {
        ihi_hull_particulars p = {.struct_size = sizeof p};
        ihi_hull_get_particulars(hull, &p);
        fd.extent = IHI_ICE_HALF_PLANE;
        fd.edge_x = p.x_fwd + take_double(&s, 20.0);
    }
    ihi_ice_field *field = NULL;
    if (ihi_ice_field_create(&fd, &field) != IHI_OK)
        field = NULL;

    for (int op = 0; op < 48 && s.i < s.n; op++) {
        uint8_t code = take_byte(&s);
        double a = take_double(&s, 1.0);
        int32_t st = IHI_OK;
        switch (code % 8) {
        case 0:
            st = ihi_ship_step(ship, 0.05 * (1.0 + a));
            break;
        case 1:
            if (field)
                st = ihi_ship_step_in_ice(ship, field, 0.05 * (1.0 + a));
            break;
        case 2:
            st = ihi_ship_set_rudder_order(ship, 0.7 * a);
            break;
        case 3:
            st = ihi_ship_set_propulsion(ship, code / 8 % 3, fabs(a) * 2e7);
            break;
        case 4: {
            ihi_forces f = {.struct_size = sizeof f};
            ihi_state q;
            ihi_ship_get_state(ship, &q);
            q.v += a;
            st = field ? ihi_ship_query_forces_in_ice(ship, field, &q, &f)
                       : ihi_ship_query_forces(ship, &q, &f);
            if (st == IHI_OK) {
                const double v[] = {f.total[0], f.total[1], f.total[2]};
                must_be_finite(v, 3);
            }
            break;
        }
        case 5:
            if (field) {
                ihi_state q;
                ihi_ship_get_state(ship, &q);
                q.x0 += 50.0 * a;
                st = ihi_ice_field_commit(field, hull, &q, NULL);
            }
            break;
        case 6: {
            ihi_state q;
            ihi_ship_get_state(ship, &q);
            q.u = 10.0 * a;
            q.psi += a;
            st = ihi_ship_set_state(ship, &q);
            break;
        }
        default:
            st = ihi_ship_set_external_force(ship, 1e7 * a, 1e6 * a, 1e8 * a);
            break;
        }
        (void)st; /* a refusal is fine; the state must stay finite either way */
        check_state(ship);
    }
    ihi_ice_field_destroy(field);
    ihi_ship_destroy(ship);
    ihi_hull_destroy(hull);
    return 0;
}
