// The extern "C" layer: NULL checks, C++ exceptions -> status + last-error message, nothing else.
// All physics validation lives in the core, which throws before changing anything.
#include <algorithm>
#include <cstddef>
#include <cstring>
#include <functional>
#include <memory>
#include <new>
#include <string>
#include <vector>

#include <cmath>
#include <ctime>
#include <random>

#include "analysis/failure.hpp"
#include "analysis/front.hpp"
#include "analysis/strain.hpp"
#include "analysis/surface.hpp"
#include "core/accuracy.hpp"
#include "core/error.hpp"
#include "core/simulation.hpp"
#include "core/version.hpp"
#include "delta/biaxial.hpp"
#include "delta/delta_run.hpp"
#include "io/run_output.hpp"
#include "io/state_file.hpp"
#include "delta/repose.hpp"
#include "deposition/packages.hpp"
#include "scene/scene_yaml.hpp"
#include "sedem/sedem.h"

// A handle owns either a plain Simulation or a scene's DeltaRun (which owns its Simulation); every
// simulator call goes through `sim`.
struct sedem_sim {
    std::unique_ptr<sedem::Simulation> own;
    std::unique_ptr<sedem::delta::DeltaRun> delta;
    sedem::Simulation &sim;
    mutable std::string last_error;
    explicit sedem_sim(const sedem::SimulationOptions &o)
        : own(std::make_unique<sedem::Simulation>(o)), sim(*own) {}
    explicit sedem_sim(std::unique_ptr<sedem::delta::DeltaRun> d) : delta(std::move(d)), sim(delta->simulation()) {}
    explicit sedem_sim(std::unique_ptr<sedem::Simulation> s) : own(std::move(s)), sim(*own) {}
};

struct sedem_run_file {
    std::unique_ptr<sedem::io::RunWriter> writer;
    mutable std::string last_error;
};

namespace {

thread_local std::string g_last_error;  // errors with no valid handle

template <class F> sedem_status guard(const sedem_sim *h, F &&body) {
    std::string &err = h ? h->last_error : g_last_error;
    try {
        body();
        return SEDEM_OK;
    } catch (const sedem::Error &e) {
        err = e.what();
        return e.status;
    } catch (const std::bad_alloc &) {
        err = "out of memory";
        return SEDEM_ERR_OUT_OF_MEMORY;
    } catch (const std::exception &e) {
        err = std::string("internal error: ") + e.what();
        return SEDEM_ERR_INTERNAL;
    } catch (...) {
        err = "internal error";
        return SEDEM_ERR_INTERNAL;
    }
}

sedem_status null_handle(const char *fn) {
    g_last_error = std::string(fn) + ": simulator handle is NULL";
    return SEDEM_ERR_NULL_ARGUMENT;
}

template <class... P> void require(const char *fn, P... ptrs) {
    const void *list[] = {static_cast<const void *>(ptrs)...};
    for (std::size_t k = 0; k < sizeof...(P); ++k)
        if (!list[k]) sedem::fail(SEDEM_ERR_NULL_ARGUMENT, fn, ": required pointer argument ", k + 1, " is NULL");
}

void require_buffer(const char *fn, const void *out, std::size_t length, std::size_t need, std::size_t *needed) {
    if (needed) *needed = need;
    if (length < need) sedem::fail(SEDEM_ERR_BUFFER_TOO_SMALL, fn, ": buffer holds ", length, " elements, ", need, " needed");
    if (need > 0 && !out) sedem::fail(SEDEM_ERR_NULL_ARGUMENT, fn, ": output buffer is NULL");
}

void require_struct(const char *fn, std::size_t got, std::size_t min) {
    if (got < min) sedem::fail(SEDEM_ERR_INVALID_ARGUMENT, fn, ": struct_size ", got, " is smaller than ", min,
                              " (initialise the struct with its _init function)");
}

// Lower layers name the argument at fault; the argument at fault; prefix the C function's name.
template <class F> void in_context(const char *fn, F &&body) {
    try {
        body();
    } catch (const sedem::Error &e) {
        throw sedem::Error(e.status, std::string(fn) + ": " + e.what());
    }
}

// guard() for calls on a run file: the message goes to the file's last error.
template <class F> sedem_status run_file_guard(const sedem_run_file *f, F &&body) {
    try {
        body();
        return SEDEM_OK;
    } catch (const sedem::Error &e) {
        f->last_error = e.what();
        return e.status;
    } catch (const std::bad_alloc &) {
        f->last_error = "out of memory";
        return SEDEM_ERR_OUT_OF_MEMORY;
    } catch (const std::exception &e) {
        f->last_error = std::string("internal error: ") + e.what();
        return SEDEM_ERR_INTERNAL;
    } catch (...) {
        f->last_error = "internal error";
        return SEDEM_ERR_INTERNAL;
    }
}

#define SEDEM_HANDLE(fn) \
    if (!sim) return null_handle(fn)

}  // namespace

extern "C" {

SEDEM_API const char *sedem_last_error(const sedem_sim *sim) {
    return sim ? sim->last_error.c_str() : g_last_error.c_str();
}

SEDEM_API const char *sedem_status_name(sedem_status s) {
    switch (s) {
        case SEDEM_OK: return "SEDEM_OK";
        case SEDEM_ERR_NULL_ARGUMENT: return "SEDEM_ERR_NULL_ARGUMENT";
        case SEDEM_ERR_INVALID_ARGUMENT: return "SEDEM_ERR_INVALID_ARGUMENT";
        case SEDEM_ERR_UNKNOWN_ID: return "SEDEM_ERR_UNKNOWN_ID";
        case SEDEM_ERR_BUFFER_TOO_SMALL: return "SEDEM_ERR_BUFFER_TOO_SMALL";
        case SEDEM_ERR_WRONG_ORDER: return "SEDEM_ERR_WRONG_ORDER";
        case SEDEM_ERR_UNSTABLE_TIME_STEP: return "SEDEM_ERR_UNSTABLE_TIME_STEP";
        case SEDEM_ERR_EFFECT_OFF: return "SEDEM_ERR_EFFECT_OFF";
        case SEDEM_ERR_OUT_OF_MEMORY: return "SEDEM_ERR_OUT_OF_MEMORY";
        case SEDEM_ERR_INTERNAL: return "SEDEM_ERR_INTERNAL";
        case SEDEM_ERR_INSTABILITY: return "SEDEM_ERR_INSTABILITY";
        case SEDEM_ERR_CANCELLED: return "SEDEM_ERR_CANCELLED";
        default: break;
    }
    return "SEDEM_STATUS_UNKNOWN";
}

#define SEDEM_STR2(x) #x
#define SEDEM_STR(x) SEDEM_STR2(x)
SEDEM_API const char *sedem_version_string(void) {
    return SEDEM_STR(SEDEM_VERSION_MAJOR) "." SEDEM_STR(SEDEM_VERSION_MINOR) "." SEDEM_STR(SEDEM_VERSION_PATCH);
}
SEDEM_API int sedem_abi_version(void) { return SEDEM_ABI_VERSION; }

SEDEM_API void sedem_options_init(sedem_options *o) {
    if (!o) return;
    const sedem::SimulationOptions d;
    std::memset(o, 0, sizeof *o);
    o->struct_size = sizeof *o;
    o->effects = d.effects;
    o->threads = d.threads;
    for (int k = 0; k < 2; ++k) {
        o->domain_min[k] = d.domain_min[k];
        o->domain_max[k] = d.domain_max[k];
        o->gravity[k] = d.gravity[k];
    }
    o->viscous_damping = d.viscous_damping;
    o->neighbour_skin = d.neighbour_skin;
    o->time_step_safety = d.time_step_safety;
    o->guard_interval_steps = d.guard_interval_steps;
    o->guard_max_overlap_ratio = d.guard_max_overlap_ratio;
    o->guard_max_speed = d.guard_max_speed;
}

SEDEM_API sedem_status sedem_options_set_accuracy(sedem_options *options, sedem_accuracy accuracy) {
    return guard(nullptr, [&] {
        require("sedem_options_set_accuracy", options);
        require_struct("sedem_options_set_accuracy", options->struct_size, offsetof(sedem_options, guard_interval_steps));
        const int a = static_cast<int>(accuracy);
        if (a < 0 || a >= sedem::accuracy_count)
            sedem::fail(SEDEM_ERR_INVALID_ARGUMENT, "sedem_options_set_accuracy: unknown preset ", a,
                        " (SEDEM_ACCURACY_DRAFT, _STANDARD or _REFERENCE)");
        options->time_step_safety = sedem::accuracy_time_step_safety(static_cast<sedem::Accuracy>(a));
    });
}

SEDEM_API sedem_status sedem_create(const sedem_options *options, sedem_sim **sim) {
    if (!sim) {
        g_last_error = "sedem_create: output pointer sim is NULL";
        return SEDEM_ERR_NULL_ARGUMENT;
    }
    *sim = nullptr;
    return guard(nullptr, [&] {
        sedem::SimulationOptions o;
        if (options) {
            // The guard fields came in 0.2: a caller compiled against 0.1 passes the older, shorter
            // struct and gets the guard's defaults.
            require_struct("sedem_create", options->struct_size, offsetof(sedem_options, guard_interval_steps));
            o.effects = options->effects;
            o.threads = options->threads;
            for (int k = 0; k < 2; ++k) {
                o.domain_min[k] = options->domain_min[k];
                o.domain_max[k] = options->domain_max[k];
                o.gravity[k] = options->gravity[k];
            }
            o.viscous_damping = options->viscous_damping;
            o.neighbour_skin = options->neighbour_skin;
            o.time_step_safety = options->time_step_safety;
            if (options->struct_size >= sizeof(sedem_options)) {
                o.guard_interval_steps = options->guard_interval_steps;
                o.guard_max_overlap_ratio = options->guard_max_overlap_ratio;
                o.guard_max_speed = options->guard_max_speed;
            }
        }
        *sim = new sedem_sim(o);
    });
}

SEDEM_API void sedem_destroy(sedem_sim *sim) { delete sim; }

SEDEM_API void sedem_instability_init(sedem_instability *f) {
    if (!f) return;
    std::memset(f, 0, sizeof *f);
    f->struct_size = sizeof *f;
    f->disc_id = f->other_id = UINT64_MAX;
}

SEDEM_API sedem_status sedem_get_instability(const sedem_sim *sim, sedem_instability *f) {
    SEDEM_HANDLE("sedem_get_instability");
    return guard(sim, [&] {
        require("sedem_get_instability", f);
        require_struct("sedem_get_instability", f->struct_size, sizeof(sedem_instability));
        const sedem::Instability &i = sim->sim.instability();
        f->cause = i.cause;
        f->step = i.step;
        f->time = i.time;
        f->disc_id = i.disc_id;
        f->other_id = i.other_id;
        f->value = i.value;
        f->limit = i.limit;
        f->restored_step = i.restored_step;
    });
}

SEDEM_API sedem_status sedem_get_effects(const sedem_sim *sim, uint32_t *effects) {
    SEDEM_HANDLE("sedem_get_effects");
    return guard(sim, [&] {
        require("sedem_get_effects", effects);
        *effects = sim->sim.effects();
    });
}

// --- materials ------------------------------------------------------------------------------
SEDEM_API void sedem_material_init(sedem_material *m) {
    if (!m) return;
    const sedem::Material d;
    std::memset(m, 0, sizeof *m);
    m->struct_size = sizeof *m;
    m->density = d.density;
    m->normal_stiffness = d.normal_stiffness;
    m->shear_stiffness = d.shear_stiffness;
    m->friction = d.friction;
    m->normal_damping_ratio = d.normal_damping_ratio;
    m->rolling_friction = d.rolling_friction;
    m->rolling_damping_ratio = d.rolling_damping_ratio;
}

namespace {
// The one reading of a caller's sedem_material. A caller built against 0.1 passes the struct
// without the rolling fields (its struct_size ends before them) and gets their defaults; any other
// size must hold the whole struct.
sedem::Material material_of(const char *fn, const sedem_material *m) {
    if (!m) sedem::fail(SEDEM_ERR_NULL_ARGUMENT, fn, ": material is NULL");
    constexpr std::size_t v01 = offsetof(sedem_material, rolling_friction);  // the struct of 0.1
    if (m->struct_size != v01) require_struct(fn, m->struct_size, sizeof(sedem_material));
    sedem::Material out;
    out.density = m->density;
    out.normal_stiffness = m->normal_stiffness;
    out.shear_stiffness = m->shear_stiffness;
    out.friction = m->friction;
    out.normal_damping_ratio = m->normal_damping_ratio;
    if (m->struct_size != v01) {
        out.rolling_friction = m->rolling_friction;
        out.rolling_damping_ratio = m->rolling_damping_ratio;
    }
    return out;
}
}  // namespace

SEDEM_API sedem_status sedem_add_material(sedem_sim *sim, const sedem_material *material, int32_t *material_id) {
    SEDEM_HANDLE("sedem_add_material");
    return guard(sim, [&] {
        require("sedem_add_material", material, material_id);
        *material_id = sim->sim.add_material(material_of("sedem_add_material", material));
    });
}

SEDEM_API sedem_status sedem_get_material_count(const sedem_sim *sim, int32_t *count) {
    SEDEM_HANDLE("sedem_get_material_count");
    return guard(sim, [&] {
        require("sedem_get_material_count", count);
        *count = sim->sim.material_count();
    });
}

// --- boundaries -------------------------------------------------------------------------------
SEDEM_API sedem_status sedem_add_body(sedem_sim *sim, double friction, int32_t *body_id) {
    SEDEM_HANDLE("sedem_add_body");
    return guard(sim, [&] {
        require("sedem_add_body", body_id);
        *body_id = sim->sim.add_body(friction);
    });
}

SEDEM_API sedem_status sedem_set_body_rolling_friction(sedem_sim *sim, int32_t body_id, double rolling_friction) {
    SEDEM_HANDLE("sedem_set_body_rolling_friction");
    return guard(sim, [&] { sim->sim.set_body_rolling_friction(body_id, rolling_friction); });
}

SEDEM_API sedem_status sedem_add_polyline(sedem_sim *sim, int32_t body_id, const double *xy, size_t n_points,
                                          int closed, int32_t *first_segment) {
    SEDEM_HANDLE("sedem_add_polyline");
    return guard(sim, [&] {
        require("sedem_add_polyline", xy);
        const int first = sim->sim.add_polyline(body_id, xy, n_points, closed != 0);
        if (first_segment) *first_segment = first;
    });
}

SEDEM_API sedem_status sedem_add_elements(sedem_sim *sim, int32_t body_id, const double *xy, const double *radii,
                                          size_t n, int32_t *first_segment) {
    SEDEM_HANDLE("sedem_add_elements");
    return guard(sim, [&] {
        require("sedem_add_elements", xy, radii);
        const int first = sim->sim.add_elements(body_id, xy, radii, n);
        if (first_segment) *first_segment = first;
    });
}

SEDEM_API sedem_status sedem_set_body_motion(sedem_sim *sim, int32_t body_id, const double velocity[2], double omega,
                                             const double pivot[2]) {
    SEDEM_HANDLE("sedem_set_body_motion");
    return guard(sim, [&] {
        require("sedem_set_body_motion", velocity, pivot);
        sim->sim.set_body_motion(body_id, velocity[0], velocity[1], omega, pivot[0], pivot[1]);
    });
}

SEDEM_API sedem_status sedem_get_body_count(const sedem_sim *sim, int32_t *count) {
    SEDEM_HANDLE("sedem_get_body_count");
    return guard(sim, [&] {
        require("sedem_get_body_count", count);
        *count = sim->sim.body_count();
    });
}

SEDEM_API sedem_status sedem_get_segment_count(const sedem_sim *sim, size_t *count) {
    SEDEM_HANDLE("sedem_get_segment_count");
    return guard(sim, [&] {
        require("sedem_get_segment_count", count);
        *count = sim->sim.segments().size();
    });
}

SEDEM_API sedem_status sedem_get_segments(const sedem_sim *sim, double *xyxy, size_t length, size_t *needed) {
    SEDEM_HANDLE("sedem_get_segments");
    return guard(sim, [&] {
        const auto &s = sim->sim.segments();
        require_buffer("sedem_get_segments", xyxy, length, 4 * s.size(), needed);
        for (std::size_t k = 0; k < s.size(); ++k) {
            xyxy[4 * k] = s.ax[k]; xyxy[4 * k + 1] = s.ay[k];
            xyxy[4 * k + 2] = s.bx[k]; xyxy[4 * k + 3] = s.by[k];
        }
    });
}

SEDEM_API sedem_status sedem_get_segment_radii(const sedem_sim *sim, double *radii, size_t length, size_t *needed) {
    SEDEM_HANDLE("sedem_get_segment_radii");
    return guard(sim, [&] {
        const auto &s = sim->sim.segments();
        require_buffer("sedem_get_segment_radii", radii, length, s.size(), needed);
        std::copy(s.radius.begin(), s.radius.end(), radii);
    });
}

SEDEM_API sedem_status sedem_get_body_pose(const sedem_sim *sim, int32_t body_id, double *angle, double offset[2]) {
    SEDEM_HANDLE("sedem_get_body_pose");
    return guard(sim, [&] {
        require("sedem_get_body_pose", angle, offset);
        const sedem::Body &b = sim->sim.body(body_id);
        *angle = b.angle;
        sedem::Segments::from_reference(b, 0.0, 0.0, offset[0], offset[1]);  // where the origin went
    });
}

// --- discs --------------------------------------------------------------------------------------
SEDEM_API sedem_status sedem_add_discs(sedem_sim *sim, size_t n, const double *xy, const double *radii,
                                       const int32_t *materials, const double *vxy, uint64_t *ids) {
    SEDEM_HANDLE("sedem_add_discs");
    return guard(sim, [&] {
        if (n > 0) require("sedem_add_discs", xy, radii, materials);
        sim->sim.add_discs(n, xy, radii, materials, vxy, ids);
    });
}

SEDEM_API sedem_status sedem_remove_discs(sedem_sim *sim, size_t n, const uint64_t *ids) {
    SEDEM_HANDLE("sedem_remove_discs");
    return guard(sim, [&] {
        if (n > 0) require("sedem_remove_discs", ids);
        sim->sim.remove_discs(n, ids);
    });
}

SEDEM_API sedem_status sedem_get_disc_count(const sedem_sim *sim, size_t *count) {
    SEDEM_HANDLE("sedem_get_disc_count");
    return guard(sim, [&] {
        require("sedem_get_disc_count", count);
        *count = sim->sim.disc_count();
    });
}

SEDEM_API sedem_status sedem_get_lost_count(const sedem_sim *sim, uint64_t *count) {
    SEDEM_HANDLE("sedem_get_lost_count");
    return guard(sim, [&] {
        require("sedem_get_lost_count", count);
        *count = sim->sim.lost_count();
    });
}

SEDEM_API int sedem_field_components(sedem_field field) {
    switch (field) {
        case SEDEM_FIELD_POSITION:
        case SEDEM_FIELD_VELOCITY:
        case SEDEM_FIELD_FORCE: return 2;
        case SEDEM_FIELD_RADIUS:
        case SEDEM_FIELD_MASS:
        case SEDEM_FIELD_CREATION_TIME:
        case SEDEM_FIELD_ANGLE:
        case SEDEM_FIELD_ANGULAR_VELOCITY:
        case SEDEM_FIELD_TORQUE: return 1;
        default: return 0;
    }
}

SEDEM_API sedem_status sedem_get_field(const sedem_sim *sim, sedem_field field, double *out, size_t length,
                                       size_t *needed) {
    SEDEM_HANDLE("sedem_get_field");
    return guard(sim, [&] {
        const int comp = sedem_field_components(field);
        if (comp == 0) sedem::fail(SEDEM_ERR_INVALID_ARGUMENT, "sedem_get_field: unknown field ", static_cast<int>(field));
        const sedem::ParticleStore &p = sim->sim.particles();
        const bool rot_field = field == SEDEM_FIELD_ANGLE || field == SEDEM_FIELD_ANGULAR_VELOCITY || field == SEDEM_FIELD_TORQUE;
        if (rot_field && !p.rotation)
            sedem::fail(SEDEM_ERR_EFFECT_OFF, "sedem_get_field: angle, angular velocity and torque need SEDEM_EFFECT_ROTATION");
        const auto &order = sim->sim.id_order();
        require_buffer("sedem_get_field", out, length, comp * order.size(), needed);
        const std::vector<double> *a = nullptr, *b = nullptr;
        switch (field) {
            case SEDEM_FIELD_POSITION: a = &p.x; b = &p.y; break;
            case SEDEM_FIELD_VELOCITY: a = &p.vx; b = &p.vy; break;
            case SEDEM_FIELD_FORCE: a = &p.fx; b = &p.fy; break;
            case SEDEM_FIELD_RADIUS: a = &p.radius; break;
            case SEDEM_FIELD_MASS: a = &p.mass; break;
            case SEDEM_FIELD_CREATION_TIME: a = &p.created; break;
            case SEDEM_FIELD_ANGLE: a = &p.angle; break;
            case SEDEM_FIELD_ANGULAR_VELOCITY: a = &p.omega; break;
            case SEDEM_FIELD_TORQUE: a = &p.torque; break;
            default: break;
        }
        for (std::size_t k = 0; k < order.size(); ++k) {
            if (comp == 2) {
                out[2 * k] = (*a)[order[k]];
                out[2 * k + 1] = (*b)[order[k]];
            } else {
                out[k] = (*a)[order[k]];
            }
        }
    });
}

SEDEM_API sedem_status sedem_get_ids(const sedem_sim *sim, uint64_t *out, size_t length, size_t *needed) {
    SEDEM_HANDLE("sedem_get_ids");
    return guard(sim, [&] {
        const auto &order = sim->sim.id_order();
        require_buffer("sedem_get_ids", out, length, order.size(), needed);
        for (std::size_t k = 0; k < order.size(); ++k) out[k] = sim->sim.particles().id[order[k]];
    });
}

SEDEM_API sedem_status sedem_get_materials(const sedem_sim *sim, int32_t *out, size_t length, size_t *needed) {
    SEDEM_HANDLE("sedem_get_materials");
    return guard(sim, [&] {
        const auto &order = sim->sim.id_order();
        require_buffer("sedem_get_materials", out, length, order.size(), needed);
        for (std::size_t k = 0; k < order.size(); ++k) out[k] = sim->sim.particles().material[order[k]];
    });
}

// --- bonds ----------------------------------------------------------------------------------------
SEDEM_API void sedem_bond_params_init(sedem_bond_params *p) {
    if (!p) return;
    *p = sedem_bond_params{};
    p->struct_size = sizeof *p;
}

namespace {
sedem::bond::Params bond_params(const char *fn, const sedem_bond_params *p) {
    require(fn, p);
    require_struct(fn, p->struct_size, sizeof(sedem_bond_params));
    return {p->normal_stiffness, p->shear_stiffness, p->tensile_strength, p->shear_strength};
}
// Any of a getter's buffers may be NULL (skipped); those given must hold what is needed.
void require_optional(const char *fn, const char *what, std::size_t length, std::size_t need, std::size_t *needed) {
    if (needed) *needed = need;
    if (length < need)
        sedem::fail(SEDEM_ERR_BUFFER_TOO_SMALL, fn, ": buffers hold ", length, " ", what, ", ", need, " needed");
}
}  // namespace

SEDEM_API sedem_status sedem_add_bonds(sedem_sim *sim, size_t n, const uint64_t *ids_a, const uint64_t *ids_b,
                                       const sedem_bond_params *params) {
    SEDEM_HANDLE("sedem_add_bonds");
    return guard(sim, [&] {
        const sedem::bond::Params p = bond_params("sedem_add_bonds", params);
        if (n > 0) require("sedem_add_bonds", ids_a, ids_b);
        in_context("sedem_add_bonds", [&] { sim->sim.add_bonds(n, ids_a, ids_b, p); });
    });
}

SEDEM_API sedem_status sedem_bond_touching(sedem_sim *sim, size_t n, const uint64_t *ids, int32_t partner_material,
                                           double max_gap_m, const sedem_bond_params *params, uint64_t *made) {
    SEDEM_HANDLE("sedem_bond_touching");
    return guard(sim, [&] {
        const sedem::bond::Params p = bond_params("sedem_bond_touching", params);
        if (n > 0) require("sedem_bond_touching", ids);
        std::uint64_t m = 0;
        in_context("sedem_bond_touching", [&] { m = sim->sim.bond_touching(n, ids, partner_material, max_gap_m, p); });
        if (made) *made = m;
    });
}

SEDEM_API sedem_status sedem_get_bond_counts(const sedem_sim *sim, uint64_t *intact, uint64_t *broken, uint64_t *dropped) {
    SEDEM_HANDLE("sedem_get_bond_counts");
    return guard(sim, [&] {
        require("sedem_get_bond_counts", intact, broken, dropped);
        *intact = sim->sim.bonds().size();
        *broken = sim->sim.bond_breaks().size();
        *dropped = sim->sim.bonds_dropped();
    });
}

SEDEM_API sedem_status sedem_get_bonds(const sedem_sim *sim, uint64_t *ids, double *tension, double *shear_force,
                                       double *created, size_t length, size_t *needed) {
    SEDEM_HANDLE("sedem_get_bonds");
    return guard(sim, [&] {
        const sedem::BondStore &b = sim->sim.bonds();
        require_optional("sedem_get_bonds", "bonds", length, b.size(), needed);
        std::vector<double> tn, sh;
        if (tension || shear_force) sim->sim.bond_forces(tn, sh);
        for (std::size_t q = 0; q < b.size(); ++q) {
            const std::size_t k = b.by_id[q];
            if (ids) { ids[2 * q] = b.id_a[k]; ids[2 * q + 1] = b.id_b[k]; }
            if (tension) tension[q] = tn[k];
            if (shear_force) shear_force[q] = sh[k];
            if (created) created[q] = b.created[k];
        }
    });
}

SEDEM_API sedem_status sedem_get_bond_breaks(const sedem_sim *sim, size_t first, uint64_t *ids, double *time, double *xy,
                                             double *force, int32_t *mode, size_t length, size_t *needed) {
    SEDEM_HANDLE("sedem_get_bond_breaks");
    return guard(sim, [&] {
        const auto &br = sim->sim.bond_breaks();
        const std::size_t from = std::min(first, br.size()), n = br.size() - from;
        require_optional("sedem_get_bond_breaks", "breaks", length, n, needed);
        for (std::size_t k = 0; k < n; ++k) {
            const sedem::BondBreak &e = br[from + k];
            if (ids) { ids[2 * k] = e.a; ids[2 * k + 1] = e.b; }
            if (time) time[k] = e.time;
            if (xy) { xy[2 * k] = e.x; xy[2 * k + 1] = e.y; }
            if (force) force[k] = e.force;
            if (mode) mode[k] = e.mode;
        }
    });
}

// --- time -----------------------------------------------------------------------------------------
SEDEM_API sedem_status sedem_set_time_step(sedem_sim *sim, double dt) {
    SEDEM_HANDLE("sedem_set_time_step");
    return guard(sim, [&] { sim->sim.set_time_step(dt); });
}

SEDEM_API sedem_status sedem_get_time_step(const sedem_sim *sim, double *dt) {
    SEDEM_HANDLE("sedem_get_time_step");
    return guard(sim, [&] {
        require("sedem_get_time_step", dt);
        *dt = sim->sim.time_step();
    });
}

SEDEM_API sedem_status sedem_get_time_step_limit(const sedem_sim *sim, double *dt_limit) {
    SEDEM_HANDLE("sedem_get_time_step_limit");
    return guard(sim, [&] {
        require("sedem_get_time_step_limit", dt_limit);
        *dt_limit = sim->sim.time_step_limit();
    });
}

SEDEM_API sedem_status sedem_step(sedem_sim *sim, uint64_t n) {
    SEDEM_HANDLE("sedem_step");
    return guard(sim, [&] { sim->sim.step(n); });
}

SEDEM_API sedem_status sedem_advance(sedem_sim *sim, double duration) {
    SEDEM_HANDLE("sedem_advance");
    return guard(sim, [&] { sim->sim.advance(duration); });
}

SEDEM_API sedem_status sedem_get_time(const sedem_sim *sim, double *time) {
    SEDEM_HANDLE("sedem_get_time");
    return guard(sim, [&] {
        require("sedem_get_time", time);
        *time = sim->sim.time();
    });
}

SEDEM_API sedem_status sedem_get_step_count(const sedem_sim *sim, uint64_t *steps) {
    SEDEM_HANDLE("sedem_get_step_count");
    return guard(sim, [&] {
        require("sedem_get_step_count", steps);
        *steps = sim->sim.step_count();
    });
}

// --- diagnostics ----------------------------------------------------------------------------------
SEDEM_API void sedem_diagnostics_init(sedem_diagnostics *d) {
    if (!d) return;
    std::memset(d, 0, sizeof *d);
    d->struct_size = sizeof *d;
}

SEDEM_API sedem_status sedem_get_diagnostics(const sedem_sim *sim, sedem_diagnostics *out) {
    SEDEM_HANDLE("sedem_get_diagnostics");
    return guard(sim, [&] {
        require("sedem_get_diagnostics", out);
        require_struct("sedem_get_diagnostics", out->struct_size, sizeof(sedem_diagnostics));
        const sedem::Diagnostics d = sim->sim.diagnostics();
        out->kinetic_energy = d.kinetic;
        out->elastic_energy = d.elastic;
        out->gravitational_energy = d.gravitational;
        out->dissipated_energy = d.dissipated;
        out->dissipation_tracked = d.dissipation_tracked ? 1 : 0;
        out->contact_count = d.contacts;
        out->boundary_contact_count = d.boundary_contacts;
        out->max_overlap_ratio = d.max_overlap_ratio;
        out->neighbour_rebuilds = d.rebuilds;
        out->memory_bytes = d.memory_bytes;
    });
}

// --- packages -------------------------------------------------------------------------------------
SEDEM_API void sedem_package_init(sedem_package *p) {
    if (!p) return;
    std::memset(p, 0, sizeof *p);
    p->struct_size = sizeof *p;
    p->area = 0.0;
    p->material = 0;
    p->radius_min = 6.25;
    p->radius_max = 15.625;
    p->radius_mean = 7.71;
    p->placement = SEDEM_PLACEMENT_SHORELINE;
    p->sea_level = 0.0;
    p->direction = 1;
    p->wave_base = 20.0;
    p->x_range[0] = -INFINITY;
    p->x_range[1] = INFINITY;
    p->seed = 1;
}

SEDEM_API sedem_status sedem_add_package(sedem_sim *sim, const sedem_package *pk, size_t *placed, double *area_placed,
                                         int *complete) {
    SEDEM_HANDLE("sedem_add_package");
    return guard(sim, [&] {
        require("sedem_add_package", pk);
        require_struct("sedem_add_package", pk->struct_size, sizeof(sedem_package));
        if (!(std::isfinite(pk->area) && pk->area > 0))
            sedem::fail(SEDEM_ERR_INVALID_ARGUMENT, "sedem_add_package: area (m^2) must be finite and > 0, got ", pk->area);
        if (!(std::isfinite(pk->radius_min) && pk->radius_min > 0 && std::isfinite(pk->radius_max) &&
              pk->radius_max >= pk->radius_min))
            sedem::fail(SEDEM_ERR_INVALID_ARGUMENT, "sedem_add_package: radii need 0 < radius_min <= radius_max (m)");
        if (pk->radius_mean != 0.0 &&
            !(pk->radius_mean > pk->radius_min && pk->radius_mean < 0.5 * (pk->radius_min + pk->radius_max)))
            sedem::fail(SEDEM_ERR_INVALID_ARGUMENT, "sedem_add_package: radius_mean must be 0 (uniform) or lie in (radius_min, "
                        "(radius_min + radius_max)/2), got ", pk->radius_mean);
        if (pk->placement != SEDEM_PLACEMENT_SHORELINE && pk->placement != SEDEM_PLACEMENT_WAVE_BASE)
            sedem::fail(SEDEM_ERR_INVALID_ARGUMENT, "sedem_add_package: unknown placement ", pk->placement);
        sedem::deposition::PackageRequest req;
        req.area = pk->area;
        req.radius = pk->radius_mean == 0.0
                         ? sedem::deposition::RadiusSampler::uniform(pk->radius_min, pk->radius_max)
                         : sedem::deposition::RadiusSampler::truncated_exponential(pk->radius_min, pk->radius_max, pk->radius_mean);
        req.sea_level = pk->sea_level;
        req.direction = pk->direction;
        req.wave_base_rule = pk->placement == SEDEM_PLACEMENT_WAVE_BASE;
        req.wave_base = pk->wave_base;
        const auto &o = sim->sim.options();
        req.x0 = std::max(pk->x_range[0], o.domain_min[0]);
        req.x1 = std::min(pk->x_range[1], o.domain_max[0]);
        std::mt19937_64 rng(pk->seed);
        const auto out = sedem::deposition::add_package(sim->sim, req, pk->material, rng);
        if (placed) *placed = out.ids.size();
        if (area_placed) *area_placed = out.result.area_placed;
        if (complete) *complete = out.result.complete ? 1 : 0;
    });
}

// --- scenes ---------------------------------------------------------------------------------------
namespace {
sedem_status create_from_spec(sedem_sim **sim, const std::function<sedem::scene::SceneSpec()> &parse) {
    *sim = nullptr;
    return guard(nullptr, [&] { *sim = new sedem_sim(std::make_unique<sedem::delta::DeltaRun>(parse())); });
}
sedem::delta::DeltaRun &scene_of(const sedem_sim *sim, const char *fn) {
    if (!sim->delta) sedem::fail(SEDEM_ERR_WRONG_ORDER, fn, ": this simulator was not made from a scene (sedem_create_from_scene_file)");
    return *sim->delta;
}
}  // namespace

SEDEM_API sedem_status sedem_create_from_scene_file(const char *path, sedem_sim **sim) {
    if (!sim || !path) {
        g_last_error = "sedem_create_from_scene_file: path and sim must not be NULL";
        if (sim) *sim = nullptr;
        return SEDEM_ERR_NULL_ARGUMENT;
    }
    return create_from_spec(sim, [&] { return sedem::scene::parse_scene_file(path); });
}

SEDEM_API sedem_status sedem_create_from_scene_text(const char *yaml, const char *name, sedem_sim **sim) {
    if (!sim || !yaml) {
        g_last_error = "sedem_create_from_scene_text: yaml and sim must not be NULL";
        if (sim) *sim = nullptr;
        return SEDEM_ERR_NULL_ARGUMENT;
    }
    return create_from_spec(sim, [&] { return sedem::scene::parse_scene_text(yaml, name ? name : "scene"); });
}

SEDEM_API sedem_status sedem_scene_run_until(sedem_sim *sim, double t_ka) {
    SEDEM_HANDLE("sedem_scene_run_until");
    return guard(sim, [&] {
        auto &d = scene_of(sim, "sedem_scene_run_until");
        if (!std::isfinite(t_ka) || t_ka < d.time_ka())
            sedem::fail(SEDEM_ERR_INVALID_ARGUMENT, "sedem_scene_run_until: t_ka must be finite and >= the current time ",
                        d.time_ka(), " ka, got ", t_ka);
        d.run_until(t_ka);
    });
}

SEDEM_API sedem_status sedem_scene_get_time(const sedem_sim *sim, double *t_ka) {
    SEDEM_HANDLE("sedem_scene_get_time");
    return guard(sim, [&] {
        require("sedem_scene_get_time", t_ka);
        *t_ka = scene_of(sim, "sedem_scene_get_time").time_ka();
    });
}

SEDEM_API sedem_status sedem_scene_get_duration(const sedem_sim *sim, double *duration_ka) {
    SEDEM_HANDLE("sedem_scene_get_duration");
    return guard(sim, [&] {
        require("sedem_scene_get_duration", duration_ka);
        *duration_ka = scene_of(sim, "sedem_scene_get_duration").spec().time.duration_ka;
    });
}

SEDEM_API sedem_status sedem_scene_get_package_interval(const sedem_sim *sim, double *interval_ka) {
    SEDEM_HANDLE("sedem_scene_get_package_interval");
    return guard(sim, [&] {
        require("sedem_scene_get_package_interval", interval_ka);
        *interval_ka = scene_of(sim, "sedem_scene_get_package_interval").spec().supply.package_interval_ka;
    });
}

SEDEM_API sedem_status sedem_scene_get_profile_spacing(const sedem_sim *sim, double *spacing_m) {
    SEDEM_HANDLE("sedem_scene_get_profile_spacing");
    return guard(sim, [&] {
        require("sedem_scene_get_profile_spacing", spacing_m);
        *spacing_m = scene_of(sim, "sedem_scene_get_profile_spacing").profile_spacing_m();
    });
}

SEDEM_API sedem_status sedem_scene_get_sea_level(const sedem_sim *sim, double *sea_level_m) {
    SEDEM_HANDLE("sedem_scene_get_sea_level");
    return guard(sim, [&] {
        require("sedem_scene_get_sea_level", sea_level_m);
        *sea_level_m = scene_of(sim, "sedem_scene_get_sea_level").sea_level_m();
    });
}

SEDEM_API sedem_status sedem_scene_set_sea_level(sedem_sim *sim, double sea_level_m) {
    SEDEM_HANDLE("sedem_scene_set_sea_level");
    return guard(sim, [&] {
        auto &d = scene_of(sim, "sedem_scene_set_sea_level");
        in_context("sedem_scene_set_sea_level", [&] { d.set_sea_level(sea_level_m); });
    });
}

SEDEM_API sedem_status sedem_scene_set_supply_rate(sedem_sim *sim, double area_m2_per_ka) {
    SEDEM_HANDLE("sedem_scene_set_supply_rate");
    return guard(sim, [&] {
        auto &d = scene_of(sim, "sedem_scene_set_supply_rate");
        in_context("sedem_scene_set_supply_rate", [&] { d.set_supply_rate(area_m2_per_ka); });
    });
}

SEDEM_API sedem_status sedem_scene_set_slip_rate(sedem_sim *sim, double rate) {
    SEDEM_HANDLE("sedem_scene_set_slip_rate");
    return guard(sim, [&] {
        auto &d = scene_of(sim, "sedem_scene_set_slip_rate");
        in_context("sedem_scene_set_slip_rate", [&] { d.set_slip_rate(rate); });
    });
}

SEDEM_API sedem_status sedem_scene_get_slip_rate(const sedem_sim *sim, double *rate) {
    SEDEM_HANDLE("sedem_scene_get_slip_rate");
    return guard(sim, [&] {
        require("sedem_scene_get_slip_rate", rate);
        const auto &d = scene_of(sim, "sedem_scene_get_slip_rate");
        if (!d.has_fault()) sedem::fail(SEDEM_ERR_WRONG_ORDER, "sedem_scene_get_slip_rate: the scene has no fault");
        *rate = d.slip_rate_at(d.time_ka());
    });
}

SEDEM_API sedem_status sedem_scene_set_tilt_rate(sedem_sim *sim, double rate) {
    SEDEM_HANDLE("sedem_scene_set_tilt_rate");
    return guard(sim, [&] {
        auto &d = scene_of(sim, "sedem_scene_set_tilt_rate");
        in_context("sedem_scene_set_tilt_rate", [&] { d.set_tilt_rate(rate); });
    });
}

SEDEM_API sedem_status sedem_scene_get_tilt_rate(const sedem_sim *sim, double *rate) {
    SEDEM_HANDLE("sedem_scene_get_tilt_rate");
    return guard(sim, [&] {
        require("sedem_scene_get_tilt_rate", rate);
        const auto &d = scene_of(sim, "sedem_scene_get_tilt_rate");
        if (!d.has_tilt()) sedem::fail(SEDEM_ERR_WRONG_ORDER, "sedem_scene_get_tilt_rate: the scene has no tilt");
        *rate = d.tilt_rate();
    });
}

SEDEM_API void sedem_area_balance_init(sedem_area_balance *b) {
    if (!b) return;
    *b = sedem_area_balance{};
    b->struct_size = sizeof *b;
}

SEDEM_API sedem_status sedem_scene_get_area_balance(const sedem_sim *sim, sedem_area_balance *b) {
    SEDEM_HANDLE("sedem_scene_get_area_balance");
    return guard(sim, [&] {
        require("sedem_scene_get_area_balance", b);
        require_struct("sedem_scene_get_area_balance", b->struct_size, sizeof(sedem_area_balance));
        const auto &d = scene_of(sim, "sedem_scene_get_area_balance");
        sedem_area_balance out = *b;
        out.packages = d.packages().size();
        out.supplied_m2 = d.area_supplied_m2();
        out.placed_m2 = d.area_placed_m2();
        out.unplaced_m2 = d.area_unplaced_m2();
        out.carried_m2 = d.area_carried_m2();
        out.last_supplied_m2 = out.last_placed_m2 = out.last_unplaced_m2 = 0.0;
        if (!d.packages().empty()) {
            const auto &p = d.packages().back();
            out.last_supplied_m2 = p.area_supplied_m2;
            out.last_placed_m2 = p.area_placed_m2;
            out.last_unplaced_m2 = p.area_unplaced_m2;
        }
        *b = out;
    });
}

SEDEM_API sedem_status sedem_scene_get_supply_rate(const sedem_sim *sim, double *area_m2_per_ka) {
    SEDEM_HANDLE("sedem_scene_get_supply_rate");
    return guard(sim, [&] {
        require("sedem_scene_get_supply_rate", area_m2_per_ka);
        *area_m2_per_ka = scene_of(sim, "sedem_scene_get_supply_rate").supply_rate();
    });
}

namespace {
// One per-disc record of a scene run into out (the body of sedem_scene_get_disc_records, and of
// sedem_scene_get_deposition_times, its first record).
void disc_records(const sedem_sim *sim, const char *fn, int r, double *out, size_t length, size_t *needed) {
    const auto &d = scene_of(sim, fn);
    if (r < 0 || r >= SEDEM_RECORD_COUNT)
        sedem::fail(SEDEM_ERR_INVALID_ARGUMENT, fn, ": unknown record ", r, " (0 to ", SEDEM_RECORD_COUNT - 1, ")");
    const bool cumulative = r >= SEDEM_RECORD_CUMULATIVE_MAX_SHEAR;
    if (cumulative && !d.cumulative_strain())
        sedem::fail(SEDEM_ERR_EFFECT_OFF, fn, ": cumulative strain needs the scene's cumulative_strain effect");
    const auto &order = sim->sim.id_order();
    require_buffer(fn, out, length, order.size(), needed);
    const auto &rec = d.records();
    for (std::size_t k = 0; k < order.size(); ++k) {
        const std::uint64_t id = sim->sim.particles().id[order[k]];
        if (cumulative) {
            const auto *a = d.strain_accumulator()->find(id);
            if (!a) { out[k] = NAN; continue; }
            const sedem::analysis::Strain2 g = sedem::analysis::decompose(a->f.data());
            out[k] = r == SEDEM_RECORD_CUMULATIVE_MAX_SHEAR ? g.max_shear
                     : r == SEDEM_RECORD_CUMULATIVE_DILATION ? g.dilation : g.rotation;
            continue;
        }
        if (id >= rec.size()) { out[k] = r == SEDEM_RECORD_PACKAGE || r == SEDEM_RECORD_PACKET ? -1.0 : NAN; continue; }
        const auto &e = rec[id];
        switch (r) {
            case SEDEM_RECORD_DEPOSITION_TIME: out[k] = e.deposition_time_ka; break;
            case SEDEM_RECORD_PACKAGE: out[k] = e.package; break;
            case SEDEM_RECORD_PACKET: out[k] = e.packet; break;
            case SEDEM_RECORD_DEPOSITION_DEPTH: out[k] = e.depth_m; break;
            default: out[k] = e.shoreline_distance_m; break;
        }
    }
}
}  // namespace

SEDEM_API sedem_status sedem_scene_get_disc_records(const sedem_sim *sim, sedem_disc_record record, double *out,
                                                    size_t length, size_t *needed) {
    SEDEM_HANDLE("sedem_scene_get_disc_records");
    return guard(sim, [&] { disc_records(sim, "sedem_scene_get_disc_records", static_cast<int>(record), out, length, needed); });
}

SEDEM_API sedem_status sedem_scene_get_deposition_times(const sedem_sim *sim, double *out, size_t length, size_t *needed) {
    SEDEM_HANDLE("sedem_scene_get_deposition_times");
    return guard(sim, [&] {
        disc_records(sim, "sedem_scene_get_deposition_times", SEDEM_RECORD_DEPOSITION_TIME, out, length, needed);
    });
}


}  // extern "C"

// --- analysis -------------------------------------------------------------------------------------
namespace {
void require_named(const char *fn, const char *name, const void *p) {
    if (!p) sedem::fail(SEDEM_ERR_NULL_ARGUMENT, fn, ": ", name, " is NULL");
}


sedem::analysis::StrainOptions strain_options(const char *fn, const sedem_strain_options *o) {
    require_named(fn, "options", o);
    require_struct(fn, o->struct_size, sizeof(sedem_strain_options));
    sedem::analysis::StrainOptions s;
    s.neighbour_radius_m = o->neighbour_radius_m;
    s.min_neighbours = o->min_neighbours;
    return s;
}

void require_states(const char *fn, size_t n_ref, const uint64_t *ref_ids, const double *ref_xy, size_t n_cur,
                    const uint64_t *cur_ids, const double *cur_xy) {
    if (n_ref > 0) {
        require_named(fn, "ref_ids", ref_ids);
        require_named(fn, "ref_xy", ref_xy);
    }
    if (n_cur > 0) {
        require_named(fn, "cur_ids", cur_ids);
        require_named(fn, "cur_xy", cur_xy);
    }
}

// The C enums and the analysis layer's constants are the same numbers.
namespace an = sedem::analysis;
constexpr bool same(int c, int cpp) { return c == cpp; }
static_assert(same(SEDEM_STRAIN_MAX_SHEAR, an::max_shear) && same(SEDEM_STRAIN_DILATION, an::dilation) &&
              same(SEDEM_STRAIN_ROTATION, an::rotation) && same(SEDEM_STRAIN_EXTENSION, an::extension) &&
              same(SEDEM_STRAIN_SHORTENING, an::shortening) && same(SEDEM_STRAIN_NEIGHBOURS, an::neighbours) &&
              same(SEDEM_STRAIN_COMPONENT_COUNT, an::strain_component_count));
static_assert(same(SEDEM_FRONT_SHORELINE, an::front_flag::shoreline) && same(SEDEM_FRONT_BRINK, an::front_flag::brink) &&
              same(SEDEM_FRONT_TOE, an::front_flag::toe) && same(SEDEM_FRONT_TOE_AT_END, an::front_flag::toe_at_end) &&
              same(SEDEM_FRONT_FORESET, an::front_flag::foreset));
static_assert(same(SEDEM_TRAJECTORY_STATIONARY, an::stationary) && same(SEDEM_TRAJECTORY_PROGRADATION, an::progradation) &&
              same(SEDEM_TRAJECTORY_AGGRADATION, an::aggradation) &&
              same(SEDEM_TRAJECTORY_RETROGRADATION, an::retrogradation) && same(SEDEM_TRAJECTORY_FALL, an::fall));
}  // namespace

extern "C" {

SEDEM_API void sedem_strain_options_init(sedem_strain_options *o) {
    if (!o) return;
    const sedem::analysis::StrainOptions d;
    std::memset(o, 0, sizeof *o);
    o->struct_size = sizeof *o;
    o->neighbour_radius_m = d.neighbour_radius_m;
    o->min_neighbours = d.min_neighbours;
}

SEDEM_API sedem_status sedem_strain_between(size_t n_ref, const uint64_t *ref_ids, const double *ref_xy, size_t n_cur,
                                            const uint64_t *cur_ids, const double *cur_xy,
                                            const sedem_strain_options *options, double *out, size_t length,
                                            size_t *needed) {
    return guard(nullptr, [&] {
        const char *fn = "sedem_strain_between";
        require_states(fn, n_ref, ref_ids, ref_xy, n_cur, cur_ids, cur_xy);
        const auto opt = strain_options(fn, options);
        if (n_cur > SIZE_MAX / SEDEM_STRAIN_COMPONENT_COUNT)
            sedem::fail(SEDEM_ERR_INVALID_ARGUMENT, fn, ": n_cur ", n_cur, " is too large (its ",
                        SEDEM_STRAIN_COMPONENT_COUNT, " values per disc overflow size_t)");
        require_buffer(fn, out, length, n_cur * SEDEM_STRAIN_COMPONENT_COUNT, needed);
        in_context(fn, [&] {
            const auto v = sedem::analysis::incremental_strain({n_ref, ref_ids, ref_xy}, {n_cur, cur_ids, cur_xy}, opt);
            std::copy(v.begin(), v.end(), out);
        });
    });
}

SEDEM_API void sedem_grid_init(sedem_grid *g) {
    if (!g) return;
    const sedem::analysis::Grid d;
    std::memset(g, 0, sizeof *g);
    g->struct_size = sizeof *g;
    g->x0 = d.x0;
    g->z0 = d.z0;
    g->dx = d.dx;
    g->dz = d.dz;
    g->nx = d.nx;
    g->nz = d.nz;
}

SEDEM_API sedem_status sedem_strain_grid(size_t n_ref, const uint64_t *ref_ids, const double *ref_xy, size_t n_cur,
                                         const uint64_t *cur_ids, const double *cur_xy,
                                         const sedem_strain_options *options, sedem_strain_component component,
                                         const sedem_grid *grid, double *out, size_t length, size_t *needed) {
    return guard(nullptr, [&] {
        const char *fn = "sedem_strain_grid";
        require_states(fn, n_ref, ref_ids, ref_xy, n_cur, cur_ids, cur_xy);
        const auto opt = strain_options(fn, options);
        require_named(fn, "grid", grid);
        require_struct(fn, grid->struct_size, sizeof(sedem_grid));
        // The component travels as an int (any int is a value of the enum type, see sedem_status).
        const int comp = static_cast<int>(component);
        if (comp < 0 || comp >= SEDEM_STRAIN_COMPONENT_COUNT)
            sedem::fail(SEDEM_ERR_INVALID_ARGUMENT, fn, ": component: unknown strain component ", comp, " (valid: 0 to ",
                        SEDEM_STRAIN_COMPONENT_COUNT - 1, ")");
        sedem::analysis::Grid g;
        g.x0 = grid->x0;
        g.z0 = grid->z0;
        g.dx = grid->dx;
        g.dz = grid->dz;
        g.nx = grid->nx;
        g.nz = grid->nz;
        in_context(fn, [&] { sedem::analysis::check_grid(g); });
        require_buffer(fn, out, length, sedem::analysis::grid_cells(g), needed);
        in_context(fn, [&] {
            const auto v = sedem::analysis::strain_grid({n_ref, ref_ids, ref_xy}, {n_cur, cur_ids, cur_xy}, opt, comp, g);
            std::copy(v.begin(), v.end(), out);
        });
    });
}

SEDEM_API sedem_status sedem_surface_profile(const sedem_sim *sim, size_t n, const double *x, double *z) {
    SEDEM_HANDLE("sedem_surface_profile");
    return guard(sim, [&] {
        const char *fn = "sedem_surface_profile";
        if (n > 0) {
            require_named(fn, "x", x);
            require_named(fn, "z", z);
        }
        in_context(fn, [&] { sedem::delta::surface_of(sim->sim, n, x, z); });
    });
}

SEDEM_API sedem_status sedem_surface_profile_of(size_t n_discs, const double *disc_xz, const double *radii,
                                                size_t n_segments, const double *segments, size_t n, const double *x,
                                                double *z) {
    return guard(nullptr, [&] {
        const char *fn = "sedem_surface_profile_of";
        if (n_discs > 0) {
            require_named(fn, "disc_xz", disc_xz);
            require_named(fn, "radii", radii);
        }
        if (n_segments > 0) require_named(fn, "segments", segments);
        if (n > 0) {
            require_named(fn, "x", x);
            require_named(fn, "z", z);
        }
        sedem::analysis::SurfaceInput in;
        in.n_discs = n_discs;
        in.disc_xz = disc_xz;
        in.radii = radii;
        in.n_segments = n_segments;
        in.segments = segments;
        in_context(fn, [&] { sedem::analysis::surface_profile(in, n, x, z); });
    });
}

SEDEM_API void sedem_front_options_init(sedem_front_options *o) {
    if (!o) return;
    const sedem::analysis::FrontOptions d;
    std::memset(o, 0, sizeof *o);
    o->struct_size = sizeof *o;
    o->sea_level_m = d.sea_level_m;
    o->direction = d.direction;
    o->window_m = d.window_m;
    o->brink_slope_deg = d.brink_slope_deg;
    o->toe_slope_deg = d.toe_slope_deg;
    o->foreset_low_fraction = d.foreset_low_fraction;
    o->foreset_high_fraction = d.foreset_high_fraction;
    o->min_front_height_m = d.min_front_height_m;
    o->gap_fill_m = d.gap_fill_m;
}

SEDEM_API void sedem_front_init(sedem_front *f) {
    if (!f) return;
    std::memset(f, 0, sizeof *f);
    f->struct_size = sizeof *f;
}

SEDEM_API sedem_status sedem_measure_front(size_t n, const double *x, const double *z,
                                           const sedem_front_options *options, sedem_front *front) {
    return guard(nullptr, [&] {
        const char *fn = "sedem_measure_front";
        require_named(fn, "front", front);
        require_struct(fn, front->struct_size, sizeof(sedem_front));
        if (n > 0) {
            require_named(fn, "x", x);
            require_named(fn, "z", z);
        }
        sedem::analysis::FrontOptions o;
        if (options) {
            require_struct(fn, options->struct_size, sizeof(sedem_front_options));
            o.sea_level_m = options->sea_level_m;
            o.direction = options->direction;
            o.window_m = options->window_m;
            o.brink_slope_deg = options->brink_slope_deg;
            o.toe_slope_deg = options->toe_slope_deg;
            o.foreset_low_fraction = options->foreset_low_fraction;
            o.foreset_high_fraction = options->foreset_high_fraction;
            o.min_front_height_m = options->min_front_height_m;
            o.gap_fill_m = options->gap_fill_m;
        }
        sedem::analysis::Front r;
        in_context(fn, [&] { r = sedem::analysis::measure_front(n, x, z, o); });
        front->flags = r.flags;
        front->shoreline_x_m = r.shoreline_x_m;
        front->brink_x_m = r.brink_x_m;
        front->brink_z_m = r.brink_z_m;
        front->toe_x_m = r.toe_x_m;
        front->toe_z_m = r.toe_z_m;
        front->foreset_dip_deg = r.foreset_dip_deg;
        front->foreset_fit_rms_m = r.foreset_fit_rms_m;
        front->front_height_m = r.front_height_m;
        front->foreset_samples = r.foreset_samples;
        front->window_used_m = r.window_used_m;
    });
}

SEDEM_API void sedem_failure_options_init(sedem_failure_options *o) {
    if (!o) return;
    const sedem::analysis::FailureOptions d;
    std::memset(o, 0, sizeof *o);
    o->struct_size = sizeof *o;
    o->direction = d.direction;
    o->band_strain = d.band_strain;
    o->link_factor = d.link_factor;
    o->min_band_extent_m = d.min_band_extent_m;
    o->landward_margin_fraction = d.landward_margin_fraction;
}

SEDEM_API void sedem_failure_init(sedem_failure *f) {
    if (!f) return;
    std::memset(f, 0, sizeof *f);
    f->struct_size = sizeof *f;
}

SEDEM_API sedem_status sedem_measure_failure_depth(size_t n_discs, const double *disc_xz, const double *radii,
                                                   const double *shear_strain, size_t n_profile,
                                                   const double *profile_x, const double *profile_z,
                                                   const sedem_front *front, const sedem_failure_options *options,
                                                   sedem_failure *failure) {
    return guard(nullptr, [&] {
        const char *fn = "sedem_measure_failure_depth";
        require_named(fn, "failure", failure);
        require_struct(fn, failure->struct_size, sizeof(sedem_failure));
        require_named(fn, "front", front);
        require_struct(fn, front->struct_size, sizeof(sedem_front));
        if (n_discs > 0) {
            require_named(fn, "disc_xz", disc_xz);
            require_named(fn, "radii", radii);
            require_named(fn, "shear_strain", shear_strain);
        }
        if (n_profile > 0) {
            require_named(fn, "profile_x", profile_x);
            require_named(fn, "profile_z", profile_z);
        }
        sedem::analysis::FailureOptions o;
        if (options) {
            require_struct(fn, options->struct_size, sizeof(sedem_failure_options));
            o.direction = options->direction;
            o.band_strain = options->band_strain;
            o.link_factor = options->link_factor;
            o.min_band_extent_m = options->min_band_extent_m;
            o.landward_margin_fraction = options->landward_margin_fraction;
        }
        sedem::analysis::FailureInput in;
        in.n_discs = n_discs;
        in.disc_xz = disc_xz;
        in.radii = radii;
        in.shear_strain = shear_strain;
        in.n_profile = n_profile;
        in.profile_x = profile_x;
        in.profile_z = profile_z;
        const bool has_front = (front->flags & SEDEM_FRONT_BRINK) && (front->flags & SEDEM_FRONT_TOE);
        in.brink_x_m = has_front ? front->brink_x_m : NAN;
        in.toe_x_m = has_front ? front->toe_x_m : NAN;
        in.front_height_m = has_front ? front->front_height_m : NAN;
        sedem::analysis::Failure r;
        in_context(fn, [&] { r = sedem::analysis::measure_failure_depth(in, o); });
        failure->flags = r.flags;
        failure->depth_m = r.depth_m;
        failure->depth_fraction = r.depth_fraction;
        failure->deepest_x_m = r.deepest_x_m;
        failure->deepest_z_m = r.deepest_z_m;
        failure->band_discs = r.band_discs;
        failure->band_x_min_m = r.band_x_min_m;
        failure->band_x_max_m = r.band_x_max_m;
        failure->bands = r.bands;
        failure->localised_discs = r.localised_discs;
        failure->min_band_extent_used_m = r.min_band_extent_used_m;
    });
}

SEDEM_API sedem_status sedem_classify_trajectory(size_t n, const double *brink_xz, int32_t direction, double tol_m,
                                                 int32_t *classes_out, size_t length, size_t *needed) {
    return guard(nullptr, [&] {
        const char *fn = "sedem_classify_trajectory";
        if (n > 0) require_named(fn, "brink_xz", brink_xz);
        std::vector<std::int32_t> c;
        in_context(fn, [&] { c = sedem::analysis::classify_trajectory(n, brink_xz, direction, tol_m); });
        require_buffer(fn, classes_out, length, c.size(), needed);
        std::copy(c.begin(), c.end(), classes_out);
    });
}

}  // extern "C"

// --- calibration ----------------------------------------------------------------------------------
namespace {
sedem::deposition::RadiusSampler radii_of(const char *fn, double rmin, double rmax, double rmean) {
    if (!(std::isfinite(rmin) && rmin > 0 && std::isfinite(rmax) && rmax >= rmin))
        sedem::fail(SEDEM_ERR_INVALID_ARGUMENT, fn, ": radii need 0 < radius_min <= radius_max (m), got ", rmin, ", ", rmax);
    if (rmean != 0.0 && !(rmean > rmin && rmean < 0.5 * (rmin + rmax)))
        sedem::fail(SEDEM_ERR_INVALID_ARGUMENT, fn, ": radius_mean must be 0 (uniform) or lie in (radius_min, "
                    "(radius_min + radius_max)/2), got ", rmean);
    return rmean == 0.0 ? sedem::deposition::RadiusSampler::uniform(rmin, rmax)
                        : sedem::deposition::RadiusSampler::truncated_exponential(rmin, rmax, rmean);
}

void check_common(const char *fn, int32_t rotation, double damping, double safety, int32_t threads) {
    if (rotation != 0 && rotation != 1) sedem::fail(SEDEM_ERR_INVALID_ARGUMENT, fn, ": rotation must be 0 or 1, got ", rotation);
    if (!(std::isfinite(damping) && damping >= 0))
        sedem::fail(SEDEM_ERR_INVALID_ARGUMENT, fn, ": viscous_damping (kg/s per metre) must be finite and >= 0, got ", damping);
    if (!(safety > 0 && safety <= 1.41))
        sedem::fail(SEDEM_ERR_INVALID_ARGUMENT, fn, ": time_step_safety must lie in (0, 1.41], got ", safety);
    if (threads < 0) sedem::fail(SEDEM_ERR_INVALID_ARGUMENT, fn, ": threads must be >= 0 (0 = OpenMP's default), got ", threads);
}
}  // namespace

// The calibration calls' default radii: the half-resolution experiments' (truncated
// exponential 12.5-31.25 m, mean 15.42 m), at their time-step factor.
constexpr double kCalRadiusMin = 12.5, kCalRadiusMax = 31.25, kCalRadiusMean = 15.42, kCalTimeStepSafety = 0.3;

extern "C" {

SEDEM_API void sedem_repose_options_init(sedem_repose_options *o) {
    if (!o) return;
    std::memset(o, 0, sizeof *o);
    o->struct_size = sizeof *o;
    const sedem::delta::ReposeOptions d;  // the other defaults are ReposeOptions' own
    o->radius_min = kCalRadiusMin;
    o->radius_max = kCalRadiusMax;
    o->radius_mean = kCalRadiusMean;
    o->rotation = d.rotation ? 1 : 0;
    o->viscous_damping = d.viscous_damping;
    o->gravity = d.gravity;
    o->time_step_safety = kCalTimeStepSafety;
    o->discs = d.discs;
    o->discs_per_pour = d.discs_per_pour;
    o->seed = d.seed;
    o->threads = d.threads;
}

SEDEM_API void sedem_repose_result_init(sedem_repose_result *r) {
    if (!r) return;
    std::memset(r, 0, sizeof *r);
    r->struct_size = sizeof *r;
}

SEDEM_API sedem_status sedem_calibrate_repose(const sedem_material *material, const sedem_repose_options *options,
                                              sedem_repose_result *result) {
    return guard(nullptr, [&] {
        const char *fn = "sedem_calibrate_repose";
        require_named(fn, "options", options);
        require_struct(fn, options->struct_size, sizeof(sedem_repose_options));
        require_named(fn, "result", result);
        require_struct(fn, result->struct_size, sizeof(sedem_repose_result));
        sedem::delta::ReposeOptions o;
        o.material = material_of(fn, material);
        o.radius = radii_of(fn, options->radius_min, options->radius_max, options->radius_mean);
        check_common(fn, options->rotation, options->viscous_damping, options->time_step_safety, options->threads);
        o.rotation = options->rotation == 1;
        o.viscous_damping = options->viscous_damping;
        o.gravity = options->gravity;
        o.time_step_safety = options->time_step_safety;
        o.discs = options->discs;
        o.discs_per_pour = options->discs_per_pour;
        o.seed = options->seed;
        o.threads = options->threads;
        sedem::delta::ReposeResult r;
        in_context(fn, [&] { r = sedem::delta::measure_repose(o); });
        result->angle_deg = r.angle_deg;
        result->bulk_angle_deg = r.bulk_angle_deg;
        result->fit_residual_m = r.fit_residual_m;
        result->runout_m = r.runout_m;
        result->height_m = r.height_m;
        result->settled = r.settled ? 1 : 0;
        result->lost = r.lost;
        result->max_overlap_ratio = r.max_overlap_ratio;
        result->model_time_s = r.model_time_s;
        result->steps = r.steps;
    });
}

SEDEM_API void sedem_biaxial_options_init(sedem_biaxial_options *o) {
    if (!o) return;
    std::memset(o, 0, sizeof *o);
    o->struct_size = sizeof *o;
    const sedem::delta::BiaxialOptions d;
    o->radius_min = kCalRadiusMin;
    o->radius_max = kCalRadiusMax;
    o->radius_mean = kCalRadiusMean;
    o->rotation = d.rotation ? 1 : 0;
    o->viscous_damping = d.viscous_damping;
    o->time_step_safety = kCalTimeStepSafety;
    o->discs = d.discs;
    o->seed = d.seed;
    o->threads = d.threads;
    o->compaction_friction = d.compaction_friction;
    o->max_axial_strain = d.max_axial_strain;
    o->critical_from = d.critical_from;
}

SEDEM_API void sedem_biaxial_result_init(sedem_biaxial_result *r) {
    if (!r) return;
    std::memset(r, 0, sizeof *r);
    r->struct_size = sizeof *r;
}

SEDEM_API sedem_status sedem_calibrate_biaxial(const sedem_material *material, const sedem_biaxial_options *options,
                                               size_t n_pressures, const double *confining_pa,
                                               sedem_biaxial_test *tests, size_t length, size_t *needed,
                                               sedem_biaxial_result *result) {
    return guard(nullptr, [&] {
        const char *fn = "sedem_calibrate_biaxial";
        require_named(fn, "options", options);
        require_struct(fn, options->struct_size, sizeof(sedem_biaxial_options));
        require_named(fn, "result", result);
        require_struct(fn, result->struct_size, sizeof(sedem_biaxial_result));
        if (n_pressures == 0) sedem::fail(SEDEM_ERR_INVALID_ARGUMENT, fn, ": n_pressures must be >= 1");
        require_named(fn, "confining_pa", confining_pa);
        if (tests) require_buffer(fn, tests, length, n_pressures, needed);
        else if (needed) *needed = n_pressures;
        sedem::delta::BiaxialOptions o;
        o.material = material_of(fn, material);
        o.radius = radii_of(fn, options->radius_min, options->radius_max, options->radius_mean);
        check_common(fn, options->rotation, options->viscous_damping, options->time_step_safety, options->threads);
        o.rotation = options->rotation == 1;
        o.viscous_damping = options->viscous_damping;
        o.time_step_safety = options->time_step_safety;
        o.discs = options->discs;
        o.seed = options->seed;
        o.threads = options->threads;
        o.compaction_friction = options->compaction_friction;
        o.max_axial_strain = options->max_axial_strain;
        o.critical_from = options->critical_from;
        o.confining_pa.assign(confining_pa, confining_pa + n_pressures);
        sedem::delta::BiaxialResult r;
        in_context(fn, [&] { r = sedem::delta::measure_biaxial(o); });
        bool all = true;
        for (std::size_t k = 0; k < r.tests.size(); ++k) {
            const auto &t = r.tests[k];
            all = all && t.compacted;
            if (!tests) continue;
            tests[k].confining_pa = t.confining_pa;
            tests[k].porosity = t.porosity;
            tests[k].peak_angle_deg = t.peak_angle_deg;
            tests[k].peak_axial_strain = t.peak_axial_strain;
            tests[k].critical_angle_deg = t.critical_angle_deg;
            tests[k].compacted = t.compacted ? 1 : 0;
        }
        result->peak_friction_angle_deg = r.peak.friction_angle_deg;
        result->peak_friction_angle_se_deg = r.peak.friction_angle_se_deg;
        result->peak_cohesion_pa = r.peak.cohesion_pa;
        result->peak_cohesion_se_pa = r.peak.cohesion_se_pa;
        result->bulk_friction = r.peak.mu;
        result->critical_friction_angle_deg = r.critical.friction_angle_deg;
        result->critical_friction_angle_se_deg = r.critical.friction_angle_se_deg;
        result->critical_cohesion_pa = r.critical.cohesion_pa;
        result->critical_cohesion_se_pa = r.critical.cohesion_se_pa;
        result->compacted = all ? 1 : 0;
    });
}

SEDEM_API sedem_status sedem_save(const sedem_sim *sim, const char *path) {
    SEDEM_HANDLE("sedem_save");
    return guard(sim, [&] {
        require("sedem_save", path);
        if (sim->delta) sedem::delta::save_checkpoint(*sim->delta, path);
        else sedem::io::save_simulation(sim->sim, path);
    });
}

SEDEM_API sedem_status sedem_load(const char *path, sedem_sim **sim) {
    if (!sim || !path) {
        g_last_error = "sedem_load: path and sim must not be NULL";
        if (sim) *sim = nullptr;
        return SEDEM_ERR_NULL_ARGUMENT;
    }
    *sim = nullptr;
    return guard(nullptr, [&] {
        const sedem::io::CheckpointHeader h = sedem::io::read_checkpoint_header(path);
        if (h.kind == "scene") *sim = new sedem_sim(sedem::delta::load_checkpoint(path));
        else if (h.kind == "simulation") *sim = new sedem_sim(sedem::io::load_simulation(path));
        else sedem::fail(SEDEM_ERR_INVALID_ARGUMENT, "checkpoint '", path, "': unknown kind '", h.kind, "'");
    });
}

// ---- run files ---------------------------------------------------------------------------------

SEDEM_API sedem_status sedem_run_file_create(const sedem_sim *sim, const char *path, uint32_t flags,
                                             sedem_run_file **file) {
    SEDEM_HANDLE("sedem_run_file_create");
    return guard(sim, [&] {
        require("sedem_run_file_create", path, file);
        *file = nullptr;
        if (flags & ~static_cast<uint32_t>(SEDEM_RUN_FILE_VTK_SERIES))
            sedem::fail(SEDEM_ERR_INVALID_ARGUMENT, "sedem_run_file_create: unknown flags 0x", std::hex,
                        flags & ~static_cast<uint32_t>(SEDEM_RUN_FILE_VTK_SERIES));
        char stamp[32];
        const std::time_t now = std::time(nullptr);
        std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
        sedem::io::RunMetadata meta;
        if (sim->delta) meta = sim->delta->metadata(sedem::version_string(), stamp);
        else {
            meta.library_version = sedem::version_string();
            meta.start_time_utc = stamp;
        }
        auto f = std::make_unique<sedem_run_file>();
        f->writer = std::make_unique<sedem::io::RunWriter>(path, meta, (flags & SEDEM_RUN_FILE_VTK_SERIES) != 0);
        *file = f.release();
    });
}

SEDEM_API sedem_status sedem_run_file_write(sedem_run_file *file, const sedem_sim *sim, double time_ka, double sea_level_m) {
    if (!file) {
        g_last_error = "sedem_run_file_write: file is NULL";
        return SEDEM_ERR_NULL_ARGUMENT;
    }
    return run_file_guard(file, [&] {
        if (!sim) sedem::fail(SEDEM_ERR_NULL_ARGUMENT, "sedem_run_file_write: sim is NULL");
        sedem::io::SnapshotData s;
        if (sim->delta) {
            s = sim->delta->snapshot();
            if (!std::isnan(time_ka)) s.time_ka = time_ka;
            if (!std::isnan(sea_level_m)) s.sea_level_m = sea_level_m;
        } else {
            if (!std::isfinite(time_ka) || !std::isfinite(sea_level_m))
                sedem::fail(SEDEM_ERR_INVALID_ARGUMENT, "sedem_run_file_write: a plain simulator needs a finite time_ka and "
                            "sea_level_m, got ", time_ka, " ka and ", sea_level_m, " m");
            s = sedem::delta::snapshot_of(sim->sim, time_ka, sea_level_m);
        }
        file->writer->write(s);
    });
}

SEDEM_API sedem_status sedem_run_file_close(sedem_run_file *file) {
    if (!file) return SEDEM_OK;
    std::unique_ptr<sedem_run_file> own(file);
    const sedem_status st = run_file_guard(file, [&] {
        file->writer->set_status("closed");
        file->writer->close();
    });
    if (st != SEDEM_OK) g_last_error = file->last_error;
    return st;
}

SEDEM_API const char *sedem_run_file_last_error(const sedem_run_file *file) {
    return file ? file->last_error.c_str() : g_last_error.c_str();
}

SEDEM_API sedem_status sedem_run_file_get_snapshot_count(const sedem_run_file *file, size_t *count) {
    if (!file) {
        g_last_error = "sedem_run_file_get_snapshot_count: file is NULL";
        return SEDEM_ERR_NULL_ARGUMENT;
    }
    return run_file_guard(file, [&] {
        if (!count) sedem::fail(SEDEM_ERR_NULL_ARGUMENT, "sedem_run_file_get_snapshot_count: count is NULL");
        *count = file->writer->snapshot_count();
    });
}

SEDEM_API sedem_status sedem_set_cancel_callback(sedem_sim *sim, sedem_cancel_fn fn, void *user) {
    SEDEM_HANDLE("sedem_set_cancel_callback");
    return guard(sim, [&] {
        if (fn) sim->sim.set_cancel([fn, user] { return fn(user) != 0; });
        else sim->sim.set_cancel({});
    });
}

}  // extern "C"
