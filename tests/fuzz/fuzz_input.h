/* The fuzz harnesses' reading of their input bytes. */
#ifndef IHI_FUZZ_INPUT_H
#define IHI_FUZZ_INPUT_H

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "ihi/ihi.h"

typedef struct src {
    const uint8_t *p;
    size_t n, i;
} src;

static inline uint8_t take_byte(src *s) { return s->i < s->n ? s->p[s->i++] : 0; }

/* either a raw double (NaN, Inf, huge) or a scaled small one, as the next
 * byte says: the raw ones probe validation, the scaled ones reach physics */
static inline double take_double(src *s, double scale)
{
    uint8_t mode = take_byte(s);
    uint64_t bits = 0;
    for (int k = 0; k < 8; k++)
        bits |= (uint64_t)take_byte(s) << (8 * k);
    if (mode < 32) {
        double d;
        memcpy(&d, &bits, sizeof d);
        return d;
    }
    return scale * ((double)(int32_t)(bits & 0xffffffffu) / 2147483648.0);
}

static inline void must_be_finite(const double *v, size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (!isfinite(v[i]))
            abort();
}

/* The hull def of the preset the next byte picks; NULL when there is none. */
static inline const char *take_preset_hull_def(src *s, ihi_hull_def *hd)
{
    int32_t np = ihi_preset_count();
    const char *name = ihi_preset_name(take_byte(s) % (np > 0 ? np : 1));
    if (name && ihi_preset_hull_def(name, hd) != IHI_OK)
        abort(); /* a listed preset always has a def */
    return name;
}

#endif
