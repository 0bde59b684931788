/// @file ihi.h
/// Umbrella header of libihi: ship manoeuvring in level ice.
#ifndef IHI_IHI_H
#define IHI_IHI_H
#include "common.h"
#include "ihi/version.h"
#include "hull.h"
#include "ship.h"
#include "models.h"
#include "presets.h"
#include "manoeuvre.h"
#include "ice.h"
#endif
