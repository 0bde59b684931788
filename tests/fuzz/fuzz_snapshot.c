/* libFuzzer harness for snapshots: ihi_ice_field_restore and ihi_ship_restore fed arbitrary
 * buffers (mode 0) and valid ones mutated at places the input picks, with the checksum made
 * valid again so that the payload's own checks are reached (modes 1 and 2), including
 * changed counts, table capacities, slot states and lengths. A restore must fail with a
 * message naming the function, or succeed into a state the ship can step on from with finite
 * results; any crash, sanitizer report or leak aborts. After each input the handles go back
 * to the saved state, so every input starts from the same one.
 *
 * Input layout: a mode byte, a length byte, then (offset, value) pairs of bytes (see
 * fuzz_input.h for the reading). */
#include <stdio.h>

#include "fuzz_input.h"

static ihi_hull *hull;
static ihi_ship *ship;
static ihi_ice_field *field;
static unsigned char *good_field, *good_ship;
static size_t n_field, n_ship;

static void setup(void)
{
    ihi_hull_def hd;
    ihi_ship_def sd;
    ihi_ice_field_def fd;
    ihi_hull_particulars p = {.struct_size = sizeof p};
    if (ihi_preset_hull_def("terry_fox", &hd) || ihi_hull_create(&hd, &hull) ||
        ihi_preset_ship_def("terry_fox", hull, &sd))
        abort();
    sd.initial.u = 3.0;
    double P;
    if (ihi_ship_create(&sd, &ship) || ihi_preset_power("terry_fox", &P) ||
        ihi_ship_set_propulsion(ship, IHI_PROPULSION_POWER, P) ||
        ihi_ship_set_rudder_order(ship, 0.3) || ihi_hull_get_particulars(hull, &p))
        abort();
    ihi_ice_field_def_init(&fd);
    fd.thickness = 0.8, fd.flexural_strength = 500e3, fd.crushing_strength = 1.28e6;
    fd.extent = IHI_ICE_HALF_PLANE, fd.edge_x = p.x_fwd + 0.5;
    if (ihi_ice_field_create(&fd, &field))
        abort();
    for (int i = 0; i < 600; i++)
        if (ihi_ship_step_in_ice(ship, field, 0.05))
            abort();
    if (ihi_ice_field_save(field, NULL, 0, &n_field) || ihi_ship_save(ship, NULL, 0, &n_ship))
        abort();
    good_field = malloc(n_field), good_ship = malloc(n_ship);
    if (!good_field || !good_ship || ihi_ice_field_save(field, good_field, n_field, &n_field) ||
        ihi_ship_save(ship, good_ship, n_ship, &n_ship))
        abort();
}

/* the header's checksum of the payload (FNV-1a 64 from byte 48), made valid again */
static void reseal(unsigned char *b, size_t n)
{
    if (n < 48)
        return;
    uint64_t h = 1469598103934665603ULL, size = n - 48;
    for (size_t i = 48; i < n; i++)
        h = (h ^ b[i]) * 1099511628211ULL;
    memcpy(b + 16, &size, 8);
    memcpy(b + 24, &h, 8);
}

static void expect(const char *fn, int32_t st)
{
    const char *m = ihi_last_error();
    if (st < 0 && (!m[0] || strncmp(m, fn, strlen(fn)) != 0))
        abort(); /* an error without a message that names the function */
    if (st >= 0 && m[0])
        abort(); /* a success that left a message */
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (!field)
        setup();
    src s = {data, size, 0};
    uint8_t mode = take_byte(&s) % 3;
    int32_t st;
    if (mode == 0) { /* the raw input, as a field and as a ship */
        st = ihi_ice_field_restore(field, data, size);
        expect("ihi_ice_field_restore", st);
        st = ihi_ship_restore(ship, data, size);
        expect("ihi_ship_restore", st);
    } else {
        int is_field = mode == 1;
        size_t n = is_field ? n_field : n_ship;
        /* a length change (truncated or padded), then byte edits */
        int cut = (int)take_byte(&s) - 128;
        size_t m = cut < 0 && (size_t)(-cut) < n ? n + (size_t)cut : n + (size_t)(cut > 0 ? cut : 0);
        unsigned char *b = calloc(m > 0 ? m : 1, 1);
        if (!b)
            return 0;
        memcpy(b, is_field ? good_field : good_ship, m < n ? m : n);
        while (s.i + 3 <= s.n) {
            /* an offset in the first 4 KiB (the header, counts, table) or anywhere */
            uint32_t off = take_byte(&s) | (uint32_t)take_byte(&s) << 8;
            uint8_t v = take_byte(&s);
            if (m > 0)
                b[(off & 0x8000u ? off * 2654435761u : off) % m] ^= v;
        }
        reseal(b, m);
        st = is_field ? ihi_ice_field_restore(field, b, m) : ihi_ship_restore(ship, b, m);
        expect(is_field ? "ihi_ice_field_restore" : "ihi_ship_restore", st);
        free(b);
    }
    /* whatever was restored must step with finite results */
    for (int i = 0; i < 20; i++) {
        st = ihi_ship_step_in_ice(ship, field, 0.05);
        expect("ihi_ship_step_in_ice", st);
        if (st)
            break;
        ihi_state x;
        if (ihi_ship_get_state(ship, &x))
            abort();
        must_be_finite(&x.t, 9);
    }
    /* back to the saved state for the next input */
    if (ihi_ice_field_restore(field, good_field, n_field) ||
        ihi_ship_restore(ship, good_ship, n_ship))
        abort();
    return 0;
}
