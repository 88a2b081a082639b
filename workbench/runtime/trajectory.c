/* The trajectory estimates skills ask most, the one implementation of each: how long until a
 * robot can be somewhere (time_to_reach, time_to_distance) and where a rolling ball will be
 * (rolled_position). Skills call them in searches, dozens of times a robot a frame; in Python
 * they were an eighth of a crowded frame.
 *
 * Built at install by setuptools (setup.py: the extension workbench.runtime._trajectory) and
 * exported to skills by workbench/runtime/motion.py and workbench.api, which document them.
 * Compiled like native.c (-ffp-contract=off, no fast-math: workbench/native_build.py's
 * CFLAGS): every operation rounds as written, in the order written, and distances are
 * measured with CPython's own hypot (python_hypot.h), so a result is the float the same
 * arithmetic gives in Python. Errors are Python's: a negative square root is "math domain
 * error", a zero limit "float division by zero".
 */

#include "python_floats.h"
#include "python_hypot.h"

/* Python's x / y: ZeroDivisionError for y == 0 (returns 0 with the error set in *failed). */
static inline double divide(double x, double y, int *failed) {
    if (y == 0.0) {
        if (!*failed) PyErr_SetString(PyExc_ZeroDivisionError, "float division by zero");
        *failed = 1;
        return 0.0;
    }
    return x / y;
}

/* Python's math.sqrt: ValueError for a negative argument. */
static inline double checked_sqrt(double x, int *failed) {
    if (x < 0.0) {
        if (!*failed) PyErr_SetString(PyExc_ValueError, "math domain error");
        *failed = 1;
        return 0.0;
    }
    return sqrt(x);
}

/* Where both estimates start from a speed v along the line (negative: moving away): first
 * braking to zero, which carries the robot further away (the seconds it takes are returned, *d
 * grows by the way it goes), and no faster than v_max. */
static double start_along(double *d, double *v, double v_max, double a, int *failed) {
    double t = 0.0;
    if (*v < 0) {
        t += divide(-*v, a, failed);
        *d += divide(*v * *v, 2 * a, failed);
        *v = 0.0;
    }
    if (v_max < *v) *v = v_max;
    return t;
}

/* Least time to cover d >= 0 along a line from speed v (negative: moving away), flying
 * through the end at any speed: bang-bang with a speed cap (accelerate to v_max, cruise). */
static double fly_through_s(double d, double v, double v_max, double a, int *failed) {
    double t = start_along(&d, &v, v_max, a, failed);
    double t_acc = divide(v_max - v, a, failed);
    double d_acc = (v + v_max) / 2 * t_acc;
    if (d_acc >= d) /* reach d while still accelerating: d = v t + a t^2 / 2 */
        return t + divide(-v + checked_sqrt(v * v + 2 * a * d, failed), a, failed);
    return t + t_acc + divide(d - d_acc, v_max, failed);
}

/* How much harder than a a braking robot may brake (see time_to_distance's documentation). */
static const double braking_reserve = 1.25;

/* Least time to cover d >= 0 from speed v, arriving at v_final or slower (time_to_distance's
 * documentation says how: accelerate, cruise, brake; overshoot and come back). */
static double arrive_s(double d, double v, double v_final, double v_max, double a, int *failed) {
    double t = start_along(&d, &v, v_max, a, failed);
    double vf = v_final < v_max ? v_final : v_max;
    if (v > vf && divide(v * v - vf * vf, 2 * a, failed) > d) { /* cannot brake in time at a */
        double hard = braking_reserve * a;
        if (divide(v * v - vf * vf, 2 * hard, failed) <= d) /* it can, braking a little harder */
            return t + divide(2 * d, v + vf, failed);
        /* Overshoot braking that hard, and come back (the same time at the boundary: no jump). */
        double over = divide(v * v, 2 * hard, failed) - d;
        return t + divide(v, hard, failed) + arrive_s(over, 0.0, vf, v_max, a, failed);
    }
    if (v * v + 2 * a * d <= vf * vf) /* accelerating all the way stays at or under v_final */
        return t + divide(-v + checked_sqrt(v * v + 2 * a * d, failed), a, failed);
    double peak2 = a * d + (v * v + vf * vf) / 2; /* accelerate to the peak, brake to v_final */
    if (peak2 <= v_max * v_max) {
        double peak = checked_sqrt(peak2, failed);
        return t + divide(peak - v, a, failed) + divide(peak - vf, a, failed);
    }
    double d_acc = divide(v_max * v_max - v * v, 2 * a, failed);
    double d_dec = divide(v_max * v_max - vf * vf, 2 * a, failed);
    return t + divide(v_max - v, a, failed) + divide(v_max - vf, a, failed) +
           divide(d - d_acc - d_dec, v_max, failed);
}

/* ------------------------------------------------------------------------- Python functions */

static PyObject *s_x, *s_y, *s_vx, *s_vy, *s_max_speed, *s_max_accel, *s_final_speed;

/* obj as a float (-1 with an error set where it is not a number). */
static int float_arg(PyObject *obj, double *out) {
    *out = PyFloat_AsDouble(obj);
    return (*out == -1.0 && PyErr_Occurred()) ? -1 : 0;
}

/* obj.<name> as a float (-1 with an error set where it is missing or not a number). */
static int attr_double(PyObject *obj, PyObject *name, double *out) {
    PyObject *value = PyObject_GetAttr(obj, name);
    if (value == NULL) return -1;
    int failed = float_arg(value, out);
    Py_DECREF(value);
    return failed;
}

/* The keyword-only final_speed_mps of kwnames (NULL: none given; Py_None: None). */
static int final_speed_arg(PyObject *const *args, Py_ssize_t nargs, PyObject *kwnames, const char *func,
                           PyObject **out) {
    *out = NULL;
    if (kwnames == NULL) return 0;
    for (Py_ssize_t i = 0; i < PyTuple_GET_SIZE(kwnames); i++) {
        PyObject *key = PyTuple_GET_ITEM(kwnames, i);
        if (key != s_final_speed && PyUnicode_Compare(key, s_final_speed) != 0) {
            if (!PyErr_Occurred())
                PyErr_Format(PyExc_TypeError, "%s() got an unexpected keyword argument '%U'", func, key);
            return -1;
        }
        *out = args[nargs + i];
    }
    return 0;
}

PyDoc_STRVAR(time_to_distance_doc,
    "time_to_distance($module, distance_m, speed_mps, max_speed_mps, max_accel_mps2, /, *, final_speed_mps=None)\n"
    "--\n\n"
    "Least time to cover ``distance_m`` (>= 0) along a line, starting at ``speed_mps``.\n\n"
    "``speed_mps`` is the starting speed along the line (negative: moving away). Bang-bang with\n"
    "a speed cap. ``final_speed_mps`` None: arriving at any speed (flying through); a number:\n"
    "arriving no faster than that (0: at rest), braking included: accelerate, cruise at the top\n"
    "speed if there is room, brake. A robot on its braking curve needs a little more than its\n"
    "acceleration now and then (motion control brakes from where it is seen, a frame late): up\n"
    "to 1.25 times that it is taken to brake that hard, so the estimate does not jump\n"
    "as the robot rides the curve. Faster still, it overshoots and comes back: stopping, then the\n"
    "way back from rest. Too short to reach ``final_speed_mps``, it accelerates all the way.");

static PyObject *time_to_distance(PyObject *module, PyObject *const *args, Py_ssize_t nargs, PyObject *kwnames) {
    (void)module;
    PyObject *final_speed;
    double in[4], v_final = 0.0;
    if (doubles("time_to_distance", args, nargs, 4, in) < 0 ||
        final_speed_arg(args, nargs, kwnames, "time_to_distance", &final_speed) < 0)
        return NULL;
    double d = in[0], v = in[1], v_max = in[2], a = in[3];
    int arriving = final_speed != NULL && final_speed != Py_None;
    if (arriving && float_arg(final_speed, &v_final) < 0) return NULL;
    int failed = 0;
    double t = arriving ? arrive_s(d, v, v_final, v_max, a, &failed) : fly_through_s(d, v, v_max, a, &failed);
    return failed ? NULL : PyFloat_FromDouble(t);
}

PyDoc_STRVAR(time_to_reach_doc,
    "time_to_reach($module, robot, x, y, limits, /, *, final_speed_mps=None)\n"
    "--\n\n"
    "Estimated time for ``robot`` to reach (x, y) under its limits, from its current velocity.\n\n"
    "``robot`` has ``x``, ``y``, ``vx``, ``vy`` (a RobotObservation); ``limits`` has\n"
    "``max_speed_mps`` and ``max_acceleration_mps2`` (a RobotConstants). The velocity along the\n"
    "line to the target helps or hurts (time_to_distance); the part across it must be braked\n"
    "away, which is taken as happening at the same time. ``final_speed_mps`` None: the robot may\n"
    "fly through (x, y) at any speed; a number: it arrives no faster (0: at rest, as a robot\n"
    "that must stand there and receive), braking included.");

static PyObject *time_to_reach(PyObject *module, PyObject *const *args, Py_ssize_t nargs, PyObject *kwnames) {
    (void)module;
    if (nargs != 4) {
        PyErr_Format(PyExc_TypeError, "time_to_reach() takes 4 positional arguments (%zd given)", nargs);
        return NULL;
    }
    PyObject *final_speed;
    double rx, ry, vx, vy, x, y, v_max, a, v_final = 0.0;
    if (final_speed_arg(args, nargs, kwnames, "time_to_reach", &final_speed) < 0) return NULL;
    if (attr_double(args[0], s_x, &rx) < 0 || attr_double(args[0], s_y, &ry) < 0 || float_arg(args[1], &x) < 0 ||
        float_arg(args[2], &y) < 0)
        return NULL;
    int arriving = final_speed != NULL && final_speed != Py_None;
    if (arriving && float_arg(final_speed, &v_final) < 0) return NULL;
    double dx = x - rx, dy = y - ry;
    double d = hypot_as_python(dx, dy);
    if (d < 1e-9) return PyFloat_FromDouble(0.0);
    if (attr_double(args[0], s_vx, &vx) < 0 || attr_double(args[0], s_vy, &vy) < 0 ||
        attr_double(args[3], s_max_accel, &a) < 0 || attr_double(args[3], s_max_speed, &v_max) < 0)
        return NULL;
    double ux = dx / d, uy = dy / d;
    double v = vx * ux + vy * uy; /* along the line */
    double across = fabs(-vx * uy + vy * ux);
    int failed = 0;
    double t = arriving ? arrive_s(d, v, v_final, v_max, a, &failed) : fly_through_s(d, v, v_max, a, &failed);
    double braking = divide(across, a, &failed);
    if (failed) return NULL;
    return PyFloat_FromDouble(braking > t ? braking : t);
}

PyDoc_STRVAR(rolled_position_doc,
    "rolled_position($module, x, y, vx, vy, t_s, decel_mps2, /)\n"
    "--\n\n"
    "Where a ball at (x, y) rolling at (vx, vy) m/s is ``t_s`` later, slowing at\n"
    "``decel_mps2`` until it stops (0: it keeps its speed).");

static PyObject *rolled_position(PyObject *module, PyObject *const *args, Py_ssize_t nargs) {
    (void)module;
    double in[6];
    if (doubles("rolled_position", args, nargs, 6, in) < 0) return NULL;
    double x = in[0], y = in[1], vx = in[2], vy = in[3], t = in[4], decel = in[5];
    double speed = hypot_as_python(vx, vy);
    if (speed < 1e-6) return PyTuple_Pack(2, args[0], args[1]); /* at rest: where it lies, as given */
    if (decel > 0) {
        double stop_s = speed / decel;
        if (stop_s < t) t = stop_s; /* min(t, stop_s) */
    }
    double d = speed * t - 0.5 * decel * t * t;
    return float_pair(x + vx / speed * d, y + vy / speed * d);
}

static PyMethodDef methods[] = {
    {"time_to_distance", (PyCFunction)(void (*)(void))time_to_distance, METH_FASTCALL | METH_KEYWORDS,
     time_to_distance_doc},
    {"time_to_reach", (PyCFunction)(void (*)(void))time_to_reach, METH_FASTCALL | METH_KEYWORDS, time_to_reach_doc},
    {"rolled_position", (PyCFunction)(void (*)(void))rolled_position, METH_FASTCALL, rolled_position_doc},
    {NULL, NULL, 0, NULL},
};

static int exec_module(PyObject *module) {
    if (PyModule_AddStringConstant(module, "source_hash", SOURCE_HASH) < 0) return -1;
    return 0;
}

static PyModuleDef_Slot slots[] = {{Py_mod_exec, exec_module}, {0, NULL}};

static struct PyModuleDef module_def = {
    PyModuleDef_HEAD_INIT, "_trajectory", "The trajectory estimates (workbench/runtime/trajectory.c).", 0, methods,
    slots, NULL, NULL, NULL,
};

PyMODINIT_FUNC PyInit__trajectory(void) {
    s_x = PyUnicode_InternFromString("x");
    s_y = PyUnicode_InternFromString("y");
    s_vx = PyUnicode_InternFromString("vx");
    s_vy = PyUnicode_InternFromString("vy");
    s_max_speed = PyUnicode_InternFromString("max_speed_mps");
    s_max_accel = PyUnicode_InternFromString("max_acceleration_mps2");
    s_final_speed = PyUnicode_InternFromString("final_speed_mps");
    if (!s_x || !s_y || !s_vx || !s_vy || !s_max_speed || !s_max_accel || !s_final_speed) return NULL;
    return PyModuleDef_Init(&module_def);
}
