/* The simulator's hot paths, the one implementation of each (declared in native.h, built at
 * install by setuptools through cffi: workbench/sim/native_build.py, setup.py).
 *
 * - speculative_pre_solve: the speculative robot contact (workbench/sim/speculative.py says
 *   what it does). Chipmunk calls it for every hull contact in every substep (Python never
 *   runs there: in Python it cost 10-12 us a call and dominated crowded scenes).
 * - robots_read / robots_drive: read every robot's state and set every robot's drive, once a
 *   frame (workbench/sim/physics.py: Simulator.robots and Simulator.step).
 * - motion_control: every robot's motion control in one call a frame (workbench/runtime/motion.py:
 *   MotionBatch).
 *
 * Compiled without -ffast-math and with -ffp-contract=off (native_build.py): every operation
 * rounds as written, in the order written (seeded runs are bit-identical: bench/fingerprint.py).
 *
 * It links against nothing: Chipmunk's functions are called through pointers taken from
 * pymunk's library (workbench/sim/pymunk_edge.py), its structs mirrored in native.h.
 */

#include <float.h>
#include <math.h>

#include "native.h"

/* Shape A of the handler is a hull grown by margin_a; B is a hull grown by margin_b, or a
 * static wall (margin_b = 0). For each contact point the real gap is the hull distance plus
 * the margins. A point that cannot close its gap within this substep, even after the most its
 * velocity can change (slack_rate times the substep's length), needs nothing: the contact is
 * skipped. Otherwise the points are moved back to the real surfaces (so Chipmunk's overlap
 * correction sees the real gap, not the hull overlap) and the restitution is set negative, so
 * the solver allows at most gap / dt of approach: the robot arrives exactly touching, never
 * inside. */
void speculative_pre_solve(void *arbiter, void *space, void *data) {
    const Speculation *s = (const Speculation *)data;
    const double margin = s->margin_a + s->margin_b;
    const double dt = s->get_time_step(space);
    const double inv_dt = 1.0 / dt;
    const double slack = s->slack_rate * dt;
    const int b_is_static = s->margin_b == 0.0;
    ContactPointSet set = s->get_points(arbiter);
    void *body_a;
    void *body_b;
    s->get_bodies(arbiter, &body_a, &body_b);
    Vect va = s->get_velocity(body_a);
    double wa = s->get_angular_velocity(body_a);
    Vect pa = s->get_position(body_a);
    double vbx = 0.0, vby = 0.0, wb = 0.0, pbx = 0.0, pby = 0.0;
    if (!b_is_static) {
        Vect vb = s->get_velocity(body_b);
        Vect pb = s->get_position(body_b);
        wb = s->get_angular_velocity(body_b);
        vbx = vb.x;
        vby = vb.y;
        pbx = pb.x;
        pby = pb.y;
    }
    const double nx = set.normal.x;
    const double ny = set.normal.y;
    int needed = 0;
    double restitution = -1.0;
    for (int i = 0; i < set.count; i++) {
        const ContactPoint *p = &set.points[i];
        double gap = p->distance + margin;
        /* Relative normal velocity at the point (B relative to A), as Chipmunk computes it. */
        double vrn = (vbx - wb * (p->point_b.y - pby) - va.x + wa * (p->point_a.y - pa.y)) * nx +
                     (vby + wb * (p->point_b.x - pbx) - va.y - wa * (p->point_a.x - pa.x)) * ny;
        double closing = -vrn > 0.0 ? -vrn : 0.0;
        if (gap >= (closing + slack) * dt) continue;
        needed = 1;
        double e;
        if (gap <= 0.0 || vrn >= -1e-9) {
            e = 0.0;
        } else {
            e = gap * inv_dt / vrn;
            if (-1.0 > e) e = -1.0;
        }
        if (e > restitution) restitution = e;
    }
    s->set_process(arbiter, (unsigned char)needed);
    if (!needed) return;
    s->set_restitution(arbiter, restitution);
    for (int i = 0; i < set.count; i++) {
        ContactPoint *p = &set.points[i];
        p->point_a.x -= nx * s->margin_a;
        p->point_a.y -= ny * s->margin_a;
        if (!b_is_static) {
            p->point_b.x += nx * s->margin_b;
            p->point_b.y += ny * s->margin_b;
        }
    }
    s->set_points(arbiter, &set);
}

/* ------------------------------------------------------------------------- robot I/O */

/* Python's float %: the remainder takes the divisor's sign (CPython's float_rem). */
static double python_mod(double x, double y) {
    double mod = fmod(x, y);
    if (mod != 0.0) {
        if ((y < 0) != (mod < 0)) mod += y;
    } else {
        mod = copysign(0.0, y);
    }
    return mod;
}

/* out[6 i ...] = x, y, heading in [-pi, pi), vx, vy, omega of bodies[i]. */
void robots_read(const BodyApi *api, void *const *bodies, int count, double *out) {
    const double pi = 3.141592653589793;
    for (int i = 0; i < count; i++) {
        void *body = bodies[i];
        Vect p = api->get_position(body);
        Vect v = api->get_velocity(body);
        double *o = out + 6 * i;
        o[0] = p.x;
        o[1] = p.y;
        o[2] = python_mod(api->get_angle(body) + pi, 2.0 * pi) - pi;
        o[3] = v.x;
        o[4] = v.y;
        o[5] = api->get_angular_velocity(body);
    }
}

/* Set the drives (control body velocities) from the robot-frame commands[3 i ...] = forward,
 * left, omega: speed and turn rate clipped, rotated into the global frame with the heading
 * expected halfway through the frame. A robot whose control body is at rest (idle[i]) and
 * whose command is zero is left alone; idle[i] = 1 when the clipped command is zero. */
void robots_drive(const BodyApi *api, void *const *bodies, void *const *controls, int count,
                  const double *commands, unsigned char *idle, double half_frame, double max_speed_sq,
                  double max_w) {
    for (int i = 0; i < count; i++) {
        double forward = commands[3 * i];
        double left = commands[3 * i + 1];
        double omega = commands[3 * i + 2];
        if (forward == 0.0 && left == 0.0 && omega == 0.0 && idle[i]) continue;
        double speed_sq = forward * forward + left * left;
        if (speed_sq > max_speed_sq) {
            double scale = sqrt(max_speed_sq / speed_sq);
            forward *= scale;
            left *= scale;
        }
        if (omega > max_w) {
            omega = max_w;
        } else if (omega < -max_w) {
            omega = -max_w;
        }
        double heading = api->get_angle(bodies[i]) + omega * half_frame;
        double c = cos(heading);
        double s = sin(heading);
        Vect v = {c * forward - s * left, s * forward + c * left};
        api->set_velocity(controls[i], v);
        api->set_angular_velocity(controls[i], omega);
        idle[i] = forward == 0.0 && left == 0.0 && omega == 0.0;
    }
}

/* ------------------------------------------------------------------------- motion control */

/* CPython's math.hypot for two arguments (3.10 and later: Modules/mathmodule.c, vector_norm),
 * not libm's hypot, which rounds differently in about 1 case in 7000: scaled by a power of
 * two, squared exactly (Veltkamp-Dekker split), summed with compensation, and the square root
 * corrected once. Skills measure distances with math.hypot: motion control rounds as they do
 * (tests/runtime/test_motion.py compares the two on 200,000 pairs). */
static inline void exact_square_part(double x, double y, double *hi, double *lo) {
    double t = x * 134217729.0; /* 2**27 + 1 */
    double xh = t - (t - x);
    double xl = x - xh;
    t = y * 134217729.0;
    double yh = t - (t - y);
    double yl = y - yh;
    double p = xh * yh;
    double q = xh * yl + xl * yh;
    *hi = p + q;
    *lo = p - *hi + q + xl * yl;
}

double python_hypot(double x, double y) {
    x = fabs(x);
    y = fabs(y);
    double max = x > y ? x : y;
    if (isinf(x) || isinf(y)) return INFINITY;
    if (isnan(x) || isnan(y)) return NAN;
    if (max == 0.0) return max;
    int max_e;
    frexp(max, &max_e);
    if (max_e < -1023) return DBL_MIN * python_hypot(x / DBL_MIN, y / DBL_MIN);
    double scale = ldexp(1.0, -max_e);
    double csum = 1.0, frac1 = 0.0, frac2 = 0.0, hi, lo, sum;
    double v[2] = {x * scale, y * scale};
    for (int i = 0; i < 2; i++) {
        exact_square_part(v[i], v[i], &hi, &lo);
        sum = csum + hi;
        frac2 += (csum - sum) + hi;
        csum = sum;
        frac1 += lo;
    }
    double h = sqrt(csum - 1.0 + (frac1 + frac2));
    exact_square_part(-h, h, &hi, &lo);
    sum = csum + hi;
    frac2 += (csum - sum) + hi;
    csum = sum;
    frac1 += lo;
    double c = csum - 1.0 + (frac1 + frac2);
    h += c / (2.0 * h);
    return h / scale;
}

/* Motion control of count robots: a time-optimal (bang-bang) approach to each destination,
 * clipped to the speed and acceleration limits, predicted across the vision delay from the
 * commands sent since the frame seen, output in the robot's own frame.
 * in[7 i ...]: seen x, y, heading, destination x, y, rotation, max speed;
 * velocity[3 i ...]: the controller's vx, vy, w (read and updated);
 * sent[3 latency i ...], sent_count[i]: the commands sent since the frame seen, oldest first;
 * out[3 i ...]: forward, left, omega in the robot's frame. */
void motion_control(const MotionLimits *m, int count, const double *in, double *velocity, double *sent,
                    int *sent_count, double *out) {
    const double pi = 3.141592653589793;
    const double tau = 6.283185307179586;
    const double dt = m->dt;
    const int latency = m->latency;
    for (int i = 0; i < count; i++) {
        const double *r = in + 7 * i;
        double x = r[0], y = r[1], heading = r[2];
        double *history = sent + 3 * latency * i;
        if (latency) {
            for (int k = 0; k < sent_count[i]; k++) {
                const double *h = history + 3 * k;
                x = x + h[0] * dt;
                y = y + h[1] * dt;
                heading = heading + h[2] * dt;
            }
        }
        double v_max = r[6];
        if (v_max <= 0 || m->v_max < v_max) v_max = m->v_max;
        double ex = r[3] - x, ey = r[4] - y;
        double dist = python_hypot(ex, ey);
        double want_x, want_y;
        if (dist < m->arrived) {
            want_x = want_y = 0.0;
        } else {
            double left = dist - m->a_dt_dt;
            double speed = v_max;
            double stop = sqrt(m->two_a * (left < 0.0 ? 0.0 : left));
            if (stop < speed) speed = stop;
            double gain = m->position_gain * dist;
            if (gain < speed) speed = gain;
            want_x = ex / dist * speed;
            want_y = ey / dist * speed;
        }
        double *vel = velocity + 3 * i;
        double vx = vel[0], vy = vel[1];
        double dvx = want_x - vx, dvy = want_y - vy;
        double dv = python_hypot(dvx, dvy);
        if (dv > m->a_dt) {
            dvx = dvx / dv * m->a_max * dt;
            dvy = dvy / dv * m->a_max * dt;
        }
        vel[0] = vx = vx + dvx;
        vel[1] = vy = vy + dvy;

        double err = fmod(r[5] - heading + pi, tau);
        if (err <= 0) err += tau;
        err -= pi;
        double abs_err = fabs(err);
        double want_w = m->w_max;
        double turn = sqrt(m->two_alpha * abs_err);
        if (turn < want_w) want_w = turn;
        turn = m->angle_gain * abs_err;
        if (turn < want_w) want_w = turn;
        want_w = copysign(want_w, err);
        double w = vel[2];
        double dw = want_w - w;
        dw = dw < m->alpha_dt ? dw : m->alpha_dt;
        dw = dw > m->neg_alpha_dt ? dw : m->neg_alpha_dt;
        vel[2] = w = w + dw;

        if (latency) {
            if (sent_count[i] < latency) {
                sent_count[i]++;
            } else {
                for (int k = 0; k + 1 < latency; k++) {
                    history[3 * k] = history[3 * k + 3];
                    history[3 * k + 1] = history[3 * k + 4];
                    history[3 * k + 2] = history[3 * k + 5];
                }
            }
            double *h = history + 3 * (sent_count[i] - 1);
            h[0] = vx;
            h[1] = vy;
            h[2] = w;
        }
        double c = cos(heading), s = sin(heading);
        double *o = out + 3 * i;
        o[0] = c * vx + s * vy;
        o[1] = -s * vx + c * vy;
        o[2] = w;
    }
}
