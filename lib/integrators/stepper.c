/* The table of integrators, by id (IHI_INTEGRATOR_* in ihi/ship.h). */
#include "integrator.h"

static const ihi__stepper *const steppers[] = {&ihi__stepper_rk4,
                                               &ihi__stepper_semi_implicit_euler};

const ihi__stepper *ihi__stepper_by_id(int32_t id)
{
    for (size_t i = 0; i < sizeof steppers / sizeof steppers[0]; i++)
        if (steppers[i]->id == id)
            return steppers[i];
    return NULL;
}
