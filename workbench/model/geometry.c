/* The plane geometry skills call most, the one implementation of each: clamp, clamp_point,
 * distance, angle_to, point_at, in_frame, point_segment_distance, passes_near. Skills call
 * them a few hundred times a frame in a crowd; as Python functions the call cost more than the
 * arithmetic.
 *
 * Built at install by setuptools (setup.py: the extension workbench.model._geometry) and
 * exported to skills by workbench/model/geometry.py and workbench.api. Compiled like the other C
 * (-ffp-contract=off, no fast-math: workbench/native_build.py's CFLAGS): every operation
 * rounds as written, in the order written, with libm's atan2, cos and sin (what math.atan2,
 * math.cos and math.sin call) and CPython's own hypot (python_hypot.h), so a result is the float
 * the same arithmetic gives in Python. clamp hands back the very object it chose, as
 * max(low, min(high, value)) does.
 */

#include "python_floats.h"
#include "python_hypot.h"

/* value limited to [low, high] as the comparisons max(low, min(high, value)) makes: min keeps
 * its first argument unless the next is smaller, max unless the next is larger (so a NaN, a
 * -0.0 and ties give what they give). The chosen object itself, new reference. */
static PyObject *clamp_object(PyObject *value, double v, PyObject *low, double lo, PyObject *high, double hi) {
    PyObject *below_high = v < hi ? value : high;
    double bh = v < hi ? v : hi;
    PyObject *out = bh > lo ? below_high : low;
    Py_INCREF(out);
    return out;
}

PyDoc_STRVAR(clamp_doc,
    "clamp($module, value, low, high, /)\n--\n\n"
    "``value`` limited to [low, high] (``low <= high``): ``max(low, min(high, value))``, the very\n"
    "object those builtins would return (a NaN, a -0.0 and ties give exactly what they give).");

static PyObject *clamp(PyObject *module, PyObject *const *args, Py_ssize_t nargs) {
    (void)module;
    double a[3];
    if (doubles("clamp", args, nargs, 3, a) < 0) return NULL;
    return clamp_object(args[0], a[0], args[1], a[1], args[2], a[2]);
}

PyDoc_STRVAR(clamp_point_doc,
    "clamp_point($module, x, y, half_x_m, half_y_m, /)\n--\n\n"
    "(x, y) moved into the box |x| <= half_x_m, |y| <= half_y_m centred on the origin (the\n"
    "field's centre): how a skill keeps a target inside the field lines.");

static PyObject *clamp_point(PyObject *module, PyObject *const *args, Py_ssize_t nargs) {
    (void)module;
    double a[4];
    if (doubles("clamp_point", args, nargs, 4, a) < 0) return NULL;
    PyObject *low_x = PyNumber_Negative(args[2]); /* -half_x_m, as Python negates it */
    PyObject *low_y = low_x == NULL ? NULL : PyNumber_Negative(args[3]);
    if (low_y == NULL) {
        Py_XDECREF(low_x);
        return NULL;
    }
    PyObject *x = clamp_object(args[0], a[0], low_x, -a[2], args[2], a[2]);
    PyObject *y = clamp_object(args[1], a[1], low_y, -a[3], args[3], a[3]);
    PyObject *out = PyTuple_Pack(2, x, y);
    Py_DECREF(x);
    Py_DECREF(y);
    Py_DECREF(low_x);
    Py_DECREF(low_y);
    return out;
}

PyDoc_STRVAR(distance_doc,
    "distance($module, ax, ay, bx, by, /)\n--\n\n"
    "Metres between (ax, ay) and (bx, by).");

static PyObject *distance(PyObject *module, PyObject *const *args, Py_ssize_t nargs) {
    (void)module;
    double a[4];
    if (doubles("distance", args, nargs, 4, a) < 0) return NULL;
    return PyFloat_FromDouble(hypot_as_python(a[0] - a[2], a[1] - a[3]));
}

PyDoc_STRVAR(angle_to_doc,
    "angle_to($module, ax, ay, bx, by, /)\n--\n\n"
    "Heading (radians) of the direction from (ax, ay) to (bx, by).");

static PyObject *angle_to(PyObject *module, PyObject *const *args, Py_ssize_t nargs) {
    (void)module;
    double a[4];
    if (doubles("angle_to", args, nargs, 4, a) < 0) return NULL;
    return PyFloat_FromDouble(atan2(a[3] - a[1], a[2] - a[0]));
}

PyDoc_STRVAR(point_at_doc,
    "point_at($module, x, y, heading_rad, distance_m, /)\n--\n\n"
    "The point ``distance_m`` from (x, y) along ``heading_rad``; a negative distance is\n"
    "behind. ``point_at(ball.x, ball.y, h, -contact_m)`` is where a robot's centre goes to\n"
    "hold the ball in its mouth facing ``h``.");

static PyObject *point_at(PyObject *module, PyObject *const *args, Py_ssize_t nargs) {
    (void)module;
    double a[4];
    if (doubles("point_at", args, nargs, 4, a) < 0) return NULL;
    if (isinf(a[2])) { /* math.cos's error */
        PyErr_SetString(PyExc_ValueError, "math domain error");
        return NULL;
    }
    return float_pair(a[0] + cos(a[2]) * a[3], a[1] + sin(a[2]) * a[3]);
}

PyDoc_STRVAR(in_frame_doc,
    "in_frame($module, px, py, ox, oy, ux, uy, /)\n--\n\n"
    "(along_m, left_m): the point (px, py) in the frame at (ox, oy) whose x axis is the unit\n"
    "vector (ux, uy): how far ahead of the origin it lies, and how far to the left of that axis.");

static PyObject *in_frame(PyObject *module, PyObject *const *args, Py_ssize_t nargs) {
    (void)module;
    double a[6];
    if (doubles("in_frame", args, nargs, 6, a) < 0) return NULL;
    double rx = a[0] - a[2], ry = a[1] - a[3], ux = a[4], uy = a[5];
    return float_pair(rx * ux + ry * uy, -rx * uy + ry * ux);
}

/* The distance from p to the segment ab, and the position 0..1 along ab of its point nearest p. */
static double segment_distance(const double *a, double *t_out) {
    double px = a[0], py = a[1], ax = a[2], ay = a[3], bx = a[4], by = a[5];
    double dx = bx - ax, dy = by - ay;
    double length2 = dx * dx + dy * dy;
    double t = 0.0;
    if (length2 != 0) {
        double s = ((px - ax) * dx + (py - ay) * dy) / length2;
        double below_one = s < 1.0 ? s : 1.0; /* clamp(s, 0.0, 1.0) */
        t = below_one > 0.0 ? below_one : 0.0;
    }
    *t_out = t;
    return hypot_as_python(px - (ax + t * dx), py - (ay + t * dy));
}

PyDoc_STRVAR(point_segment_distance_doc,
    "point_segment_distance($module, px, py, ax, ay, bx, by, /)\n--\n\n"
    "(metres from p to the segment ab, position 0..1 along ab of its point nearest p).");

static PyObject *point_segment_distance(PyObject *module, PyObject *const *args, Py_ssize_t nargs) {
    (void)module;
    double a[6], t;
    if (doubles("point_segment_distance", args, nargs, 6, a) < 0) return NULL;
    double miss = segment_distance(a, &t);
    return float_pair(miss, t);
}

PyDoc_STRVAR(passes_near_doc,
    "passes_near($module, ax, ay, bx, by, px, py, radius_m, /)\n--\n\n"
    "Whether the straight way from (ax, ay) to (bx, by) passes within ``radius_m`` of\n"
    "(px, py) somewhere strictly between its ends: a robot driving it would run into a ball\n"
    "or a robot standing there (one at either end is not in the way).");

static PyObject *passes_near(PyObject *module, PyObject *const *args, Py_ssize_t nargs) {
    (void)module;
    double a[7], t;
    if (doubles("passes_near", args, nargs, 7, a) < 0) return NULL;
    double p_then_ab[6] = {a[4], a[5], a[0], a[1], a[2], a[3]};
    double miss = segment_distance(p_then_ab, &t);
    return PyBool_FromLong(miss < a[6] && 0.0 < t && t < 1.0);
}

static PyMethodDef methods[] = {
    {"clamp", (PyCFunction)(void (*)(void))clamp, METH_FASTCALL, clamp_doc},
    {"clamp_point", (PyCFunction)(void (*)(void))clamp_point, METH_FASTCALL, clamp_point_doc},
    {"distance", (PyCFunction)(void (*)(void))distance, METH_FASTCALL, distance_doc},
    {"angle_to", (PyCFunction)(void (*)(void))angle_to, METH_FASTCALL, angle_to_doc},
    {"point_at", (PyCFunction)(void (*)(void))point_at, METH_FASTCALL, point_at_doc},
    {"in_frame", (PyCFunction)(void (*)(void))in_frame, METH_FASTCALL, in_frame_doc},
    {"point_segment_distance", (PyCFunction)(void (*)(void))point_segment_distance, METH_FASTCALL,
     point_segment_distance_doc},
    {"passes_near", (PyCFunction)(void (*)(void))passes_near, METH_FASTCALL, passes_near_doc},
    {NULL, NULL, 0, NULL},
};

static int exec_module(PyObject *module) {
    return PyModule_AddStringConstant(module, "source_hash", SOURCE_HASH);
}

static PyModuleDef_Slot slots[] = {{Py_mod_exec, exec_module}, {0, NULL}};

static struct PyModuleDef module_def = {
    PyModuleDef_HEAD_INIT, "_geometry", "The plane geometry skills call most (workbench/model/geometry.c).", 0,
    methods, slots, NULL, NULL, NULL,
};

PyMODINIT_FUNC PyInit__geometry(void) { return PyModuleDef_Init(&module_def); }
