/// @file hull.h
/// The hull handle: a ship design's principal particulars and the waterline
/// geometry used by the ice model. A hull is immutable once created.
///
/// Frames: body frame at midship of L_pp (half way between the perpendiculars),
/// x forward, y to starboard, z down. The forward perpendicular is where the
/// stem crosses the design waterline, so the waterline's forward end is at
/// x = +L_pp/2 for a parametric hull.
#ifndef IHI_HULL_H
#define IHI_HULL_H

#include "common.h"

#ifdef __cplusplus
extern "C" {
#endif

/// Opaque hull handle. Reference counted: a ship created on a hull keeps it
/// alive, so the user may destroy the hull and its ships in any order.
typedef struct ihi_hull ihi_hull;

/// How the waterline polygon is built.
enum {
    IHI_WATERLINE_PARAMETRIC = 0, ///< from ihi_hull_def.bow (icebreaker bow, midbody, stern)
    IHI_WATERLINE_OFFSETS = 1     ///< from ihi_hull_def.offsets (half-breadth table)
};

/// Half-breadth table of the waterline, one row per station, stations
/// strictly increasing from aft to forward. The table is copied at create.
typedef struct ihi_offsets_table {
    const double *x;            ///< station position, m from midship, forward positive
    const double *half_breadth; ///< waterline half-breadth, m, >= 0 (0 allowed at the two ends only)
    const double *slope;        ///< hull slope at the station, rad, (0, pi/2]: the angle of the hull surface from the horizontal in the vertical plane of the waterline's normal there (the normal-plane angle; pi/2 = a vertical side); at the stem this is Lindqvist's psi = atan(tan(stem angle) / sin(entrance half-angle)), not the stem angle measured in the centreline plane
    int32_t count;              ///< number of stations, >= 2
} ihi_offsets_table;

/// Parametric icebreaker waterline: a bow that runs from the stem (entrance
/// half-angle `entrance_angle`) tangentially into a parallel midbody of full
/// beam, and a stern that narrows to a transom. See docs/theory.md, "Hull
/// waterline". A length of 0 means "estimate" (documented defaults).
typedef struct ihi_bow_def {
    double stem_angle;              ///< stem angle from the horizontal, rad, (0, pi/2]; default 25 deg
    double entrance_angle;          ///< waterline half-angle at the stem, rad, (0, pi/2); default 30 deg
    double side_slope;              ///< slope of the midbody side from the horizontal, rad, (0, pi/2]; default pi/2
    double parallel_midbody_length; ///< m, >= 0; 0 means 0.35 L_wl
    double stern_length;            ///< m, > 0 (0 means 0.20 L_wl): aft end of midbody to transom
    double stern_angle;             ///< waterline half-angle at the transom, rad, [0, pi/2); default 20 deg
    double transom_breadth_ratio;   ///< transom half-breadth / (B/2), [0, 1); default 0.6
    double stern_slope;             ///< an icebreaking stern's slope from the horizontal at the transom, rad, [0, pi/2] (a double-acting ship's stern); along the stern run it is Lindqvist's normal angle of it, as on the bow; default 0 = the side slope (a vertical stern)
} ihi_bow_def;

/// Everything needed to create a hull. Fill with ihi_hull_def_init(), then
/// set fields. A field documented "0 = estimate" is estimated when 0 and the
/// estimate is readable through ihi_hull_get_particulars().
typedef struct ihi_hull_def {
    uint32_t struct_size;       ///< set by ihi_hull_def_init(); sizeof(ihi_hull_def)
    ihi_allocator allocator;    ///< memory hook; zero = C library
    double lpp;                 ///< length between perpendiculars, m, > 0
    double lwl;                 ///< waterline length, m; 0 = L_pp (parametric) or offsets extent
    double beam;                ///< moulded beam at the waterline, m, > 0
    double draft_fore;          ///< draught at the forward perpendicular, m, > 0
    double draft_aft;           ///< draught at the aft perpendicular, m, > 0
    double depth;               ///< moulded depth, m; 0 = unknown (not checked), else > max draught
    double displacement_volume; ///< m^3; 0 = from cb
    double cb;                  ///< block coefficient on L_pp, B, mean T, (0, 1]; 0 = from volume
    double cm;                  ///< midship section coefficient, (0, 1]; 0 = estimate (Kerlen)
    double cwp;                 ///< waterplane area coefficient, (0, 1]; 0 = estimate (Schneekluth)
    double lcb;                 ///< longitudinal centre of buoyancy, % of L_pp forward of midship, (-10, 10)
    double xg;                  ///< centre of gravity, m forward of midship
    double kzz;                 ///< yaw radius of gyration about G, m; 0 = 0.25 L_pp
    double wetted_surface;      ///< wetted hull surface, m^2; 0 = Holtrop-Mennen estimate
    double bulb_area;           ///< transverse bulb area A_BT at the FP, m^2, >= 0
    double bulb_centre_height;  ///< height of the bulb's centre above keel h_B, m, >= 0
    double transom_area;        ///< immersed transom area A_T at rest, m^2, >= 0
    double stern_coefficient;   ///< Holtrop C_stern: -25 pram, -10 V, 0 normal, +10 U sections
    double half_entrance_angle; ///< Holtrop i_E, rad; 0 = Holtrop 1984 estimate
    double water_density;       ///< kg/m^3, [900, 1100]; default 1025; sets the mass rho * volume
    int32_t waterline_kind;     ///< IHI_WATERLINE_PARAMETRIC or IHI_WATERLINE_OFFSETS
    ihi_bow_def bow;            ///< used when waterline_kind is PARAMETRIC
    ihi_offsets_table offsets;  ///< used when waterline_kind is OFFSETS
    double node_spacing;        ///< maximum waterline panel length, m, > 0; 0 = min(L_wl / 150, 0.5 m)
} ihi_hull_def;

/// One waterline panel, in the body frame. The polygon is closed and the
/// panels run counter-clockwise seen from above with x forward, y starboard
/// (starboard side first, from the transom to the stem).
typedef struct ihi_waterline_node {
    double x, y;     ///< panel centre, m
    double nx, ny;   ///< outward unit normal (horizontal)
    double tx, ty;   ///< unit tangent along the polygon
    double length;   ///< panel length, m
    double slope;    ///< hull slope angle from the horizontal, rad (pi/2 = vertical side)
} ihi_waterline_node;

/// Derived and estimated particulars of a hull.
typedef struct ihi_hull_particulars {
    uint32_t struct_size;           ///< set by the caller to sizeof(ihi_hull_particulars)
    double lpp, lwl, beam;          ///< m
    double draft_fore, draft_aft;   ///< m
    double draft_mean;              ///< m
    double displacement_volume;     ///< m^3
    double mass;                    ///< kg (water_density * volume)
    double cb, cm, cwp, cp;         ///< block, midship, waterplane, prismatic coefficients
    double lcb;                     ///< % of L_pp forward of midship
    double xg;                      ///< m
    double kzz;                     ///< m
    double izz;                     ///< yaw moment of inertia about G, kg m^2
    double wetted_surface;          ///< m^2
    double half_entrance_angle;     ///< Holtrop i_E, rad
    double bow_length;              ///< m, stem to forward end of the parallel midbody
    double parallel_midbody_length; ///< m, where the half-breadth is within 0.1 % of B/2
    double stern_length;            ///< m, aft end of the midbody to the aft end of the waterline
    double waterline_area;          ///< area enclosed by the waterline polygon, m^2
    double x_fwd, x_aft;            ///< extent of the waterline, m
    double stem_angle;              ///< slope of the foremost panel, rad
    double node_spacing;            ///< panel length limit used, m
    int32_t node_count;             ///< number of waterline panels
    int32_t wetted_surface_estimated; ///< 1 if estimated
    int32_t cm_estimated;             ///< 1 if estimated
    int32_t cwp_estimated;            ///< 1 if estimated
    int32_t entrance_angle_estimated; ///< 1 if i_E was estimated
} ihi_hull_particulars;

/// Write the defaults into *def (struct_size, water density, bow angles).
/// Required fields (lpp, beam, drafts, and volume or cb) are left 0.
IHI_API void ihi_hull_def_init(ihi_hull_def *def);

/// Validate a def and build its waterline without keeping a handle. Returns
/// the status ihi_hull_create() would return; writes a message naming the
/// field, its value and the reason into msg (NUL-terminated, truncated to
/// capacity; msg may be NULL when capacity is 0).
IHI_API int32_t ihi_hull_def_check(const ihi_hull_def *def, char *msg, size_t capacity);

/// Create a hull. On success *out owns one reference; on failure *out = NULL
/// and nothing is left allocated. The def and its tables are copied.
IHI_API int32_t ihi_hull_create(const ihi_hull_def *def, ihi_hull **out);

/// Release the caller's reference. NULL is a no-op.
IHI_API void ihi_hull_destroy(ihi_hull *hull);

/// Copy the derived particulars into *out (out->struct_size must be set).
IHI_API int32_t ihi_hull_get_particulars(const ihi_hull *hull, ihi_hull_particulars *out);

/// Number of waterline panels, or a negative status for a NULL hull.
IHI_API int32_t ihi_hull_waterline_count(const ihi_hull *hull);

/// Copy the waterline panels into nodes[0..capacity). *count receives the
/// total number. IHI_ERR_BUFFER_TOO_SMALL if capacity < total (nothing copied).
IHI_API int32_t ihi_hull_get_waterline(const ihi_hull *hull, ihi_waterline_node *nodes,
                                       int32_t capacity, int32_t *count);

#ifdef __cplusplus
}
#endif
#endif
