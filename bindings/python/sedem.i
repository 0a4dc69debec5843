/* sedem.i — SWIG interface of the low-level Python module sedem.capi.
 *
 * Every function of include/sedem/sedem.h, under its C name without the sedem_ / SEDEM_ prefix
 * (sedem_step -> capi.step, SEDEM_FIELD_POSITION -> capi.FIELD_POSITION, struct sedem_options ->
 * capi.options). The conventions of the header hold, with these Python mappings:
 *  - a status other than SEDEM_OK raises the matching sedem.errors.SedemError subclass carrying
 *    the status name and sedem_last_error's message (of the handle, or of NULL for calls without
 *    one); SEDEM_OK returns the outputs (None, one value or a tuple);
 *  - pointer outputs (int32_t *material_id, double *time, sedem_sim **sim, ...) are returned;
 *  - caller buffers (out, length, needed) take the length as an int and return (array, needed):
 *    a new numpy array the C call filled, i.e. one bulk copy;
 *  - input arrays are numpy array-likes converted once to contiguous float64 / int32 / uint64
 *    (numpy.i); calls whose C arguments do not pair a pointer with its length take each array on
 *    its own and check that their lengths agree (ValueError naming the argument);
 *  - option and result structs are proxy classes whose constructor applies the *_init defaults.
 * The pure-Python package (sedem.Simulation, sedem.Scene, sedem.analysis) is built on this. */

%define SEDEM_CAPI_DOC
"The sedem C API (include/sedem/sedem.h) as it is: one function per C function, named without the
sedem_ prefix, with numpy arrays for buffers. Prefer the Pythonic layer (sedem.Simulation,
sedem.Scene, sedem.analysis); see docs/python.md."
%enddef
%module(package="sedem", docstring=SEDEM_CAPI_DOC) capi

%feature("autodoc", "2");

%{
#define SWIG_FILE_WITH_INIT
#include <string.h>
#include "sedem/sedem.h"
%}

%include "stdint.i"
%include "typemaps.i"
%include "numpy.i"

%init %{
  import_array();
%}

%numpy_typemaps(double,   NPY_DOUBLE, size_t)
%numpy_typemaps(int32_t,  NPY_INT32,  size_t)
%numpy_typemaps(uint64_t, NPY_UINT64, size_t)

%{
/* A shim's status meaning "a Python exception is already set" (never returned by sedem). */
#define SEDEM_PY_ERROR_SET ((sedem_status)-1)

/* Raise sedem.errors.SedemError's subclass for status, with message; a plain RuntimeError if the
 * sedem package cannot be imported (the module used on its own). */
static void sedem_py_raise(sedem_status status, const char *message) {
    PyObject *text = PyUnicode_DecodeUTF8(message, (Py_ssize_t)strlen(message), "replace");
    PyObject *errors = text ? PyImport_ImportModule("sedem.errors") : NULL;
    PyObject *exc = NULL;
    if (errors) {
        exc = PyObject_CallMethod(errors, "error_from_status", "isO", (int)status,
                                  sedem_status_name(status), text);
        Py_DECREF(errors);
    }
    if (exc) {
        PyErr_SetObject((PyObject *)Py_TYPE(exc), exc);
        Py_DECREF(exc);
    } else {
        PyErr_Clear();
        PyErr_Format(PyExc_RuntimeError, "%s: %s", sedem_status_name(status), message);
    }
    Py_XDECREF(text);
}

/* A new C-contiguous numpy array of ndim dimensions (1 or 2), or NULL with the error set. */
static PyObject *sedem_py_new_array(int ndim, size_t d0, size_t d1, int typenum) {
    npy_intp dims[2] = {(npy_intp)d0, (npy_intp)d1};
    return PyArray_SimpleNew(ndim, dims, typenum);
}

/* ValueError "fn: what" and SEDEM_PY_ERROR_SET. */
static sedem_status sedem_py_value_error(const char *fn, const char *what, size_t a, size_t b) {
    PyErr_Format(PyExc_ValueError, "%s: %s (%zu vs %zu)", fn, what, a, b);
    return SEDEM_PY_ERROR_SET;
}
%}

/* ---- status codes ------------------------------------------------------------------------------
 * Calls without a handle: the message is in sedem_last_error(NULL). */
%typemap(out) sedem_status {
  if ($1 != SEDEM_OK) {
    if ($1 != SEDEM_PY_ERROR_SET) sedem_py_raise($1, sedem_last_error(NULL));
    SWIG_fail;
  }
  $result = SWIG_Py_Void();
}
/* Calls whose first argument is the handle: the message is in sedem_last_error(handle) (which is
 * sedem_last_error(NULL) for a NULL handle). Checked before the out typemap above sees OK. */
%define %sedem_handle_call(NAME)
%exception NAME {
  $action
  if (result != SEDEM_OK) {
    /* A call the interrupt test cancelled keeps the KeyboardInterrupt it set. */
    if (result != SEDEM_PY_ERROR_SET && !(result == SEDEM_ERR_CANCELLED && PyErr_Occurred()))
      sedem_py_raise(result, sedem_last_error(arg1));
    SWIG_fail;
  }
}
%enddef
%sedem_handle_call(sedem_get_effects)
%sedem_handle_call(sedem_add_material)
%sedem_handle_call(sedem_get_material_count)
%sedem_handle_call(sedem_add_body)
%sedem_handle_call(sedem_set_body_rolling_friction)
%sedem_handle_call(sedem_py_add_polyline)
%sedem_handle_call(sedem_set_body_motion)
%sedem_handle_call(sedem_get_body_count)
%sedem_handle_call(sedem_get_segment_count)
%sedem_handle_call(sedem_get_segments)
%sedem_handle_call(sedem_get_segment_radii)
%sedem_handle_call(sedem_py_add_elements)
%sedem_handle_call(sedem_get_body_pose)
%sedem_handle_call(sedem_py_add_discs)
%sedem_handle_call(sedem_remove_discs)
%sedem_handle_call(sedem_get_disc_count)
%sedem_handle_call(sedem_get_lost_count)
%sedem_handle_call(sedem_get_field)
%sedem_handle_call(sedem_get_ids)
%sedem_handle_call(sedem_get_materials)
%sedem_handle_call(sedem_py_add_bonds)
%sedem_handle_call(sedem_py_bond_touching)
%sedem_handle_call(sedem_get_bond_counts)
%sedem_handle_call(sedem_py_get_bonds)
%sedem_handle_call(sedem_py_get_bond_breaks)
%sedem_handle_call(sedem_set_time_step)
%sedem_handle_call(sedem_get_time_step)
%sedem_handle_call(sedem_get_time_step_limit)
%sedem_handle_call(sedem_step)
%sedem_handle_call(sedem_advance)
%sedem_handle_call(sedem_get_time)
%sedem_handle_call(sedem_get_step_count)
%sedem_handle_call(sedem_get_diagnostics)
%sedem_handle_call(sedem_get_instability)
%sedem_handle_call(sedem_add_package)
%sedem_handle_call(sedem_scene_run_until)
%sedem_handle_call(sedem_scene_get_time)
%sedem_handle_call(sedem_scene_get_sea_level)
%sedem_handle_call(sedem_scene_get_duration)
%sedem_handle_call(sedem_scene_get_package_interval)
%sedem_handle_call(sedem_scene_get_profile_spacing)
%sedem_handle_call(sedem_scene_set_sea_level)
%sedem_handle_call(sedem_scene_set_supply_rate)
%sedem_handle_call(sedem_scene_get_supply_rate)
%sedem_handle_call(sedem_scene_get_area_balance)
%sedem_handle_call(sedem_save)
%sedem_handle_call(sedem_py_enable_interrupts)
%sedem_handle_call(sedem_scene_set_slip_rate)
%sedem_handle_call(sedem_scene_get_slip_rate)
%sedem_handle_call(sedem_scene_set_tilt_rate)
%sedem_handle_call(sedem_scene_get_tilt_rate)
%sedem_handle_call(sedem_scene_get_deposition_times)
%sedem_handle_call(sedem_scene_get_disc_records)
%sedem_handle_call(sedem_py_surface_profile)
%sedem_handle_call(sedem_run_file_create)
/* Calls on a run file: the message is in sedem_run_file_last_error(file). sedem_run_file_close
 * frees the file, so its message is in sedem_last_error(NULL) (the default typemap). */
%define %sedem_run_file_call(NAME)
%exception NAME {
  $action
  if (result != SEDEM_OK) {
    if (result != SEDEM_PY_ERROR_SET) sedem_py_raise(result, sedem_run_file_last_error(arg1));
    SWIG_fail;
  }
}
%enddef
%sedem_run_file_call(sedem_run_file_write)
%sedem_run_file_call(sedem_run_file_get_snapshot_count)

/* ---- the handle ------------------------------------------------------------------------------ */
%typemap(in, numinputs=0) sedem_sim **sim (sedem_sim *handle = NULL) { $1 = &handle; }
%typemap(argout) sedem_sim **sim {
  $result = SWIG_Python_AppendOutput($result, SWIG_NewPointerObj(SWIG_as_voidptr(handle$argnum),
                                                                 $*1_descriptor, 0));
}

%typemap(in, numinputs=0) sedem_run_file **file (sedem_run_file *handle = NULL) { $1 = &handle; }
%typemap(argout) sedem_run_file **file {
  $result = SWIG_Python_AppendOutput($result, SWIG_NewPointerObj(SWIG_as_voidptr(handle$argnum),
                                                                 $*1_descriptor, 0));
}

/* ---- scalar outputs -------------------------------------------------------------------------- */
%apply int *OUTPUT { int32_t *material_id, int32_t *body_id, int32_t *first_segment, int32_t *count };
%apply unsigned int *OUTPUT { uint32_t *effects };
%apply unsigned long long *OUTPUT { uint64_t *count, uint64_t *steps };
%apply unsigned long long *OUTPUT { uint64_t *intact, uint64_t *broken, uint64_t *dropped, uint64_t *made };
%apply size_t *OUTPUT { size_t *count, size_t *needed, size_t *placed };
%apply double *OUTPUT { double *angle, double *dt, double *dt_limit, double *time, double *t_ka,
                        double *sea_level_m, double *area_placed, double *area_m2_per_ka,
                        double *duration_ka, double *interval_ka, double *spacing_m,
                        double *slip_rate_m_per_ka, double *tilt_rate_deg_per_ka };
%apply int *OUTPUT { int *complete };

/* ---- caller buffers: (out, length) from an int length, returned as a new array ---------------- */
%apply (double *ARGOUT_ARRAY1, size_t DIM1) { (double *out, size_t length), (double *xyxy, size_t length),
                                             (double *radii, size_t length) };
%apply (uint64_t *ARGOUT_ARRAY1, size_t DIM1) { (uint64_t *out, size_t length) };
%apply (int32_t *ARGOUT_ARRAY1, size_t DIM1) { (int32_t *out, size_t length) };
%apply (double ARGOUT_ARRAY1[ANY]) { (double offset[2]) };

/* ---- input arrays ---------------------------------------------------------------------------- */
%apply (double IN_ARRAY1[ANY]) { (const double velocity[2]), (const double pivot[2]) };
%apply (size_t DIM1, uint64_t *IN_ARRAY1) { (size_t n, const uint64_t *ids) };
%apply (size_t DIM1, double *IN_ARRAY1) { (size_t n_pressures, const double *confining_pa) };
%apply (double *IN_ARRAY1, size_t DIM1) { (const double *x, size_t n_x), (const double *z, size_t n_z),
                                          (const double *radii, size_t n_radii),
                                          (const double *shear_strain, size_t n_strain),
                                          (const double *profile_x, size_t n_px),
                                          (const double *profile_z, size_t n_pz) };
%apply (int32_t *IN_ARRAY1, size_t DIM1) { (const int32_t *materials, size_t n_materials) };
%apply (uint64_t *IN_ARRAY1, size_t DIM1) { (const uint64_t *ids_a, size_t n_ids_a), (const uint64_t *ids_b, size_t n_ids_b),
                                            (const uint64_t *ids, size_t n_ids),
                                            (const uint64_t *ref_ids, size_t n_ref_ids),
                                            (const uint64_t *cur_ids, size_t n_cur_ids) };
%apply (double *IN_ARRAY2, size_t DIM1, size_t DIM2) {
  (const double *xy, size_t xy_rows, size_t xy_cols), (const double *vxy, size_t vxy_rows, size_t vxy_cols),
  (const double *disc_xz, size_t disc_rows, size_t disc_cols),
  (const double *segments, size_t seg_rows, size_t seg_cols),
  (const double *ref_xy, size_t ref_rows, size_t ref_cols),
  (const double *cur_xy, size_t cur_rows, size_t cur_cols),
  (const double *brink_xz, size_t brink_rows, size_t brink_cols) };

/* Arrays a shim creates (sized from its inputs) and returns. */
%typemap(in, numinputs=0) PyObject **new_array (PyObject *created = NULL) { $1 = &created; }
%typemap(argout) PyObject **new_array {
  if (!created$argnum) { /* not reached: every shim creates its array before a call can succeed */
    Py_INCREF(Py_None);
    created$argnum = Py_None;
  }
  $result = SWIG_Python_AppendOutput($result, created$argnum);
  created$argnum = NULL;
}
%typemap(freearg) PyObject **new_array { Py_XDECREF(created$argnum); }
%apply PyObject **new_array { PyObject **new_ids, PyObject **new_a, PyObject **new_b, PyObject **new_c,
                              PyObject **new_d };

/* ---- fixed two-element members of option structs: set from any 2-sequence, read as a tuple ---- */
%typemap(in) double PAIR_MEMBER[2] (double pair[2]) {
  PyObject *seq = PySequence_Fast($input, "$1_name: expected a sequence of 2 numbers");
  if (!seq) SWIG_fail;
  if (PySequence_Fast_GET_SIZE(seq) != 2) {
    Py_DECREF(seq);
    PyErr_SetString(PyExc_ValueError, "$1_name: expected 2 numbers");
    SWIG_fail;
  }
  for (int k = 0; k < 2; ++k) {
    pair[k] = PyFloat_AsDouble(PySequence_Fast_GET_ITEM(seq, k));
  }
  Py_DECREF(seq);
  if (PyErr_Occurred()) SWIG_fail;
  $1 = pair;
}
%typemap(out) double PAIR_MEMBER[2] {
  $result = Py_BuildValue("(dd)", $1[0], $1[1]);
}
%apply double PAIR_MEMBER[2] { double domain_min[2], double domain_max[2], double gravity[2], double x_range[2] };

/* ---- names: strip the prefix; reserved enumerators and replaced functions are not wrapped ------ */
%rename("%(regex:/^(sedem_|SEDEM_)(.*)/\\2/)s") "";
%ignore SEDEM_STATUS_RESERVED_MIN_;
%ignore SEDEM_STATUS_RESERVED_MAX_;
%ignore SEDEM_FIELD_RESERVED_MIN_;
%ignore SEDEM_FIELD_RESERVED_MAX_;
%ignore SEDEM_STRAIN_RESERVED_MIN_;
%ignore SEDEM_STRAIN_RESERVED_MAX_;
%ignore SEDEM_TRAJECTORY_RESERVED_MIN_;
%ignore SEDEM_TRAJECTORY_RESERVED_MAX_;
%ignore SEDEM_ACCURACY_RESERVED_MIN_;
%ignore SEDEM_ACCURACY_RESERVED_MAX_;
%ignore SEDEM_RECORD_RESERVED_MIN_;
%ignore SEDEM_RECORD_RESERVED_MAX_;
%ignore SEDEM_INSTABILITY_RESERVED_MAX_;
%ignore sedem_add_polyline;
/* A C function pointer: a Python host interrupts with Ctrl-C between its own calls instead. */
%ignore sedem_set_cancel_callback;
%ignore sedem_add_elements;
%ignore sedem_add_discs;
%ignore sedem_add_bonds;
%ignore sedem_bond_touching;
%ignore sedem_get_bonds;
%ignore sedem_get_bond_breaks;
%ignore SEDEM_BOND_BREAK_MODE_RESERVED_MAX_;
%ignore sedem_surface_profile;
%ignore sedem_surface_profile_of;
%ignore sedem_measure_front;
%ignore sedem_measure_failure_depth;
%ignore sedem_strain_between;
%ignore sedem_strain_grid;
%ignore sedem_classify_trajectory;
%rename(add_polyline) sedem_py_add_polyline;
%rename(enable_interrupts) sedem_py_enable_interrupts;
%rename(add_elements) sedem_py_add_elements;
%rename(add_discs) sedem_py_add_discs;
%rename(add_bonds) sedem_py_add_bonds;
%rename(bond_touching) sedem_py_bond_touching;
%rename(get_bonds) sedem_py_get_bonds;
%rename(get_bond_breaks) sedem_py_get_bond_breaks;
%rename(surface_profile) sedem_py_surface_profile;
%rename(surface_profile_of) sedem_py_surface_profile_of;
%rename(measure_front) sedem_py_measure_front;
%rename(measure_failure_depth) sedem_py_measure_failure_depth;
%rename(strain_between) sedem_py_strain_between;
%rename(strain_grid) sedem_py_strain_grid;
%rename(classify_trajectory) sedem_py_classify_trajectory;

/* Struct constructors apply the documented defaults (the *_init functions). */
%define %sedem_init_constructor(TYPE)
%extend TYPE {
  TYPE() {
    TYPE *s = (TYPE *)calloc(1, sizeof(TYPE));
    if (s) TYPE##_init(s);
    return s;
  }
}
%enddef
%sedem_init_constructor(sedem_options)
%sedem_init_constructor(sedem_material)
%sedem_init_constructor(sedem_bond_params)
%sedem_init_constructor(sedem_diagnostics)
%sedem_init_constructor(sedem_area_balance)
%sedem_init_constructor(sedem_instability)
%sedem_init_constructor(sedem_package)
%sedem_init_constructor(sedem_strain_options)
%sedem_init_constructor(sedem_grid)
%sedem_init_constructor(sedem_front_options)
%sedem_init_constructor(sedem_front)
%sedem_init_constructor(sedem_failure_options)
%sedem_init_constructor(sedem_failure)
%sedem_init_constructor(sedem_repose_options)
%sedem_init_constructor(sedem_repose_result)
%sedem_init_constructor(sedem_biaxial_options)
%sedem_init_constructor(sedem_biaxial_result)

%include "sedem/sedem.h"

/* ---- shims: the calls whose arrays do not pair a pointer with its own length ------------------ */
%{
/* The cancel test every simulator made from Python gets: Python's signal handlers run (the call
 * holds the GIL), and a pending exception (Ctrl-C's KeyboardInterrupt) cancels the call. */
static int sedem_py_check_signals(void *user) {
    (void)user;
    return PyErr_CheckSignals() != 0;
}
%}
%inline %{
/* enable_interrupts(sim): Ctrl-C (any Python signal handler that raises) stops a long call at a
 * whole step with the handler's exception (sedem_set_cancel_callback). */
static sedem_status sedem_py_enable_interrupts(sedem_sim *sim) {
    return sedem_set_cancel_callback(sim, sedem_py_check_signals, NULL);
}

/* add_polyline(sim, body_id, xy[n, 2], closed) -> first_segment */
static sedem_status sedem_py_add_polyline(sedem_sim *sim, int32_t body_id, const double *xy,
                                          size_t xy_rows, size_t xy_cols, int closed,
                                          int32_t *first_segment) {
    if (xy_cols != 2) return sedem_py_value_error("add_polyline", "xy must have 2 columns", xy_cols, 2);
    return sedem_add_polyline(sim, body_id, xy, xy_rows, closed, first_segment);
}

/* add_elements(sim, body_id, xy[n, 2], radii[n]) -> first_segment */
static sedem_status sedem_py_add_elements(sedem_sim *sim, int32_t body_id, const double *xy, size_t xy_rows,
                                          size_t xy_cols, const double *radii, size_t n_radii,
                                          int32_t *first_segment) {
    if (xy_cols != 2) return sedem_py_value_error("add_elements", "xy must have 2 columns", xy_cols, 2);
    if (n_radii != xy_rows) return sedem_py_value_error("add_elements", "radii and xy differ in length", n_radii, xy_rows);
    return sedem_add_elements(sim, body_id, xy, radii, xy_rows, first_segment);
}

/* add_discs(sim, xy[n, 2], radii[n], materials[n], vxy[n, 2] or [0, 2] for rest) -> ids[n] */
static sedem_status sedem_py_add_discs(sedem_sim *sim, const double *xy, size_t xy_rows, size_t xy_cols,
                                       const double *radii, size_t n_radii,
                                       const int32_t *materials, size_t n_materials,
                                       const double *vxy, size_t vxy_rows, size_t vxy_cols,
                                       PyObject **new_array) {
    if (xy_cols != 2) return sedem_py_value_error("add_discs", "xy must have 2 columns", xy_cols, 2);
    if (n_radii != xy_rows) return sedem_py_value_error("add_discs", "radii and xy differ in length", n_radii, xy_rows);
    if (n_materials != xy_rows)
        return sedem_py_value_error("add_discs", "materials and xy differ in length", n_materials, xy_rows);
    if (vxy_rows != 0 && vxy_rows != xy_rows)
        return sedem_py_value_error("add_discs", "vxy and xy differ in length", vxy_rows, xy_rows);
    if (vxy_cols != 2) return sedem_py_value_error("add_discs", "vxy must have 2 columns", vxy_cols, 2);
    *new_array = sedem_py_new_array(1, xy_rows, 0, NPY_UINT64);
    if (!*new_array) return SEDEM_PY_ERROR_SET;
    return sedem_add_discs(sim, xy_rows, xy, radii, materials, vxy_rows ? vxy : NULL,
                           (uint64_t *)PyArray_DATA((PyArrayObject *)*new_array));
}

/* surface_profile(sim, x[n]) -> z[n] */
static sedem_status sedem_py_surface_profile(const sedem_sim *sim, const double *x, size_t n_x,
                                             PyObject **new_array) {
    *new_array = sedem_py_new_array(1, n_x, 0, NPY_DOUBLE);
    if (!*new_array) return SEDEM_PY_ERROR_SET;
    return sedem_surface_profile(sim, n_x, x, (double *)PyArray_DATA((PyArrayObject *)*new_array));
}

/* add_bonds(sim, ids_a[n], ids_b[n], params) */
static sedem_status sedem_py_add_bonds(sedem_sim *sim, const uint64_t *ids_a, size_t n_ids_a, const uint64_t *ids_b,
                                       size_t n_ids_b, const sedem_bond_params *params) {
    if (n_ids_b != n_ids_a) return sedem_py_value_error("add_bonds", "ids_a and ids_b differ in length", n_ids_a, n_ids_b);
    return sedem_add_bonds(sim, n_ids_a, ids_a, ids_b, params);
}

/* bond_touching(sim, ids[n], partner_material, max_gap_m, params) -> made */
static sedem_status sedem_py_bond_touching(sedem_sim *sim, const uint64_t *ids, size_t n_ids, int32_t partner_material,
                                           double max_gap_m, const sedem_bond_params *params, uint64_t *made) {
    return sedem_bond_touching(sim, n_ids, ids, partner_material, max_gap_m, params, made);
}

/* get_bonds(sim) -> ids[n, 2] (uint64), tension[n], shear_force[n], created[n] */
static sedem_status sedem_py_get_bonds(const sedem_sim *sim, PyObject **new_ids, PyObject **new_a, PyObject **new_b,
                                       PyObject **new_c) {
    uint64_t n = 0, broken = 0, dropped = 0;
    sedem_status st = sedem_get_bond_counts(sim, &n, &broken, &dropped);
    if (st != SEDEM_OK) return st;
    *new_ids = sedem_py_new_array(2, (size_t)n, 2, NPY_UINT64);
    *new_a = sedem_py_new_array(1, (size_t)n, 0, NPY_DOUBLE);
    *new_b = sedem_py_new_array(1, (size_t)n, 0, NPY_DOUBLE);
    *new_c = sedem_py_new_array(1, (size_t)n, 0, NPY_DOUBLE);
    if (!*new_ids || !*new_a || !*new_b || !*new_c) return SEDEM_PY_ERROR_SET;
    size_t needed = 0;
    return sedem_get_bonds(sim, (uint64_t *)PyArray_DATA((PyArrayObject *)*new_ids),
                           (double *)PyArray_DATA((PyArrayObject *)*new_a), (double *)PyArray_DATA((PyArrayObject *)*new_b),
                           (double *)PyArray_DATA((PyArrayObject *)*new_c), (size_t)n, &needed);
}

/* get_bond_breaks(sim, first) -> ids[n, 2] (uint64), time[n], xy[n, 2], force[n], mode[n] (int32) */
static sedem_status sedem_py_get_bond_breaks(const sedem_sim *sim, size_t first, PyObject **new_ids, PyObject **new_a,
                                             PyObject **new_b, PyObject **new_c, PyObject **new_d) {
    size_t n = 0;
    sedem_status st = sedem_get_bond_breaks(sim, first, NULL, NULL, NULL, NULL, NULL, 0, &n);
    if (st != SEDEM_OK && st != SEDEM_ERR_BUFFER_TOO_SMALL) return st;
    *new_ids = sedem_py_new_array(2, n, 2, NPY_UINT64);
    *new_a = sedem_py_new_array(1, n, 0, NPY_DOUBLE);
    *new_b = sedem_py_new_array(2, n, 2, NPY_DOUBLE);
    *new_c = sedem_py_new_array(1, n, 0, NPY_DOUBLE);
    *new_d = sedem_py_new_array(1, n, 0, NPY_INT32);
    if (!*new_ids || !*new_a || !*new_b || !*new_c || !*new_d) return SEDEM_PY_ERROR_SET;
    return sedem_get_bond_breaks(sim, first, (uint64_t *)PyArray_DATA((PyArrayObject *)*new_ids),
                                 (double *)PyArray_DATA((PyArrayObject *)*new_a),
                                 (double *)PyArray_DATA((PyArrayObject *)*new_b),
                                 (double *)PyArray_DATA((PyArrayObject *)*new_c),
                                 (int32_t *)PyArray_DATA((PyArrayObject *)*new_d), n, &n);
}

/* surface_profile_of(disc_xz[n, 2], radii[n], segments[m, 4], x[k]) -> z[k] */
static sedem_status sedem_py_surface_profile_of(const double *disc_xz, size_t disc_rows, size_t disc_cols,
                                                const double *radii, size_t n_radii,
                                                const double *segments, size_t seg_rows, size_t seg_cols,
                                                const double *x, size_t n_x, PyObject **new_array) {
    if (disc_cols != 2) return sedem_py_value_error("surface_profile_of", "disc_xz must have 2 columns", disc_cols, 2);
    if (n_radii != disc_rows)
        return sedem_py_value_error("surface_profile_of", "radii and disc_xz differ in length", n_radii, disc_rows);
    if (seg_cols != 4) return sedem_py_value_error("surface_profile_of", "segments must have 4 columns", seg_cols, 4);
    *new_array = sedem_py_new_array(1, n_x, 0, NPY_DOUBLE);
    if (!*new_array) return SEDEM_PY_ERROR_SET;
    return sedem_surface_profile_of(disc_rows, disc_xz, radii, seg_rows, segments, n_x, x,
                                    (double *)PyArray_DATA((PyArrayObject *)*new_array));
}

/* measure_front(x[n], z[n], options or None, front): fills front */
static sedem_status sedem_py_measure_front(const double *x, size_t n_x, const double *z, size_t n_z,
                                           const sedem_front_options *options, sedem_front *front) {
    if (n_z != n_x) return sedem_py_value_error("measure_front", "z and x differ in length", n_z, n_x);
    return sedem_measure_front(n_x, x, z, options, front);
}

/* measure_failure_depth(disc_xz[n, 2], radii[n], shear_strain[n], profile_x[k], profile_z[k], front,
 * options or None, failure): fills failure */
static sedem_status sedem_py_measure_failure_depth(const double *disc_xz, size_t disc_rows, size_t disc_cols,
                                                   const double *radii, size_t n_radii,
                                                   const double *shear_strain, size_t n_strain,
                                                   const double *profile_x, size_t n_px,
                                                   const double *profile_z, size_t n_pz, const sedem_front *front,
                                                   const sedem_failure_options *options, sedem_failure *failure) {
    const char *fn = "measure_failure_depth";
    if (disc_cols != 2) return sedem_py_value_error(fn, "disc_xz must have 2 columns", disc_cols, 2);
    if (n_radii != disc_rows) return sedem_py_value_error(fn, "radii and disc_xz differ in length", n_radii, disc_rows);
    if (n_strain != disc_rows)
        return sedem_py_value_error(fn, "shear_strain and disc_xz differ in length", n_strain, disc_rows);
    if (n_pz != n_px) return sedem_py_value_error(fn, "profile_z and profile_x differ in length", n_pz, n_px);
    return sedem_measure_failure_depth(disc_rows, disc_xz, radii, shear_strain, n_px, profile_x, profile_z, front,
                                       options, failure);
}

/* strain_between(ref_ids[n], ref_xy[n, 2], cur_ids[m], cur_xy[m, 2], options) -> [m, 6] */
static sedem_status sedem_py_strain_between(const uint64_t *ref_ids, size_t n_ref_ids,
                                            const double *ref_xy, size_t ref_rows, size_t ref_cols,
                                            const uint64_t *cur_ids, size_t n_cur_ids,
                                            const double *cur_xy, size_t cur_rows, size_t cur_cols,
                                            const sedem_strain_options *options, PyObject **new_array) {
    size_t needed = 0;
    if (ref_cols != 2) return sedem_py_value_error("strain_between", "ref_xy must have 2 columns", ref_cols, 2);
    if (cur_cols != 2) return sedem_py_value_error("strain_between", "cur_xy must have 2 columns", cur_cols, 2);
    if (ref_rows != n_ref_ids)
        return sedem_py_value_error("strain_between", "ref_xy and ref_ids differ in length", ref_rows, n_ref_ids);
    if (cur_rows != n_cur_ids)
        return sedem_py_value_error("strain_between", "cur_xy and cur_ids differ in length", cur_rows, n_cur_ids);
    *new_array = sedem_py_new_array(2, n_cur_ids, SEDEM_STRAIN_COMPONENT_COUNT, NPY_DOUBLE);
    if (!*new_array) return SEDEM_PY_ERROR_SET;
    return sedem_strain_between(n_ref_ids, ref_ids, ref_xy, n_cur_ids, cur_ids, cur_xy, options,
                                (double *)PyArray_DATA((PyArrayObject *)*new_array),
                                n_cur_ids * SEDEM_STRAIN_COMPONENT_COUNT, &needed);
}

/* strain_grid(ref_ids, ref_xy, cur_ids, cur_xy, options, component, grid) -> [nz, nx] */
static sedem_status sedem_py_strain_grid(const uint64_t *ref_ids, size_t n_ref_ids,
                                         const double *ref_xy, size_t ref_rows, size_t ref_cols,
                                         const uint64_t *cur_ids, size_t n_cur_ids,
                                         const double *cur_xy, size_t cur_rows, size_t cur_cols,
                                         const sedem_strain_options *options, int component,
                                         const sedem_grid *grid, PyObject **new_array) {
    size_t needed = 0;
    if (ref_cols != 2) return sedem_py_value_error("strain_grid", "ref_xy must have 2 columns", ref_cols, 2);
    if (cur_cols != 2) return sedem_py_value_error("strain_grid", "cur_xy must have 2 columns", cur_cols, 2);
    if (ref_rows != n_ref_ids)
        return sedem_py_value_error("strain_grid", "ref_xy and ref_ids differ in length", ref_rows, n_ref_ids);
    if (cur_rows != n_cur_ids)
        return sedem_py_value_error("strain_grid", "cur_xy and cur_ids differ in length", cur_rows, n_cur_ids);
    if (!grid) {
        PyErr_SetString(PyExc_ValueError, "strain_grid: grid is required");
        return SEDEM_PY_ERROR_SET;
    }
    /* The C call validates the grid; a grid it refuses must not size the array. */
    const size_t nx = grid->nx, nz = grid->nz;
    if (nx == 0 || nz == 0 || nx > (size_t)PY_SSIZE_T_MAX / nz) {
        const sedem_status st = sedem_strain_grid(n_ref_ids, ref_ids, ref_xy, n_cur_ids, cur_ids, cur_xy,
                                                  options, (sedem_strain_component)component, grid, NULL, 0,
                                                  &needed);
        if (st == SEDEM_OK) *new_array = sedem_py_new_array(2, nz, nx, NPY_DOUBLE);
        return st == SEDEM_OK && !*new_array ? SEDEM_PY_ERROR_SET : st;
    }
    *new_array = sedem_py_new_array(2, nz, nx, NPY_DOUBLE);
    if (!*new_array) return SEDEM_PY_ERROR_SET;
    return sedem_strain_grid(n_ref_ids, ref_ids, ref_xy, n_cur_ids, cur_ids, cur_xy, options,
                             (sedem_strain_component)component, grid,
                             (double *)PyArray_DATA((PyArrayObject *)*new_array), nx * nz, &needed);
}

/* classify_trajectory(brink_xz[n, 2], direction, tol_m) -> classes[max(n - 1, 0)] (int32) */
static sedem_status sedem_py_classify_trajectory(const double *brink_xz, size_t brink_rows, size_t brink_cols,
                                                 int32_t direction, double tol_m, PyObject **new_array) {
    size_t needed = 0;
    const size_t n_out = brink_rows > 1 ? brink_rows - 1 : 0;
    if (brink_cols != 2)
        return sedem_py_value_error("classify_trajectory", "brink_xz must have 2 columns", brink_cols, 2);
    *new_array = sedem_py_new_array(1, n_out, 0, NPY_INT32);
    if (!*new_array) return SEDEM_PY_ERROR_SET;
    return sedem_classify_trajectory(brink_rows, brink_xz, direction, tol_m,
                                     (int32_t *)PyArray_DATA((PyArrayObject *)*new_array), n_out, &needed);
}
%}
