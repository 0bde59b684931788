/// @file presets.h
/// Ready-made ships, reachable by name: a hull def and a ship def filled from
/// public particulars. Each preset's notes say where every value comes from
/// and which values are estimates. See docs/presets.md.
#ifndef IHI_PRESETS_H
#define IHI_PRESETS_H

#include "common.h"
#include "hull.h"
#include "ship.h"

#ifdef __cplusplus
extern "C" {
#endif

/// Number of presets.
IHI_API int32_t ihi_preset_count(void);
/// Name of preset `index` (0-based), or NULL out of range. Static storage.
IHI_API const char *ihi_preset_name(int32_t index);
/// Sources and estimates of a preset, or NULL for an unknown name. Static storage.
IHI_API const char *ihi_preset_notes(const char *name);
/// Fill *out (initialised here) with the preset's hull. IHI_ERR_NOT_FOUND for an unknown name.
IHI_API int32_t ihi_preset_hull_def(const char *name, ihi_hull_def *out);
/// Fill *out (initialised here) with the preset's manoeuvring model and set out->hull = hull
/// (required, else IHI_ERR_NULL; create it from ihi_preset_hull_def of the same name). The
/// initial state is at rest with the rudder amidships.
IHI_API int32_t ihi_preset_ship_def(const char *name, const ihi_hull *hull, ihi_ship_def *out);

/// Rated delivered power per propeller of a preset, W. IHI_ERR_UNSUPPORTED
/// for a preset without a torque model (the KVLCC2), IHI_ERR_NOT_FOUND for an
/// unknown name.
IHI_API int32_t ihi_preset_power(const char *name, double *power_per_propeller);

#ifdef __cplusplus
}
#endif
#endif
