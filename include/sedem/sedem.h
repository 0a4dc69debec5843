/*
 * sedem.h — the C interface of sedem, a 2D discrete element library for sediment mechanics.
 *
 * This header is the only installed API. It is C99 and carries no C++ types.
 *
 * Conventions (read once, they hold for every call):
 *  - Units are SI throughout. The model is 2D and per metre of thickness: masses are
 *    kg per metre (mass = density * pi * r^2 with density in kg/m^3), stiffnesses N/m per metre,
 *    forces N per metre, energies J per metre.
 *  - Every call returns a sedem_status. On failure the simulator is left exactly as it was and
 *    sedem_last_error(sim) describes what was wrong. Calls that have no handle yet (sedem_create)
 *    or were given a NULL handle leave their message in sedem_last_error(NULL), which is
 *    per thread.
 *  - Buffers are owned by the caller and passed with their length in elements. A buffer that is
 *    too short is an error (SEDEM_ERR_BUFFER_TOO_SMALL); the call writes nothing to it and
 *    reports the length it needs through its *needed argument, so a caller can pass a NULL buffer
 *    of length 0 to ask for the size.
 *  - Option structs begin with their own size in bytes; initialise them with the matching
 *    *_init() function, which sets that field and documented defaults, so fields added in later
 *    versions never break a compiled caller.
 *  - Discs are identified by ids (uint64) that sedem assigns in increasing order and never reuses.
 *    Bulk queries return discs in ascending id order.
 *  - A handle is not thread-safe: use one simulator from one thread at a time. sedem itself runs
 *    its loops in parallel with OpenMP on the thread count given at creation.
 */
#ifndef SEDEM_H
#define SEDEM_H

#include <stddef.h>
#include <stdint.h>

#if defined(_WIN32)
#  define SEDEM_API __declspec(dllexport)
#elif defined(__GNUC__)
#  define SEDEM_API __attribute__((visibility("default")))
#else
#  define SEDEM_API
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* ABI version: bumped only if a released signature or struct layout had to change incompatibly
 * (which the project's rules forbid; new functions are added instead). Matches the SONAME. */
#define SEDEM_ABI_VERSION 1
#define SEDEM_VERSION_MAJOR 0
#define SEDEM_VERSION_MINOR 1
#define SEDEM_VERSION_PATCH 0

/* ---------------------------------------------------------------------------------------------
 * Status codes
 * ------------------------------------------------------------------------------------------- */
typedef enum sedem_status {
    SEDEM_OK = 0,
    SEDEM_ERR_NULL_ARGUMENT = 1,     /* a required pointer was NULL */
    SEDEM_ERR_INVALID_ARGUMENT = 2,  /* NaN/Inf, out of range, zero/negative where positive needed */
    SEDEM_ERR_UNKNOWN_ID = 3,        /* material, body or disc id that does not exist */
    SEDEM_ERR_BUFFER_TOO_SMALL = 4,  /* caller buffer shorter than needed; see *needed */
    SEDEM_ERR_WRONG_ORDER = 5,       /* call not allowed in the simulator's current state */
    SEDEM_ERR_UNSTABLE_TIME_STEP = 6,/* time step above the stability limit (message gives it) */
    SEDEM_ERR_EFFECT_OFF = 7,        /* quantity belongs to an effect this simulator does not run */
    SEDEM_ERR_OUT_OF_MEMORY = 8,
    SEDEM_ERR_INTERNAL = 9,
    SEDEM_ERR_INSTABILITY = 10,      /* the run went unstable (non-finite state, overlap or speed
                                        beyond the guard's limits); the simulator was put back to
                                        the last state that passed the guard; see
                                        sedem_get_instability */
    SEDEM_ERR_CANCELLED = 11,        /* the host's cancel callback asked to stop; the simulator is
                                        at the whole step it reached (sedem_set_cancel_callback) */
    /* Reserved, never returned: they make the enum span int, so any int a caller passes is a
     * valid value of the type in C++ too. */
    SEDEM_STATUS_RESERVED_MIN_ = -0x7fffffff - 1,
    SEDEM_STATUS_RESERVED_MAX_ = 0x7fffffff
} sedem_status;

/* Opaque simulator handle. */
typedef struct sedem_sim sedem_sim;

/* Human-readable message of the last failed call on sim (or, for sim == NULL, of the last failed
 * call on this thread that had no valid handle). Never NULL; "" if nothing failed yet. The string
 * is owned by sedem and valid until the next call on the same handle. */
SEDEM_API const char *sedem_last_error(const sedem_sim *sim);

/* Short name of a status code, e.g. "SEDEM_ERR_UNKNOWN_ID". Never NULL. */
SEDEM_API const char *sedem_status_name(sedem_status status);

/* Library version "MAJOR.MINOR.PATCH" (static string) and ABI version number. */
SEDEM_API const char *sedem_version_string(void);
SEDEM_API int sedem_abi_version(void);

/* ---------------------------------------------------------------------------------------------
 * Effects: the physics a simulator runs. Chosen once at creation; the stepping loop is compiled
 * for exactly this set, so an effect that is off costs no time and allocates no memory.
 * ------------------------------------------------------------------------------------------- */
typedef enum sedem_effect {
    /* Discs rotate: angle, angular velocity and torque are kept, the moment of inertia is
     * m r^2 / 2, tangential forces make torques. Off (the paper's default): discs only translate. */
    SEDEM_EFFECT_ROTATION = 1u << 0,
    /* Linear normal dashpot in parallel with the normal spring, strength given per material as a
     * damping ratio. */
    SEDEM_EFFECT_NORMAL_DASHPOT = 1u << 1,
    /* Global viscous damping F = -nu v on every disc (paper eq. 4); nu in sedem_options. */
    SEDEM_EFFECT_VISCOUS_DAMPING = 1u << 2,
    /* Bodies may move (prescribed translation/rotation). Off: all boundaries are fixed and
     * sedem_set_body_motion is refused. */
    SEDEM_EFFECT_BODY_MOTION = 1u << 3,
    /* Dissipated-energy accounting (viscous, dashpot and frictional slip work), 1 double per disc
     * and per neighbour pair. Off: sedem_diagnostics reports dissipated energy as not tracked. */
    SEDEM_EFFECT_ENERGY_TRACKING = 1u << 4,
    /* Rolling resistance at every contact (Ai et al. 2011, "type C": an elastic-plastic rolling
     * spring with a dashpot; docs/physics.md), strength given per material and per body as a
     * rolling friction coefficient. Needs SEDEM_EFFECT_ROTATION (sedem_create refuses it alone).
     * Keeps one more double of history per contact. */
    SEDEM_EFFECT_ROLLING_RESISTANCE = 1u << 5,
    /* Breakable elastic bonds between discs (cohesion; paper eq. 1; docs/physics.md): made by
     * sedem_add_bonds or sedem_bond_touching, broken irreversibly at their tensile or shear
     * strength (sedem_get_bond_breaks), never made by contact. Off: no bond memory at all. */
    SEDEM_EFFECT_BONDS = 1u << 6
} sedem_effect;

/* ---------------------------------------------------------------------------------------------
 * Creation
 * ------------------------------------------------------------------------------------------- */
typedef struct sedem_options {
    size_t struct_size;        /* sizeof(sedem_options); set by sedem_options_init */
    uint32_t effects;          /* OR of sedem_effect; default SEDEM_EFFECT_VISCOUS_DAMPING */
    int threads;               /* OpenMP threads for this simulator, 0 to 1024; 0 = OpenMP's default */
    double domain_min[2];      /* domain box lower corner (m); discs leaving the box are removed */
    double domain_max[2];      /* domain box upper corner (m); default box is [-1e4,1e4]^2 */
    double gravity[2];         /* gravitational acceleration (m/s^2); default (0, -9.81) */
    double viscous_damping;    /* nu (kg/s per metre of thickness) for VISCOUS_DAMPING; default 0 */
    double neighbour_skin;     /* Verlet skin (m); 0 = automatic: 0.2 x mean disc diameter at the
                                  first list build (the LAMMPS peer scene's choice); default 0 */
    double time_step_safety;   /* automatic dt = safety * sqrt(m_min / k_max); default 0.1 */
    /* Instability guard (added in 0.2; callers built against 0.1 get the defaults). Every
     * guard_interval_steps steps the state is checked: every position and velocity finite, every
     * overlap below guard_max_overlap_ratio of the smaller radius, every speed below the speed
     * limit. A failed check stops the step call with SEDEM_ERR_INSTABILITY, puts the simulator
     * back to the state of the last check that passed and records what failed
     * (sedem_get_instability). The checks and the saved state cost about 1% of a step. */
    uint64_t guard_interval_steps;  /* 0 turns the guard off (and a non-finite disc is then removed
                                       as lost, like one leaving the domain); default 100 */
    double guard_max_overlap_ratio; /* > 0; default 2: the smaller disc wholly inside the other, or
                                       through a boundary (settled piles overlap ~1e-3 of the radius;
                                       soft, violent tests reach ~1) */
    double guard_max_speed;         /* m/s, >= 0; 0 = automatic: 10 x (the fastest disc at the last
                                       passed check + sqrt(2 |g| H) + the fastest body + 1 m/s),
                                       H the domain height; default 0 */
} sedem_options;

/* Accuracy presets (docs/accuracy-cost.md): the numerical knobs chosen from the accuracy-cost
 * study of the paper's Exp 1, each a setting whose delta stays within the seed-to-seed spread of
 * the finest one. DRAFT: time_step_safety 0.5 (1/5 the cost of REFERENCE); STANDARD: 0.3 (1/3,
 * what the paper scenes use); REFERENCE: 0.1 (the default of sedem_options_init). */
typedef enum sedem_accuracy {
    SEDEM_ACCURACY_DRAFT = 0,
    SEDEM_ACCURACY_STANDARD = 1,
    SEDEM_ACCURACY_REFERENCE = 2,
    /* Reserved, never valid (see sedem_status). */
    SEDEM_ACCURACY_RESERVED_MIN_ = -0x7fffffff - 1,
    SEDEM_ACCURACY_RESERVED_MAX_ = 0x7fffffff
} sedem_accuracy;

/* Set the numerical knobs of *options to a preset (now: time_step_safety); every other field,
 * physics included, is left as it is. SEDEM_ERR_INVALID_ARGUMENT for an unknown preset or an
 * options struct without its size set (options unchanged; message in sedem_last_error(NULL)). */
SEDEM_API sedem_status sedem_options_set_accuracy(sedem_options *options, sedem_accuracy accuracy);

SEDEM_API void sedem_options_init(sedem_options *options);

/* What the instability guard found (sedem_get_instability). */
typedef enum sedem_instability_cause {
    SEDEM_INSTABILITY_NONE = 0,         /* no step call has failed the guard */
    SEDEM_INSTABILITY_NON_FINITE = 1,   /* a position or velocity became NaN or infinite */
    SEDEM_INSTABILITY_OVERLAP = 2,      /* an overlap beyond guard_max_overlap_ratio */
    SEDEM_INSTABILITY_SPEED = 3,        /* a disc faster than the speed limit */
    SEDEM_INSTABILITY_RESERVED_MAX_ = 0x7fffffff
} sedem_instability_cause;

typedef struct sedem_instability {
    size_t struct_size;          /* sizeof(sedem_instability); set by sedem_instability_init */
    int32_t cause;               /* sedem_instability_cause */
    uint64_t step;               /* step count at the failed check */
    double time;                 /* model time at the failed check (s) */
    uint64_t disc_id;            /* the offending disc (UINT64_MAX if none) */
    uint64_t other_id;           /* the other disc of an overlap (UINT64_MAX: a boundary, or none) */
    double value;                /* the overlap ratio or speed (m/s) found; NaN for NON_FINITE */
    double limit;                /* the limit it broke */
    uint64_t restored_step;      /* step count of the state the simulator was put back to */
} sedem_instability;

SEDEM_API void sedem_instability_init(sedem_instability *instability);

/* The last guard failure of this simulator (cause NONE if there was none). */
SEDEM_API sedem_status sedem_get_instability(const sedem_sim *sim, sedem_instability *instability);

/* Create a simulator. options may be NULL for all defaults. On failure *sim is set to NULL and
 * the message is in sedem_last_error(NULL). */
SEDEM_API sedem_status sedem_create(const sedem_options *options, sedem_sim **sim);

/* Destroy a simulator (NULL is allowed and does nothing). */
SEDEM_API void sedem_destroy(sedem_sim *sim);

/* The effects this simulator runs (OR of sedem_effect). */
SEDEM_API sedem_status sedem_get_effects(const sedem_sim *sim, uint32_t *effects);

/* ---------------------------------------------------------------------------------------------
 * Materials
 *
 * Contact parameters between two different materials a and b (documented mixing rule):
 *   normal and shear stiffness: harmonic mean 2 k_a k_b / (k_a + k_b) (springs in series, scaled
 *     so that identical materials keep their own value);
 *   friction: the smaller of the two (the weaker surface controls sliding);
 *   normal damping ratio: arithmetic mean;
 *   rolling friction: the smaller of the two; rolling damping ratio: arithmetic mean.
 * Disc-boundary contacts use the disc material's stiffnesses and damping ratios and the body's
 * friction and rolling friction coefficients.
 * ------------------------------------------------------------------------------------------- */
typedef struct sedem_material {
    size_t struct_size;            /* sizeof(sedem_material); set by sedem_material_init */
    double density;                /* kg/m^3; default 2200 (the paper's sediment) */
    double normal_stiffness;       /* K_n, N/m per metre; default 1e10 */
    double shear_stiffness;        /* K_s >= 0, N/m per metre (0: no tangential force); default 2/7 * 1e10 */
    double friction;               /* Coulomb coefficient mu >= 0; default 0.5 */
    double normal_damping_ratio;   /* zeta in [0, 1) for NORMAL_DASHPOT; default 0 */
    /* Rolling resistance (added in 0.2; callers built against 0.1 get the defaults). */
    double rolling_friction;       /* mu_r >= 0 for ROLLING_RESISTANCE: the rolling torque is capped
                                      at mu_r R_r F_n (R_r = r_i r_j / (r_i + r_j), a disc's r
                                      against a boundary); > 0 needs the effect; default 0 */
    double rolling_damping_ratio;  /* eta_r in [0, 1) of the rolling dashpot; default 0.3 */
} sedem_material;

SEDEM_API void sedem_material_init(sedem_material *material);

/* Add a material; its id (0, 1, 2, ... in order of addition) is written to *material_id. */
SEDEM_API sedem_status sedem_add_material(sedem_sim *sim, const sedem_material *material,
                                          int32_t *material_id);

SEDEM_API sedem_status sedem_get_material_count(const sedem_sim *sim, int32_t *count);

/* ---------------------------------------------------------------------------------------------
 * Rigid boundaries: line segments with rounded (zero-radius) end caps, grouped into bodies.
 * Segments are two-sided. A disc keeps the side of a segment it first touched for as long as the
 * contact lasts, so it is pushed back out even if its centre crosses the segment line.
 * Segments added as one polyline share vertices, and a disc touching a shared vertex feels it once.
 * ------------------------------------------------------------------------------------------- */

/* Add a body with its own friction coefficient (>= 0; 0 is a frictionless base). It starts at
 * rest; its id (0, 1, ...) is written to *body_id. */
SEDEM_API sedem_status sedem_add_body(sedem_sim *sim, double friction, int32_t *body_id);

/* Rolling friction mu_r (>= 0) of a body against discs, for SEDEM_EFFECT_ROLLING_RESISTANCE
 * (> 0 needs it); a new body has 0. SEDEM_ERR_UNSTABLE_TIME_STEP if it would make an explicit time
 * step unstable. */
SEDEM_API sedem_status sedem_set_body_rolling_friction(sedem_sim *sim, int32_t body_id, double rolling_friction);

/* Add a polyline of n_points >= 2 vertices xy[2*n_points] (m, in the body's current position)
 * to a body, as n_points-1 connected segments (n_points if closed != 0). The index of its first
 * segment is written to *first_segment (may be NULL). */
SEDEM_API sedem_status sedem_add_polyline(sedem_sim *sim, int32_t body_id, const double *xy,
                                          size_t n_points, int closed, int32_t *first_segment);

/* Add n >= 1 fixed elements to a body: discs of radii[n] (m, > 0) centred at xy[2*n] (m, in the
 * body's current position) that move only with their body. They are segments of zero length with a
 * capsule radius, so they count in sedem_get_segment_count and sedem_get_segments gives x0 y0 x0 y0
 * for each. A row of them is a basement that stays rough at the element scale, as a polyline with
 * friction 0 does not: a disc cannot slide on it, only roll over it or be lifted. A disc touches an
 * element as it touches a wall: with its own material's stiffness and the body's friction. The
 * index of the first is written to *first_segment (may be NULL). */
SEDEM_API sedem_status sedem_add_elements(sedem_sim *sim, int32_t body_id, const double *xy,
                                          const double *radii, size_t n, int32_t *first_segment);

/* Prescribed rigid motion of a body from now on: translation velocity (m/s) and rotation rate
 * omega (rad/s, counter-clockwise positive) about a pivot given in current coordinates (m); the
 * pivot moves with the translation. Needs SEDEM_EFFECT_BODY_MOTION. */
SEDEM_API sedem_status sedem_set_body_motion(sedem_sim *sim, int32_t body_id,
                                             const double velocity[2], double omega,
                                             const double pivot[2]);

SEDEM_API sedem_status sedem_get_body_count(const sedem_sim *sim, int32_t *count);
SEDEM_API sedem_status sedem_get_segment_count(const sedem_sim *sim, size_t *count);

/* Current endpoints of every segment, as x0 y0 x1 y1 per segment (4*count doubles, m). */
SEDEM_API sedem_status sedem_get_segments(const sedem_sim *sim, double *xyxy, size_t length,
                                          size_t *needed);

/* Capsule radius of every segment (count doubles, m): 0 for a polyline segment, the element's
 * radius for a fixed element (sedem_add_elements). */
SEDEM_API sedem_status sedem_get_segment_radii(const sedem_sim *sim, double *radii, size_t length,
                                               size_t *needed);

/* Pose of a body now relative to when it was added: the angle it has turned (rad, counter-
 * clockwise positive) and offset (m), the displacement of the body point that was then at the
 * coordinate origin. Independent of the pivots used to describe the motion. */
SEDEM_API sedem_status sedem_get_body_pose(const sedem_sim *sim, int32_t body_id,
                                           double *angle, double offset[2]);

/* ---------------------------------------------------------------------------------------------
 * Discs
 * ------------------------------------------------------------------------------------------- */

/* Add n discs: centres xy[2n] (m), radii[n] (m, > 0), material ids[n]; velocities vxy[2n] (m/s)
 * may be NULL for rest. Discs must lie inside the domain box. Their creation time is the current
 * model time. The assigned ids are written to ids[n] when ids is not NULL. With an explicit time
 * step, a disc light enough to make it unstable is refused (SEDEM_ERR_UNSTABLE_TIME_STEP). */
SEDEM_API sedem_status sedem_add_discs(sedem_sim *sim, size_t n, const double *xy,
                                       const double *radii, const int32_t *materials,
                                       const double *vxy, uint64_t *ids);

/* Remove n discs by id. Unknown or repeated ids are an error and nothing is removed. */
SEDEM_API sedem_status sedem_remove_discs(sedem_sim *sim, size_t n, const uint64_t *ids);

/* Number of discs now, and number removed so far because they left the domain box. */
SEDEM_API sedem_status sedem_get_disc_count(const sedem_sim *sim, size_t *count);
SEDEM_API sedem_status sedem_get_lost_count(const sedem_sim *sim, uint64_t *count);

typedef enum sedem_field {
    SEDEM_FIELD_POSITION = 0,          /* 2 per disc, x y (m) */
    SEDEM_FIELD_VELOCITY = 1,          /* 2 per disc (m/s) */
    SEDEM_FIELD_FORCE = 2,             /* 2 per disc, total force of the last step (N per m) */
    SEDEM_FIELD_RADIUS = 3,            /* 1 per disc (m) */
    SEDEM_FIELD_MASS = 4,              /* 1 per disc (kg per m) */
    SEDEM_FIELD_CREATION_TIME = 5,     /* 1 per disc, model time of addition (s) */
    SEDEM_FIELD_ANGLE = 6,             /* 1 per disc (rad); needs ROTATION */
    SEDEM_FIELD_ANGULAR_VELOCITY = 7,  /* 1 per disc (rad/s); needs ROTATION */
    SEDEM_FIELD_TORQUE = 8,            /* 1 per disc (N m per m); needs ROTATION */
    /* Reserved, never valid (see sedem_status). */
    SEDEM_FIELD_RESERVED_MIN_ = -0x7fffffff - 1,
    SEDEM_FIELD_RESERVED_MAX_ = 0x7fffffff
} sedem_field;

/* Doubles per disc in a field (1 or 2), or 0 for an unknown field. */
SEDEM_API int sedem_field_components(sedem_field field);

/* Copy a field of every disc, ascending id order, into out[length]. *needed = count*components. */
SEDEM_API sedem_status sedem_get_field(const sedem_sim *sim, sedem_field field, double *out,
                                       size_t length, size_t *needed);

/* Ids and material ids of every disc, ascending id order. */
SEDEM_API sedem_status sedem_get_ids(const sedem_sim *sim, uint64_t *out, size_t length,
                                     size_t *needed);
SEDEM_API sedem_status sedem_get_materials(const sedem_sim *sim, int32_t *out, size_t length,
                                           size_t *needed);

/* ---------------------------------------------------------------------------------------------
 * Bonds (SEDEM_EFFECT_BONDS; docs/physics.md): breakable elastic springs between two discs,
 * paper eq. 1. A bond pulls its discs together with K_bn (r - L) when their centre distance r
 * exceeds its equilibrium distance L (R = r_a + r_b, or the distance at which sedem_bond_touching
 * made it if that was more; compression stays the contact law's), and resists their relative
 * tangential displacement u_s since it was made with a shear force K_bs u_s (in parallel with the
 * frictional contact). It breaks, for good, when its tension reaches its tensile strength T (at
 * r_0 = L + T / K_bn) or its shear force reaches its shear strength S; a contact never makes one.
 * Bonds transmit no moment. A bond of a disc that is removed or lost goes with it (counted as
 * dropped, not broken). The time-step bound includes the stiffest bond.
 * ------------------------------------------------------------------------------------------- */
typedef struct sedem_bond_params {
    size_t struct_size;       /* sizeof(sedem_bond_params); set by sedem_bond_params_init */
    double normal_stiffness;  /* K_bn >= 0, N/m per metre; 0 (default): the pair's contact K_n */
    double shear_stiffness;   /* K_bs >= 0, N/m per metre; 0 (default): the pair's contact K_s */
    double tensile_strength;  /* T > 0, N per metre; no default (0 is refused) */
    double shear_strength;    /* S > 0, N per metre; no default (0 is refused) */
} sedem_bond_params;

SEDEM_API void sedem_bond_params_init(sedem_bond_params *params);

/* Bond n pairs of discs (ids_a[k], ids_b[k]): distinct existing discs not already bonded, each
 * pair once, at the equilibrium distance R = r_a + r_b of eq. 1. The discs need not touch (a pair
 * farther apart than r_0 = R + T / K_bn breaks at the next step).
 * Any bad pair refuses the whole call. SEDEM_ERR_EFFECT_OFF without SEDEM_EFFECT_BONDS;
 * SEDEM_ERR_UNSTABLE_TIME_STEP if the bonds' stiffness would make an explicit time step unstable. */
SEDEM_API sedem_status sedem_add_bonds(sedem_sim *sim, size_t n, const uint64_t *ids_a,
                                       const uint64_t *ids_b, const sedem_bond_params *params);

/* Bond every pair of discs within max_gap_m (>= 0, m) of touching now (r <= R + max_gap_m) of
 * which at least one is among ids[n] and any disc not among them is of material partner_material
 * (-1: any material), skipping pairs already bonded (so a broken bond is not made again by calling
 * this for new discs). Each bond is made stress-free: its equilibrium distance is max(R, r) at
 * this moment (cement between grains that are settling). max_gap_m may not exceed the neighbour
 * skin (sedem_options.neighbour_skin; automatic: 0.2 mean diameters). The number of bonds made
 * is written to *made when made is not NULL. */
SEDEM_API sedem_status sedem_bond_touching(sedem_sim *sim, size_t n, const uint64_t *ids,
                                           int32_t partner_material, double max_gap_m,
                                           const sedem_bond_params *params, uint64_t *made);

/* Bonds intact now, broken so far, and dropped with their discs so far. */
SEDEM_API sedem_status sedem_get_bond_counts(const sedem_sim *sim, uint64_t *intact,
                                             uint64_t *broken, uint64_t *dropped);

/* The intact bonds in ascending (id_a, id_b) order, id_a < id_b, into buffers that hold
 * `length` bonds: ids[2 length] (id_a, id_b per bond), and per bond the tension and the shear
 * force of the last force evaluation (N per metre) and the model time it was made (s). A buffer
 * that is NULL is skipped; *needed = the number of intact bonds. */
SEDEM_API sedem_status sedem_get_bonds(const sedem_sim *sim, uint64_t *ids, double *tension,
                                       double *shear_force, double *created, size_t length,
                                       size_t *needed);

typedef enum sedem_bond_break_mode {
    SEDEM_BOND_BROKE_IN_TENSION = 1,  /* its tension reached its tensile strength */
    SEDEM_BOND_BROKE_IN_SHEAR = 2,    /* its shear force reached its shear strength */
    SEDEM_BOND_BREAK_MODE_RESERVED_MAX_ = 0x7fffffff
} sedem_bond_break_mode;

/* The breaks from the first-th on (0: all; a host that reads as it goes passes the count it has
 * read), in order of time, into buffers that hold `length` breaks: ids[2 length] (id_a, id_b),
 * per break the model time (s), the midpoint of the two centres xy[2 length] (m), the force it
 * broke at (N per metre) and its sedem_bond_break_mode. A NULL buffer is skipped; *needed = the
 * number of breaks from first on (0 when first is beyond the last). The elastic energy a bond
 * held when it broke counts as dissipated energy (sedem_diagnostics). */
SEDEM_API sedem_status sedem_get_bond_breaks(const sedem_sim *sim, size_t first, uint64_t *ids,
                                             double *time, double *xy, double *force,
                                             int32_t *mode, size_t length, size_t *needed);

/* ---------------------------------------------------------------------------------------------
 * Time stepping
 *
 * Velocity Verlet. The stability limit of one linear contact is omega dt < 2; sedem bounds omega
 * by the stiffest contact and the lightest disc:
 *   omega_max^2 = 2 max(K_n, c K_s) / m_min,  c = 3 with rotation, 1 without,
 * and refuses any time step above 2 / omega_max. The automatic time step (used until
 * sedem_set_time_step is called) is time_step_safety * sqrt(m_min / max(K_n, c K_s)), default
 * 0.1, i.e. 0.071 of the single-contact limit, because a packing's highest mode is stiffer than one
 * contact. It follows the discs present and needs at least one disc and one material.
 * ------------------------------------------------------------------------------------------- */

/* Set an explicit time step (s). Refused above the current limit. dt = 0 returns to automatic. */
SEDEM_API sedem_status sedem_set_time_step(sedem_sim *sim, double dt);

/* Time step in use (s) and the stability limit 2/omega_max (s) for the discs present
 * (SEDEM_ERR_WRONG_ORDER when there are no discs yet). */
SEDEM_API sedem_status sedem_get_time_step(const sedem_sim *sim, double *dt);
SEDEM_API sedem_status sedem_get_time_step_limit(const sedem_sim *sim, double *dt_limit);

/* Advance n steps of the current time step. n = 0 advances nothing but builds the neighbour lists
 * and evaluates the forces of the current state, so forces and diagnostics describe it (they are
 * otherwise those of the last step, and empty before the first). */
SEDEM_API sedem_status sedem_step(sedem_sim *sim, uint64_t n);

/* A host's way to stop a long call (sedem_step, sedem_advance, sedem_scene_run_until): fn(user) is
 * called from the calling thread between steps, at least every 0.1 s of wall time while stepping
 * (more often for small simulators), and a nonzero return stops the call with SEDEM_ERR_CANCELLED
 * at the whole step it reached, the state consistent: calling again goes on from there, and a
 * scene run cancelled and called again is bit for bit the run made without the cancel. fn NULL
 * removes the callback. */
typedef int (*sedem_cancel_fn)(void *user);
SEDEM_API sedem_status sedem_set_cancel_callback(sedem_sim *sim, sedem_cancel_fn fn, void *user);

/* Advance by a model time (s) > 0, landing exactly on now + duration: full steps, then one
 * shorter step for the remainder. */
SEDEM_API sedem_status sedem_advance(sedem_sim *sim, double duration);

/* Model time (s) and steps taken. */
SEDEM_API sedem_status sedem_get_time(const sedem_sim *sim, double *time);
SEDEM_API sedem_status sedem_get_step_count(const sedem_sim *sim, uint64_t *steps);

/* ---------------------------------------------------------------------------------------------
 * Diagnostics
 * ------------------------------------------------------------------------------------------- */
typedef struct sedem_diagnostics {
    size_t struct_size;             /* sizeof(sedem_diagnostics); set by sedem_diagnostics_init */
    double kinetic_energy;          /* translational + rotational (J per m) */
    double elastic_energy;          /* normal 1/2 K_n d^2 + tangential 1/2 F_s^2/K_s, all contacts */
    double gravitational_energy;    /* -sum m g.x, relative to the origin (J per m) */
    double dissipated_energy;       /* viscous + dashpot + slip work since creation, or NaN when
                                       dissipation_tracked == 0 */
    int dissipation_tracked;        /* 1 with SEDEM_EFFECT_ENERGY_TRACKING */
    uint64_t contact_count;         /* disc-disc contacts (overlapping pairs) */
    uint64_t boundary_contact_count;/* disc-segment contacts */
    double max_overlap_ratio;       /* max over contacts of overlap / radius of the smaller disc */
    uint64_t neighbour_rebuilds;    /* Verlet list rebuilds so far */
    size_t memory_bytes;            /* bytes held by particle, contact and boundary storage */
} sedem_diagnostics;

SEDEM_API void sedem_diagnostics_init(sedem_diagnostics *diagnostics);

/* Diagnostics of the current state: energies and contacts from the current positions, velocities
 * and contact history (neighbour lists are rebuilt first if discs or segments changed). */
SEDEM_API sedem_status sedem_get_diagnostics(const sedem_sim *sim, sedem_diagnostics *diagnostics);

/* ---------------------------------------------------------------------------------------------
 * Sediment packages placed by the host (any simulator)
 *
 * The paper's heuristic (docs/deposition.md): discs drawn from a radius distribution are lowered
 * one at a time onto the deposit-and-basement surface at the most landward position where they lie
 * wholly beneath sea level (SEDEM_PLACEMENT_SHORELINE), or at random x in a range where they lie
 * wholly below sea level minus a wave base (SEDEM_PLACEMENT_WAVE_BASE). Placed discs touch what
 * they rest on and overlap nothing; they start at rest. Explicit positions: sedem_add_discs.
 * ------------------------------------------------------------------------------------------- */
typedef enum sedem_placement {
    SEDEM_PLACEMENT_SHORELINE = 0,
    SEDEM_PLACEMENT_WAVE_BASE = 1
} sedem_placement;

typedef struct sedem_package {
    size_t struct_size;       /* sizeof(sedem_package); set by sedem_package_init */
    double area;              /* m^2 of disc area to place (> 0) */
    int32_t material;         /* material id; default 0 */
    double radius_min;        /* m; default 6.25 */
    double radius_max;        /* m; default 15.625 */
    double radius_mean;       /* m; 0 = uniform in [min, max]; else truncated exponential with this
                                 mean, which must lie in (min, (min+max)/2); default 7.71 */
    int placement;            /* sedem_placement; default SEDEM_PLACEMENT_SHORELINE */
    double sea_level;         /* m; default 0 */
    int direction;            /* shoreline placement: +1 fills towards +x, -1 towards -x; default +1 */
    double wave_base;         /* wave-base placement: depth below sea level (m, >= 0); default 20 */
    double x_range[2];        /* wave-base placement: x-range (m); default whole domain */
    uint64_t seed;            /* random seed of the radius draws and positions; default 1 */
} sedem_package;

SEDEM_API void sedem_package_init(sedem_package *package);

/* Place a package. *placed (may be NULL) receives the number of discs added, *area_placed (may be
 * NULL) their area (m^2): at least package->area unless *complete (may be NULL) is 0, which means
 * no accommodation was left for the next disc; the discs placed so far are kept (the call
 * succeeds: "no room" is a result, not an error). The new discs' ids follow the existing ones. */
SEDEM_API sedem_status sedem_add_package(sedem_sim *sim, const sedem_package *package, size_t *placed,
                                         double *area_placed, int *complete);

/* ---------------------------------------------------------------------------------------------
 * Scenes: whole delta experiments from a YAML scene file (docs/scene-format.md)
 *
 * A scene simulator is an ordinary simulator (every call above works on it) that also runs the
 * scene's schedule in geological time: packages, settle pauses, fault slip and tilt, sea level.
 * ------------------------------------------------------------------------------------------- */

/* Create a simulator from a scene file, or from scene text (name is used in error messages). A bad
 * scene fails with a message "file:line:column: key.path: what is wrong" in sedem_last_error(NULL). */
SEDEM_API sedem_status sedem_create_from_scene_file(const char *path, sedem_sim **sim);
SEDEM_API sedem_status sedem_create_from_scene_text(const char *yaml, const char *name, sedem_sim **sim);

/* Run the scene's schedule up to geological time t_ka (ka; not beyond the scene's duration, not
 * before the current time). SEDEM_ERR_WRONG_ORDER on a simulator not made from a scene. The model
 * clock lands exactly on the scene's events (packages, outputs, strain windows, slip-rate changes,
 * the end); a t_ka between them is reached on the step grid, the clock up to one step short (the
 * scene's time is t_ka exactly), so a run cut into calls at any times takes the same steps as one
 * run in a single call, bit for bit: a host's coupling interval does not change the physics. */
SEDEM_API sedem_status sedem_scene_run_until(sedem_sim *sim, double t_ka);

/* Geological time now (ka), and sea level now (m). */
SEDEM_API sedem_status sedem_scene_get_time(const sedem_sim *sim, double *t_ka);
SEDEM_API sedem_status sedem_scene_get_sea_level(const sedem_sim *sim, double *sea_level_m);

/* The scene's schedule: its duration (ka), the interval between packages (ka; a host coupling once
 * per package steps by it), and the spacing (m) of the surface profile its snapshots carry
 * (analysis.profile_spacing_m, or the supply's smallest radius when that is 0). */
SEDEM_API sedem_status sedem_scene_get_duration(const sedem_sim *sim, double *duration_ka);
SEDEM_API sedem_status sedem_scene_get_package_interval(const sedem_sim *sim, double *interval_ka);
SEDEM_API sedem_status sedem_scene_get_profile_spacing(const sedem_sim *sim, double *spacing_m);

/* Host coupling (a landscape or basin model driving the run, e.g. through BMI). From the current
 * time on, sea level is held at sea_level_m (m; finite): the scene's initial value and rate no
 * longer apply, and packages fill below it. The supply rate (m^2 of disc area per ka, finite and
 * >= 0) sets the area of every later package (rate x package interval; 0: no packages). Both may
 * be set again at any time; the scene text stored with the run's output is the one that was read.
 * SEDEM_ERR_WRONG_ORDER on a simulator not made from a scene; bad values change nothing. */
SEDEM_API sedem_status sedem_scene_set_sea_level(sedem_sim *sim, double sea_level_m);
SEDEM_API sedem_status sedem_scene_set_supply_rate(sedem_sim *sim, double area_m2_per_ka);
SEDEM_API sedem_status sedem_scene_get_supply_rate(const sedem_sim *sim, double *area_m2_per_ka);

/* Host basement motion (a basin model's subsidence driving the delta). From the current time on,
 * the scene's fault slips at slip_rate (m/ka along dip, finite, >= 0; the scene's later slip-rate
 * changes no longer apply) and its tilt body rotates at tilt_rate (degrees/ka, finite; + tilts the
 * +x side down). The hanging wall's elevation changes by -slip_rate sin(dip) per ka. Motion still
 * reaches the deposits only through contacts. The getters give the rate now. SEDEM_ERR_WRONG_ORDER
 * on a simulator not made from a scene, or a scene without a fault (slip) or a tilt (tilt). */
SEDEM_API sedem_status sedem_scene_set_slip_rate(sedem_sim *sim, double slip_rate_m_per_ka);
SEDEM_API sedem_status sedem_scene_get_slip_rate(const sedem_sim *sim, double *slip_rate_m_per_ka);
SEDEM_API sedem_status sedem_scene_set_tilt_rate(sedem_sim *sim, double tilt_rate_deg_per_ka);
SEDEM_API sedem_status sedem_scene_get_tilt_rate(const sedem_sim *sim, double *tilt_rate_deg_per_ka);

/* Where the supplied sediment went, so none goes missing silently. Over the packages due so far
 * (the first at 0 ka, then one every package interval, while before the end of the run):
 *   supplied_m2 = placed_m2 + unplaced_m2 + carried_m2     (exact up to rounding)
 * placed: area of the discs placed; unplaced: area a package could not place because the space
 * below sea level was full (lost to the run; the package's log says when); carried: what the
 * next package owes (negative: the last disc of a package overshot its area, and the next places
 * that much less). The last_* fields are the most recent package's. */
typedef struct sedem_area_balance {
    size_t struct_size;           /* sizeof(sedem_area_balance); set by sedem_area_balance_init */
    uint64_t packages;            /* packages due so far */
    double supplied_m2;           /* supply rate x package interval, summed over the packages */
    double placed_m2;
    double unplaced_m2;
    double carried_m2;
    double last_supplied_m2, last_placed_m2, last_unplaced_m2;
} sedem_area_balance;

SEDEM_API void sedem_area_balance_init(sedem_area_balance *balance);
/* SEDEM_ERR_WRONG_ORDER on a simulator not made from a scene. */
SEDEM_API sedem_status sedem_scene_get_area_balance(const sedem_sim *sim, sedem_area_balance *balance);

/* Deposition time (ka) of every disc, ascending id order (NaN for discs the host added itself). */
SEDEM_API sedem_status sedem_scene_get_deposition_times(const sedem_sim *sim, double *out, size_t length,
                                                        size_t *needed);

/* What a scene run records per disc (the colour-by fields of docs/analysis.md). */
typedef enum sedem_disc_record {
    SEDEM_RECORD_DEPOSITION_TIME = 0,          /* ka */
    SEDEM_RECORD_PACKAGE = 1,                  /* package index (as a double) */
    SEDEM_RECORD_PACKET = 2,                   /* deposition packet index (time.packet_ka long) */
    SEDEM_RECORD_DEPOSITION_DEPTH = 3,         /* m: sea level minus centre height at deposition */
    SEDEM_RECORD_SHORELINE_DISTANCE = 4,       /* m: from the shoreline at deposition, seaward + */
    SEDEM_RECORD_CUMULATIVE_MAX_SHEAR = 5,     /* finite maximum shear strain since the disc's
                                                  package settled (cumulative_strain effect) */
    SEDEM_RECORD_CUMULATIVE_DILATION = 6,      /* det F - 1 since then (cumulative_strain) */
    SEDEM_RECORD_CUMULATIVE_ROTATION = 7,      /* rad, counter-clockwise + (cumulative_strain) */
    SEDEM_RECORD_COUNT = 8,
    /* Reserved, never valid (see sedem_status). */
    SEDEM_RECORD_RESERVED_MIN_ = -0x7fffffff - 1,
    SEDEM_RECORD_RESERVED_MAX_ = 0x7fffffff
} sedem_disc_record;

/* One record of every disc, ascending id order, into out[length] (*needed = disc count). Discs the
 * host added itself have NaN (package, packet: -1). The cumulative strain is composed at every
 * package (after its settle) and output time, so it is that of the last such time; discs not yet
 * seen by it have NaN. SEDEM_ERR_EFFECT_OFF for the cumulative records of a scene without the
 * cumulative_strain effect, SEDEM_ERR_INVALID_ARGUMENT for an unknown record, SEDEM_ERR_WRONG_ORDER on
 * a simulator not made from a scene. */
SEDEM_API sedem_status sedem_scene_get_disc_records(const sedem_sim *sim, sedem_disc_record record, double *out,
                                                    size_t length, size_t *needed);

/* ---------------------------------------------------------------------------------------------
 * Analysis (docs/analysis.md): pure functions on arrays the caller holds (snapshots of a run, or a
 * simulator's state copied out with sedem_get_field / sedem_get_ids). Except sedem_surface_profile,
 * they take no handle: their errors are in sedem_last_error(NULL), and they may be called from several
 * threads at once. Coordinates are (x, z) pairs in metres, z up; nothing here changes a simulator.
 * ------------------------------------------------------------------------------------------- */

/* Columns of the per-disc incremental strain (sedem_strain_between). F is the best-fit deformation
 * gradient of a disc's neighbourhood, S1 >= S2 its singular values (principal stretches). */
typedef enum sedem_strain_component {
    SEDEM_STRAIN_MAX_SHEAR = 0,   /* gamma_max = (S1^2 - S2^2) / (2 S1 S2), maximum engineering shear
                                     strain of the strain ellipse (Ramsay 1967); dimensionless */
    SEDEM_STRAIN_DILATION = 1,    /* det F - 1: relative area change; dimensionless */
    SEDEM_STRAIN_ROTATION = 2,    /* rotation of the polar decomposition F = R U (rad, counter-
                                     clockwise positive, in [-pi, pi]) */
    SEDEM_STRAIN_EXTENSION = 3,   /* principal extension e1 = S1 - 1 */
    SEDEM_STRAIN_SHORTENING = 4,  /* principal shortening e2 = S2 - 1 (negative when shortened) */
    SEDEM_STRAIN_NEIGHBOURS = 5,  /* number of neighbours used (a count stored as a double) */
    SEDEM_STRAIN_COMPONENT_COUNT = 6,
    /* Reserved, never valid (see sedem_status). */
    SEDEM_STRAIN_RESERVED_MIN_ = -0x7fffffff - 1,
    SEDEM_STRAIN_RESERVED_MAX_ = 0x7fffffff
} sedem_strain_component;

typedef struct sedem_strain_options {
    size_t struct_size;        /* sizeof(sedem_strain_options); set by sedem_strain_options_init */
    double neighbour_radius_m; /* neighbourhood radius (m) around a disc's reference centre; no
                                  default: must be set (> 0), e.g. 1.5 to 2 mean disc diameters.
                                  sedem_strain_options_init sets 0, which is refused */
    int32_t min_neighbours;    /* fewest neighbours for a strain value (>= 2); default 3 */
} sedem_strain_options;

SEDEM_API void sedem_strain_options_init(sedem_strain_options *options);

/* Incremental strain between a reference state A (n_ref discs: ids ref_ids[n_ref], centres
 * ref_xy[2 n_ref] as x z pairs, m) and a current state B (n_cur, cur_ids, cur_xy), per disc of B.
 *
 * A disc's neighbours are the other discs present in both states (matched by id) whose reference
 * centre lies within neighbour_radius_m (distance <= radius) of its own reference centre. With d_A and
 * d_B the relative positions of a neighbour in A and B, F = (sum d_B d_A^T)(sum d_A d_A^T)^-1
 * minimises sum |d_B - F d_A|^2 (Falk & Langer 1998; the nearest-neighbour method of SSPX, Cardozo &
 * Allmendinger 2009). A homogeneous deformation is recovered exactly, whatever the neighbourhood.
 *
 * out receives n_cur rows of SEDEM_STRAIN_COMPONENT_COUNT doubles, row-major, rows in the order of
 * cur_ids, columns in sedem_strain_component order; *needed = n_cur * SEDEM_STRAIN_COMPONENT_COUNT.
 * Flagged discs (a result, not an error) have NaN in the five strain columns:
 *  - a disc absent from A (a new deposit): neighbour count 0;
 *  - fewer than min_neighbours neighbours: the count found;
 *  - a collinear neighbourhood (smallest eigenvalue of sum d_A d_A^T below 1e-6 of its largest): the
 *    count found;
 *  - an inverted or collapsed neighbourhood (det F <= 0): the count found.
 * Errors (SEDEM_ERR_INVALID_ARGUMENT, message naming the argument): n_ref or n_cur 0, a repeated id
 * within one state, a non-finite coordinate, neighbour_radius_m not finite and > 0, min_neighbours < 2,
 * no id common to both states ("the two states share no disc: different particle sets"). Cost
 * O(n log n + total neighbours), one thread: 3 to 5 ms for 10,000 discs (docs/analysis.md). */
SEDEM_API sedem_status sedem_strain_between(size_t n_ref, const uint64_t *ref_ids, const double *ref_xy,
                                            size_t n_cur, const uint64_t *cur_ids, const double *cur_xy,
                                            const sedem_strain_options *options, double *out, size_t length,
                                            size_t *needed);

/* A regular raster: cell (i, k), 0 <= i < nx, 0 <= k < nz, covers x in [x0 + i dx, x0 + (i+1) dx) and
 * z in [z0 + k dz, z0 + (k+1) dz); cells are stored row-major with x fastest (index k * nx + i). */
typedef struct sedem_grid {
    size_t struct_size; /* sizeof(sedem_grid); set by sedem_grid_init */
    double x0, z0;      /* lower-left corner of cell (0, 0) (m); default 0, 0 */
    double dx, dz;      /* cell size (m, finite, > 0); default 1, 1 */
    size_t nx, nz;      /* cells along x and z (>= 1); default 0: must be set */
} sedem_grid;

SEDEM_API void sedem_grid_init(sedem_grid *grid);

/* Rasterised incremental strain: sedem_strain_between, then each cell of grid the mean of one
 * component over the discs of B whose current centre lies in the cell, counting only discs whose
 * value is not NaN (flagged discs are left out); NaN for a cell with no such disc. Discs outside the
 * grid are ignored. out receives nx * nz doubles (*needed). Errors as sedem_strain_between, and an
 * unknown component or an invalid grid (SEDEM_ERR_INVALID_ARGUMENT). */
SEDEM_API sedem_status sedem_strain_grid(size_t n_ref, const uint64_t *ref_ids, const double *ref_xy,
                                         size_t n_cur, const uint64_t *cur_ids, const double *cur_xy,
                                         const sedem_strain_options *options, sedem_strain_component component,
                                         const sedem_grid *grid, double *out, size_t length, size_t *needed);

/* Surface profile: z[k] (m) for each of the n sample positions x[k] (m, any order) is the upper
 * envelope of
 *  - discs: the top of the circle, z_c + sqrt(r^2 - (x - x_c)^2) for |x - x_c| <= r;
 *  - segments: the linear interpolation of each segment whose x-range contains x (ends included);
 *    a vertical segment contributes its upper end only where x equals its x exactly;
 * and NaN where nothing lies under x. Here of the simulator's discs and all of its boundary
 * segments (every body, in their current position); a segment with a capsule radius (a fixed
 * element, sedem_add_elements) contributes the top of its capsule, as a disc of that radius. z holds n doubles; a non-finite x[k] is
 * SEDEM_ERR_INVALID_ARGUMENT (and z is not written). */
SEDEM_API sedem_status sedem_surface_profile(const sedem_sim *sim, size_t n, const double *x, double *z);

/* The same of discs and segments the caller gives: n_discs centres disc_xz[2 n_discs] (x z pairs, m)
 * and radii[n_discs] (m, > 0); n_segments segments[4 n_segments] as x0 z0 x1 z1 (m). Either set may
 * be empty (its pointers may then be NULL). Non-finite input is SEDEM_ERR_INVALID_ARGUMENT. */
SEDEM_API sedem_status sedem_surface_profile_of(size_t n_discs, const double *disc_xz, const double *radii,
                                                size_t n_segments, const double *segments, size_t n,
                                                const double *x, double *z);

/* Delta-front metrics of a sampled profile. Distances along the progradation direction: "seaward"
 * is +x for direction +1 and -x for -1; the landward end is the first sample (direction +1) or the
 * last (-1). The windowed descent at a point p is (z(a) - z(b)) / (b - a) over the window
 * [a, b] = [p - w/2, p + w/2] clipped to the profile, z linearly interpolated between samples: the
 * mean seaward downward slope over the window. Rules (docs/analysis.md):
 *  - shoreline: the first downward crossing of sea_level_m going seaward from the landward end
 *    (a sample at or above sea level followed by one below), linearly interpolated;
 *  - fronts: going seaward from the search start (the shoreline, or the landward end when there
 *    is no shoreline: a drowned topset under rising sea level, or a profile wholly above sea
 *    level), the maximal runs of points whose windowed descent exceeds tan(brink_slope_deg), runs
 *    less than one window apart merged; a front counts if it drops at least min_front_height_m
 *    from its landward end to half a window past its seaward end (bumps on a topset do not);
 *  - brink (topset breakpoint): the landward end of the front with the highest top (the active
 *    front, also when an older front lies drowned seaward of a backstepped delta); of fronts
 *    whose tops lie within min_front_height_m of that top, the most seaward; brink_z is the
 *    profile height there;
 *  - toe: the first sample seaward of the brink's front whose windowed descent is below
 *    tan(toe_slope_deg), or else the seaward end of the profile (flag SEDEM_FRONT_TOE_AT_END);
 *  - front height: brink z - toe z;
 *  - foreset: least-squares line z = a + b s (s the seaward distance) through the samples between
 *    brink and toe whose height above the toe lies in [low, high] x the front height; dip =
 *    atan(-b) in degrees (positive for a front descending seaward); RMS of the vertical residuals.
 *    Needs a front height > 0 and at least 2 such samples. */
typedef enum sedem_front_flag {
    SEDEM_FRONT_SHORELINE = 1u << 0,  /* shoreline_x_m found */
    SEDEM_FRONT_BRINK = 1u << 1,      /* brink_x_m, brink_z_m found */
    SEDEM_FRONT_TOE = 1u << 2,        /* toe_x_m, toe_z_m and front_height_m set */
    SEDEM_FRONT_TOE_AT_END = 1u << 3, /* ... the toe is the profile's seaward end */
    SEDEM_FRONT_FORESET = 1u << 4     /* foreset_dip_deg and foreset_fit_rms_m set */
} sedem_front_flag;

typedef struct sedem_front_options {
    size_t struct_size;           /* sizeof(sedem_front_options); set by sedem_front_options_init */
    double sea_level_m;           /* m; default 0 */
    int32_t direction;            /* +1: progradation towards +x, -1: towards -x; default +1 */
    double window_m;              /* slope window w (m, >= 0), e.g. 3 mean disc diameters;
                                     0 = twice the mean sample spacing; default 0 */
    double brink_slope_deg;       /* in (0, 90); default 10 */
    double toe_slope_deg;         /* in (0, brink_slope_deg]; default 5 */
    double foreset_low_fraction;  /* of the front height above the toe, 0 <= low < high <= 1;
                                     default 0.2 */
    double foreset_high_fraction; /* default 0.8 */
    double min_front_height_m;    /* a front must drop at least this much (m, >= 0);
                                     0 = window x tan(brink_slope_deg); default 0 */
    double gap_fill_m;            /* before measuring, replace the profile by its running maximum
                                     over this width (m, >= 0), e.g. one mean disc diameter: the
                                     envelope of round discs dips into every gap between them;
                                     0 = none; default 0 */
} sedem_front_options;

SEDEM_API void sedem_front_options_init(sedem_front_options *options);

typedef struct sedem_front {
    size_t struct_size;       /* sizeof(sedem_front); set by sedem_front_init */
    uint32_t flags;           /* OR of sedem_front_flag: what was found; quantities not found are NaN */
    double shoreline_x_m;
    double brink_x_m, brink_z_m;
    double toe_x_m, toe_z_m;
    double foreset_dip_deg;   /* degrees, positive for a front descending seaward */
    double foreset_fit_rms_m; /* RMS vertical residual of the foreset line fit (m) */
    double front_height_m;    /* brink z - toe z (m) */
    size_t foreset_samples;   /* samples in the foreset fit */
    double window_used_m;     /* the slope window w used (m); NaN with fewer than 2 finite heights */
} sedem_front;

SEDEM_API void sedem_front_init(sedem_front *front);

/* Measure the front of a profile of n >= 2 samples: x[n] finite and strictly ascending (m), z[n] (m;
 * NaN samples, e.g. where sedem_surface_profile found nothing, are left out; +-Inf is an error).
 * options may be NULL for the defaults. A profile with fewer than 2 finite heights, or where nothing
 * is found, is a result (flags), not an error. On error *front is not written. */
SEDEM_API sedem_status sedem_measure_front(size_t n, const double *x, const double *z,
                                           const sedem_front_options *options, sedem_front *front);

/* Classes of brink-trajectory intervals. */
typedef enum sedem_trajectory_class {
    SEDEM_TRAJECTORY_STATIONARY = 0,     /* |dx| <= tol and |dz| <= tol */
    SEDEM_TRAJECTORY_PROGRADATION = 1,   /* dx > tol and dz < dx: seaward, below 45 degrees (rising,
                                            level or falling) */
    SEDEM_TRAJECTORY_AGGRADATION = 2,    /* dz > tol and dz >= dx >= -tol: upward, 45 degrees or
                                            steeper */
    SEDEM_TRAJECTORY_RETROGRADATION = 3, /* dx < -tol: landward */
    SEDEM_TRAJECTORY_FALL = 4,           /* |dx| <= tol and dz < -tol: the brink drops in place */
    /* Reserved, never returned (see sedem_status). */
    SEDEM_TRAJECTORY_RESERVED_MIN_ = -0x7fffffff - 1,
    SEDEM_TRAJECTORY_RESERVED_MAX_ = 0x7fffffff
} sedem_trajectory_class;

/* Classify the n - 1 intervals between n successive brink positions brink_xz[2n] (x z pairs, m, in
 * time order): for interval k, dx = direction * (x[k+1] - x[k]) (seaward displacement) and
 * dz = z[k+1] - z[k] (rise); tol_m (m, finite, >= 0) is the tolerance; the five classes above are
 * a partition of all (dx, dz). classes_out receives n - 1 sedem_trajectory_class values (*needed;
 * 0 for n < 2). */
SEDEM_API sedem_status sedem_classify_trajectory(size_t n, const double *brink_xz, int32_t direction,
                                                 double tol_m, int32_t *classes_out, size_t length,
                                                 size_t *needed);

/* Failure depth at a delta front (docs/analysis.md, "Failure depth"): how deep below the surface
 * profile the deepest connected band of localised shear reaches.
 *  - localised disc: shear_strain >= band_strain (e.g. SEDEM_STRAIN_MAX_SHEAR of
 *    sedem_strain_between over the paper's 1.5 ka window); NaN is never localised;
 *  - band: a connected set of localised discs, two connecting when their centres lie within
 *    link_factor x (r_i + r_j); a band counts if the diagonal of its centres' bounding box is at
 *    least min_band_extent_m (a lone rattler and its neighbours are no band);
 *  - zone: seaward distance s = direction x from (brink - landward_margin_fraction x front height)
 *    to the toe, taken from front (flags SEDEM_FRONT_BRINK and SEDEM_FRONT_TOE, height > 0);
 *  - a disc's depth: the profile (finite samples, linearly interpolated) above its centre minus
 *    its centre's z, at least 0; a band's depth: the largest depth of its discs inside the zone;
 *  - the result: the deepest band reaching into the zone, its depth (m) and depth / front height. */
typedef enum sedem_failure_flag {
    SEDEM_FAILURE_FRONT = 1u << 0, /* the front had a brink, a toe and a height > 0: a zone to search */
    SEDEM_FAILURE_BAND = 1u << 1   /* a band was found; depth_m and the band fields are set */
} sedem_failure_flag;

typedef struct sedem_failure_options {
    size_t struct_size;              /* sizeof(sedem_failure_options); set by sedem_failure_options_init */
    int32_t direction;               /* +1: progradation towards +x, -1: towards -x; default +1 */
    double band_strain;              /* shear strain of a localised disc (finite, > 0); default 0.01 */
    double link_factor;              /* >= 1; default 1.5 */
    double min_band_extent_m;        /* m, >= 0; 0 = 10 mean disc radii; default 0 */
    double landward_margin_fraction; /* >= 0; default 0.5 */
} sedem_failure_options;

SEDEM_API void sedem_failure_options_init(sedem_failure_options *options);

typedef struct sedem_failure {
    size_t struct_size;            /* sizeof(sedem_failure); set by sedem_failure_init */
    uint32_t flags;                /* OR of sedem_failure_flag; quantities not found are NaN */
    double depth_m;                /* depth of the deepest band below the profile (m) */
    double depth_fraction;         /* depth_m / the front height */
    double deepest_x_m, deepest_z_m; /* centre of that band's deepest disc in the zone (m) */
    size_t band_discs;             /* discs in that band */
    double band_x_min_m, band_x_max_m; /* x-range of that band's disc centres (m) */
    size_t bands;                  /* bands reaching into the zone */
    size_t localised_discs;        /* discs with shear_strain >= band_strain, anywhere */
    double min_band_extent_used_m; /* the minimum band extent used (m) */
} sedem_failure;

SEDEM_API void sedem_failure_init(sedem_failure *failure);

/* Measure the failure depth of n_discs discs: centres disc_xz[2 n_discs] (x z pairs, m, finite),
 * radii[n_discs] (m, > 0), shear_strain[n_discs] (finite or NaN), on the profile
 * profile_x[n_profile] (strictly ascending, m) / profile_z[n_profile] (m; NaN samples are left out)
 * whose front is *front (e.g. from sedem_measure_front; its struct_size must be set). options may
 * be NULL for the defaults. No front or no band is a result (flags), not an error. On error
 * *failure is not written. */
SEDEM_API sedem_status sedem_measure_failure_depth(size_t n_discs, const double *disc_xz, const double *radii,
                                                   const double *shear_strain, size_t n_profile,
                                                   const double *profile_x, const double *profile_z,
                                                   const sedem_front *front, const sedem_failure_options *options,
                                                   sedem_failure *failure);

/* ---- Calibration (docs/calibration.md) --------------------------------------------------------
 * The two tests Hardy (2018) calibrated his elements with, on a material the caller gives: the
 * angle of repose of a poured half-heap, and biaxial compression at several confining pressures
 * (peak and critical-state friction angle and the cohesion intercept of the Mohr-Coulomb fit).
 * Each runs its own simulations and returns when done (seconds to minutes: about 100 s for the
 * repose of 1,600 half-resolution discs and 15 s for a 1,500-disc biaxial test at three pressures on
 * one thread). No handle: errors are in sedem_last_error(NULL). The material's friction is the
 * interparticle mu; its normal_damping_ratio > 0 turns the normal dashpot on. */
typedef struct sedem_repose_options {
    size_t struct_size;        /* sizeof(sedem_repose_options); set by sedem_repose_options_init */
    double radius_min;         /* m; default 12.5 (the half-resolution experiments) */
    double radius_max;         /* m; default 31.25 */
    double radius_mean;        /* m; 0 = uniform in [min, max], else truncated exponential; default 15.42 */
    int32_t rotation;          /* 1: rotating discs, 0: not (default) */
    double viscous_damping;    /* nu, kg/s per metre (>= 0); default 1e5 */
    double gravity;            /* m/s^2 (> 0), downwards; default 9.81 */
    double time_step_safety;   /* dt = factor sqrt(m_min / K_n), in (0, 1.41]; default 0.3 */
    size_t discs;              /* >= 1; default 1600 */
    size_t discs_per_pour;     /* >= 1; default 10 */
    uint64_t seed;             /* default 1 */
    int32_t threads;           /* OpenMP threads, 0 = OpenMP's default; default 1 */
} sedem_repose_options;

SEDEM_API void sedem_repose_options_init(sedem_repose_options *options);

typedef struct sedem_repose_result {
    size_t struct_size;        /* sizeof(sedem_repose_result); set by sedem_repose_result_init */
    double angle_deg;          /* least-squares slope of the surface over 20-80 % of the runout */
    double bulk_angle_deg;     /* atan(height / runout) */
    double fit_residual_m;     /* RMS of the surface about that line (m) */
    double runout_m, height_m; /* m */
    int32_t settled;           /* 1 if the heap came to rest within the time limit */
    uint64_t lost;             /* discs that left the domain */
    double max_overlap_ratio;  /* largest overlap / radius at the end */
    double model_time_s;       /* simulated time (s) */
    uint64_t steps;
} sedem_repose_result;

SEDEM_API void sedem_repose_result_init(sedem_repose_result *result);

/* Pour options->discs discs of *material against a wall on a rough floor and measure the angle of
 * repose (docs/calibration.md, "Procedure"). On error *result is not written. A heap that did not
 * settle is a result (settled 0), not an error. */
SEDEM_API sedem_status sedem_calibrate_repose(const sedem_material *material, const sedem_repose_options *options,
                                              sedem_repose_result *result);

typedef struct sedem_biaxial_options {
    size_t struct_size;          /* sizeof(sedem_biaxial_options); set by sedem_biaxial_options_init */
    double radius_min, radius_max, radius_mean; /* m, as sedem_repose_options; defaults 12.5, 31.25, 15.42 */
    int32_t rotation;            /* 1: rotating discs, 0: not (default) */
    double viscous_damping;      /* kg/s per metre; default 1e5 */
    double time_step_safety;     /* default 0.3 */
    size_t discs;                /* >= 16; default 1000 */
    uint64_t seed;               /* default 1 */
    int32_t threads;             /* default 1 */
    double compaction_friction;  /* interparticle mu while the sample compacts (>= 0); default 0.1,
                                    which packs the default radii to the experiments' deposit porosity */
    double max_axial_strain;     /* end of the shear, in (0, 0.5); default 0.15 */
    double critical_from;        /* the critical state is the mean from this axial strain on, in
                                    (0, max_axial_strain); default 0.10 */
} sedem_biaxial_options;

SEDEM_API void sedem_biaxial_options_init(sedem_biaxial_options *options);

typedef struct sedem_biaxial_test {
    double confining_pa;         /* sigma_3 (Pa) */
    double porosity;             /* after compaction */
    double peak_angle_deg;       /* largest mobilised friction angle (stresses over 1 % axial strain) */
    double peak_axial_strain;
    double critical_angle_deg;   /* mean mobilised angle over the critical-state strains */
    int32_t compacted;           /* 1 if the compaction reached its tolerance */
} sedem_biaxial_test;

typedef struct sedem_biaxial_result {
    size_t struct_size;          /* sizeof(sedem_biaxial_result); set by sedem_biaxial_result_init */
    double peak_friction_angle_deg, peak_friction_angle_se_deg; /* Mohr-Coulomb fit of the peaks */
    double peak_cohesion_pa, peak_cohesion_se_pa;
    double bulk_friction;        /* tan(peak friction angle) */
    double critical_friction_angle_deg, critical_friction_angle_se_deg;
    double critical_cohesion_pa, critical_cohesion_se_pa;
    int32_t compacted;           /* 1 if every compaction reached its tolerance */
} sedem_biaxial_result;

SEDEM_API void sedem_biaxial_result_init(sedem_biaxial_result *result);

/* Biaxial compression of a sample of *material at n_pressures confining pressures confining_pa[]
 * (Pa, finite, > 0; n_pressures >= 1; with one pressure the envelope goes through the origin and
 * the cohesions are 0). tests may be NULL; else it receives n_pressures entries (length >= n_pressures,
 * else SEDEM_ERR_BUFFER_TOO_SMALL with *needed). The standard errors need >= 3 pressures (else 0).
 * On error nothing is written. */
SEDEM_API sedem_status sedem_calibrate_biaxial(const sedem_material *material, const sedem_biaxial_options *options,
                                               size_t n_pressures, const double *confining_pa,
                                               sedem_biaxial_test *tests, size_t length, size_t *needed,
                                               sedem_biaxial_result *result);

/* ---------------------------------------------------------------------------------------------
 * Checkpoint and restart (layout: docs/output-format.md, "Checkpoint files")
 *
 * sedem_save writes the whole state of a simulator to an HDF5 file: options, materials, bodies
 * and their motion, discs with their contact history, neighbour lists, bonds and their breaks,
 * counters and time; for a scene simulator also the scene as it stands (host changes included),
 * its schedule, the per-disc records, strain references and the random generator. A simulator
 * loaded by sedem_load continues bitwise as the saved one would, on any thread count (results
 * never depend on it), with the same library build. Saving does not change the simulator; the file
 * is written under path + ".tmp" and renamed, so a failed save leaves an earlier file at path as it
 * was. sedem_load makes a new handle (a scene simulator if a scene was saved) with the saved
 * thread count. A missing, truncated, damaged (every dataset has a checksum) or foreign file, or
 * one of another checkpoint version, is SEDEM_ERR_INVALID_ARGUMENT with a message naming the file
 * (in sedem_last_error(NULL) for sedem_load); *sim is then NULL.
 * ------------------------------------------------------------------------------------------- */
SEDEM_API sedem_status sedem_save(const sedem_sim *sim, const char *path);
SEDEM_API sedem_status sedem_load(const char *path, sedem_sim **sim);

/* ---------------------------------------------------------------------------------------------
 * Run files: the HDF5 + XDMF output `sedem run` writes (docs/output-format.md), from any host
 *
 * sedem_run_file_create makes (truncates) path and the XDMF index beside it (path with its
 * extension replaced by .xdmf; unknown flags are SEDEM_ERR_INVALID_ARGUMENT), with the metadata of a scene simulator (scene text, seed, time
 * compression, duration) or empty metadata for a plain one. Each sedem_run_file_write appends a
 * snapshot of sim as it is now, flushed before the call returns, so a host that dies keeps every
 * snapshot it wrote: for a scene simulator every block `sedem run` writes (deposition records,
 * surface profile, front, strain, bonds), at the scene's time and sea level when time_ka and
 * sea_level_m are NAN; for a plain simulator the discs and the boundary, at the geological time
 * time_ka (ka) and sea level sea_level_m (m) the host gives (finite; times never decreasing).
 * Errors of a write (SEDEM_ERR_INVALID_ARGUMENT for bad values, SEDEM_ERR_INTERNAL for a failed
 * HDF5 write such as a full disk) are in sedem_run_file_last_error(file) and leave the file as it
 * was. sedem_run_file_close closes and frees the handle (NULL: nothing to do) and reports a failed
 * close. A run file handle is not thread-safe; it does not keep sim alive.
 * ------------------------------------------------------------------------------------------- */
typedef struct sedem_run_file sedem_run_file;

/* Flags of sedem_run_file_create. */
enum {
    /* Also write the VTK series beside the file: <stem>_vtk/NNNNNN.vtu per snapshot (discs as
     * vertices, segments as lines) and <stem>.pvd listing them; meshio and ParaView read both. */
    SEDEM_RUN_FILE_VTK_SERIES = 1u << 0
};

SEDEM_API sedem_status sedem_run_file_create(const sedem_sim *sim, const char *path, uint32_t flags,
                                             sedem_run_file **file);
SEDEM_API sedem_status sedem_run_file_write(sedem_run_file *file, const sedem_sim *sim, double time_ka,
                                            double sea_level_m);
SEDEM_API sedem_status sedem_run_file_close(sedem_run_file *file);
/* The message of the last failed call on file ("" if none); for file NULL, sedem_last_error(NULL). */
SEDEM_API const char *sedem_run_file_last_error(const sedem_run_file *file);
/* Snapshots written so far. */
SEDEM_API sedem_status sedem_run_file_get_snapshot_count(const sedem_run_file *file, size_t *count);

#ifdef __cplusplus
}
#endif

#endif /* SEDEM_H */
