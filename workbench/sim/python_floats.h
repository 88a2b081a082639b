/* Python floats in and out of the workbench's CPython extensions (workbench/model/geometry.c,
 * workbench/runtime/trajectory.c): one definition, included by both. */
#ifndef WORKBENCH_SIM_PYTHON_FLOATS_H
#define WORKBENCH_SIM_PYTHON_FLOATS_H

#define PY_SSIZE_T_CLEAN
#include <Python.h>

/* The n positional arguments of a call as doubles (as float() takes them), or -1 with TypeError
 * (another count) or the conversion's own error. */
static int doubles(const char *func, PyObject *const *args, Py_ssize_t nargs, Py_ssize_t n, double *out) {
    if (nargs != n) {
        PyErr_Format(PyExc_TypeError, "%s() takes %zd positional arguments (%zd given)", func, n, nargs);
        return -1;
    }
    for (Py_ssize_t i = 0; i < n; i++) {
        out[i] = PyFloat_AsDouble(args[i]);
        if (out[i] == -1.0 && PyErr_Occurred()) return -1;
    }
    return 0;
}

/* The tuple (a, b) of two new floats (NULL with the error set). */
static PyObject *float_pair(double a, double b) {
    PyObject *pa = PyFloat_FromDouble(a);
    PyObject *pb = pa == NULL ? NULL : PyFloat_FromDouble(b);
    if (pb == NULL) {
        Py_XDECREF(pa);
        return NULL;
    }
    PyObject *out = PyTuple_Pack(2, pa, pb);
    Py_DECREF(pa);
    Py_DECREF(pb);
    return out;
}

#endif
