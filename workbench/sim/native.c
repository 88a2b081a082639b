/* The simulator's hot paths, the one implementation of each (declared in native.h, built at
 * install by setuptools through cffi: workbench/native_build.py, setup.py).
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
#include "python_hypot.h"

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

/* CPython's math.hypot for two arguments (python_hypot.h), for the binding's test. Motion
 * control measures distances with it, rounding as the skills do. */
double python_hypot(double x, double y) { return hypot_as_python(x, y); }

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
        double dist = hypot_as_python(ex, ey);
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
        double dv = hypot_as_python(dvx, dvy);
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

/* ------------------------------------------------------------------------- navigation */

/* Seconds to cover d metres from rest to rest under v_max and a_max (bang-bang). */
static double rest_to_rest_s(double d, double v_max, double a_max) {
    if (d * a_max > v_max * v_max) return d / v_max + v_max / a_max;
    return 2.0 * sqrt(d / a_max);
}

static double clamp_to(double v, double lo, double hi) { return v < lo ? lo : (v > hi ? hi : v); }

/* (x, y) moved inside the box a robot's centre keeps to, and out of the goal mouths: the
 * playing area and a little more, or (wide: a target at a ball in the run-off) up to the wall. */
static void keep_in_field(const NavLimits *n, double *x, double *y, int wide) {
    double hx = wide ? n->box_x : n->play_x, hy = wide ? n->box_y : n->play_y;
    *x = clamp_to(*x, -hx, hx);
    *y = clamp_to(*y, -hy, hy);
    if (fabs(*y) < n->goal_mouth_y) *x = clamp_to(*x, -n->goal_line_x, n->goal_line_x);
}

/* (x, y) moved out of the grown defense areas, to the nearest of their front and side edges
 * (never towards the goal line). */
static void keep_out_of_defense(const NavLimits *n, double *x, double *y) {
    if (fabs(*x) <= n->defense_x || fabs(*y) >= n->defense_y) return;
    double to_front = fabs(*x) - n->defense_x;
    double to_side = n->defense_y - fabs(*y);
    if (to_front <= to_side) {
        *x = copysign(n->defense_x, *x);
    } else {
        *y = copysign(n->defense_y, *y);
    }
}

/* Whether the segment a-b meets a grown defense area (Liang-Barsky on the two boxes
 * defense_x <= |x| <= box_x + 1, |y| <= defense_y, each shrunk by a micrometre: a way that only
 * touches an edge, as to a target keep_out_of_defense put on it, does not cross it). A start
 * inside one leaves it freely but may not go deeper: its box is shrunk to the start's depth. */
static int crosses_defense(const NavLimits *n, double ax, double ay, double bx, double by) {
    for (int side = -1; side <= 1; side += 2) {
        double lo_x = side > 0 ? n->defense_x : -(n->box_x + 1.0);
        double hi_x = side > 0 ? n->box_x + 1.0 : -n->defense_x;
        double dx = bx - ax, dy = by - ay, t0 = 0.0, t1 = 1.0;
        double p[4] = {-dx, dx, -dy, dy};
        double q[4] = {ax - lo_x, hi_x - ax, ay + n->defense_y, n->defense_y - ay};
        double depth = q[0];
        for (int k = 1; k < 4; k++) depth = q[k] < depth ? q[k] : depth;
        double shrink = (depth > 0.0 ? depth : 0.0) + 1e-6;
        int hit = 1;
        for (int k = 0; k < 4 && hit; k++) {
            q[k] -= shrink;
            if (p[k] == 0.0) {
                if (q[k] < 0.0) hit = 0;
            } else {
                double r = q[k] / p[k];
                if (p[k] < 0.0) {
                    if (r > t1) hit = 0; else if (r > t0) t0 = r;
                } else {
                    if (r < t0) hit = 0; else if (r < t1) t1 = r;
                }
            }
        }
        if (hit) return side > 0 ? -2 : -3;
    }
    return -1;
}

/* Where along the relative segment s -> e (0..1) it first comes within sqrt(r2) of the origin,
 * as the point of closest approach, or -1 when it never does. Both ends beyond one side of
 * the square of half-side r_out (a hair more than sqrt(r2), so that rounding cannot bring a
 * point between them inside) is never: no division. */
static inline double closest_within(double sx, double sy, double ex, double ey, double r2, double r_out) {
    if ((sx > r_out && ex > r_out) || (sx < -r_out && ex < -r_out) || (sy > r_out && ey > r_out) ||
        (sy < -r_out && ey < -r_out))
        return -1.0;
    double dx = ex - sx, dy = ey - sy;
    double len2 = dx * dx + dy * dy;
    double t = len2 > 0.0 ? -(sx * dx + sy * dy) / len2 : 0.0;
    t = clamp_to(t, 0.0, 1.0);
    double cx = sx + t * dx, cy = sy + t * dy;
    return cx * cx + cy * cy < r2 ? t : -1.0;
}

/* One leg of robot i's path: from a (at time t0) to b (at t1), split where the prediction
 * horizon ends: before it an obstacle moves, after it the obstacle stays where it was predicted
 * (f: the split, 0..1 along the leg, at m); last = 1 on the path's last leg. */
typedef struct {
    double ax, ay, bx, by, mx, my, h0, h1, f;
    double lo_x, hi_x, lo_y, hi_y; /* the leg's box */
    int last;
} Leg;

static Leg leg_of(const NavLimits *n, double ax, double ay, double bx, double by, double t0, double t1, int last) {
    Leg g;
    g.h0 = t0 < n->horizon ? t0 : n->horizon;
    g.h1 = t1 < n->horizon ? t1 : n->horizon;
    double f = t1 > n->horizon && t1 > t0 ? (g.h1 - t0) / (t1 - t0) : 1.0;
    if (f < 0.0) f = 0.0;
    g.f = f;
    g.ax = ax, g.ay = ay, g.bx = bx, g.by = by;
    g.mx = ax + (bx - ax) * f, g.my = ay + (by - ay) * f;
    g.lo_x = ax < bx ? ax : bx, g.hi_x = ax > bx ? ax : bx;
    g.lo_y = ay < by ? ay : by, g.hi_y = ay > by ? ay : by;
    g.last = last;
    return g;
}

/* Where meets predicts an obstacle on one axis, h seconds ahead (a leg's h0 or h1: a time along
 * a path, >= 0, up to the horizon, so |h| <= |horizon|): along its velocity but never through
 * the field's box (the wall), clamped to |x| <= box; a robot already beyond the box stays where
 * it is (AXIS_STAYS). One that keeps inside the box whatever h is (AXIS_INSIDE, axis_of) is not
 * clamped: the clamp would return it unchanged. */
enum { AXIS_INSIDE, AXIS_CLAMPED, AXIS_STAYS };

static inline double predicted(double p, double v, double h, double box, int axis) {
    if (axis == AXIS_INSIDE) return p + v * h;
    if (axis == AXIS_STAYS) return p;
    return clamp_to(p + v * h, -box, box);
}

/* Which of the three an obstacle at p moving at v is on that axis (robot: not the ball), once a
 * frame. Inside: |p| + |v| |horizon| as rounded is within the box; then p + v h as rounded, for
 * any |h| <= |horizon|, is no further out (rounding is monotone and symmetric), so it is finite
 * and within the box. A non-finite v or p is never inside. */
static int axis_of(double p, double v, double box, double horizon, int robot) {
    if (robot && fabs(p) > box) return AXIS_STAYS;
    return fabs(p) + fabs(v) * fabs(horizon) <= box ? AXIS_INSIDE : AXIS_CLAMPED;
}

/* What a leg is tested against, read once a frame (navigate): robot j for j < count, the ball
 * for j = count; where it is and its velocity (as seen), how far it reaches (the two bodies'
 * reach), |vx| + |vy| (how fast it can leave a box, for meets' quick test), and how meets
 * predicts it on each axis (axis_of). */
typedef struct {
    double px, py, vx, vy, reach, spread;
    int axis_x, axis_y;
} Obstacle;

/* The obstacles robot i's legs are tested against, by flags: j from *first to *last (both
 * included), except i itself: the other robots (NAV_ROBOTS), then the ball (NAV_BALL, j = count). */
static inline void obstacle_range(int count, int flags, int *first, int *last) {
    *first = flags & NAV_ROBOTS ? 0 : count;
    *last = flags & NAV_BALL ? count : count - 1;
}

/* Where along the leg (0..1) a robot first meets obstacle j (one obstacle_range names), or -1:
 * a robot or, for j = count, the ball, predicted along its velocity up to the horizon, tested in
 * the obstacle's frame (the robot's motion relative to it is the segment between the two
 * relative positions). An obstacle the robot starts inside of and moves away from is no
 * obstacle; on the last leg neither is one the destination is inside of (the skill wants to
 * be there). */
__attribute__((always_inline)) /* left a call, it costs navigate some 6 % more instructions */
static inline double meets(const NavLimits *n, const Leg *g, int j, const Obstacle *obs) {
    const Obstacle *o = obs + j;
    double px = o->px, py = o->py, vx = o->vx, vy = o->vy, reach = o->reach;
    /* (|| rather than |: most obstacles are told apart by the first side or two of a test.) */
    { /* far from the leg's box, whatever it does within the horizon: not in the way */
        double reach_out = reach + o->spread * g->h1;
        if (px + reach_out < g->lo_x || px - reach_out > g->hi_x || py + reach_out < g->lo_y ||
            py - reach_out > g->hi_y)
            return -1.0;
    }
    /* Where it will be (predicted), at the leg's start and where the horizon ends. */
    double h0 = g->h0, h1 = g->h1, f = g->f;
    double qx0 = predicted(px, vx, h0, n->box_x, o->axis_x), qy0 = predicted(py, vy, h0, n->box_y, o->axis_y);
    double qx1 = predicted(px, vx, h1, n->box_x, o->axis_x), qy1 = predicted(py, vy, h1, n->box_y, o->axis_y);
    double sx = g->ax - qx0, sy = g->ay - qy0; /* relative: at the start, at the split, at the end */
    double kx = g->mx - qx1, ky = g->my - qy1;
    double ex = g->bx - qx1, ey = g->by - qy1;
    double r2 = reach * reach;
    double r_out = reach + 1e-9;
    if (sx * sx + sy * sy < r2) { /* inside its reach: free to move away */
        double dx = (f > 0.0 ? kx : ex) - sx, dy = (f > 0.0 ? ky : ey) - sy;
        if (sx * dx + sy * dy >= 0.0) return -1.0;
    }
    if (g->last && ex * ex + ey * ey < r2) return -1.0; /* the skill goes there */
    double t = f > 0.0 ? closest_within(sx, sy, kx, ky, r2, r_out) : -1.0;
    if (t >= 0.0) {
        t *= f;
    } else if (f < 1.0) {
        t = closest_within(kx, ky, ex, ey, r2, r_out);
        if (t >= 0.0) t = f + (1.0 - f) * t;
    }
    return t;
}

/* The first obstacle robot i meets on the leg a -> b (meets: robots, then the ball), or, when
 * none, a defense area it crosses (NAV_DEFENSE_AREAS: -2 theirs, -3 ours), or -1;
 * *first_t is where along the leg it is met. */
static int first_obstacle(const NavLimits *n, int i, int count, const Obstacle *obs, int flags, double ax,
                          double ay, double bx, double by, double t0, double t1, int last, double *first_t) {
    Leg g = leg_of(n, ax, ay, bx, by, t0, t1, last);
    int found = -1, first, final;
    double best = 2.0;
    obstacle_range(count, flags, &first, &final);
    for (int j = first; j <= final; j++) {
        if (j == i) continue;
        double t = meets(n, &g, j, obs);
        if (t >= 0.0 && t < best) {
            best = t;
            found = j;
        }
    }
    if (found < 0 && (flags & NAV_DEFENSE_AREAS)) {
        found = crosses_defense(n, ax, ay, bx, by);
        best = 0.5;
    }
    *first_t = best;
    return found;
}

/* Whether the leg a -> b is blocked (first_obstacle would not say -1), asking first the
 * obstacle that blocked the last leg tried (*hint, updated; -1: none): a blocked candidate is
 * told so after one test instead of a scan of every robot. Which obstacle blocks does not
 * matter here, only whether one does. */
static int blocked(const NavLimits *n, int i, int count, const Obstacle *obs, int flags, double ax, double ay,
                   double bx, double by, double t0, double t1, int last, int *hint) {
    Leg g = leg_of(n, ax, ay, bx, by, t0, t1, last);
    int h = *hint, first, final; /* h: an obstacle of the range (one blocked or first_obstacle found) */
    if (h >= 0 && meets(n, &g, h, obs) >= 0.0) return 1;
    obstacle_range(count, flags, &first, &final);
    for (int j = first; j <= final; j++) {
        if (j != h && j != i && meets(n, &g, j, obs) >= 0.0) {
            *hint = j;
            return 1;
        }
    }
    return (flags & NAV_DEFENSE_AREAS) && crosses_defense(n, ax, ay, bx, by) != -1;
}

/* Candidate intermediate points a blocked robot tries, around what blocks it. */
#define NAV_CANDIDATES 20

/* A robot moving toward an edge of the box faster than it could stop before it braking at two
 * thirds of its limit drives at where it is: motion control brakes it at its full limit (a
 * target across the edge alone would share the acceleration with the motion along it).
 * Braking along its velocity, it covers |v_n| |v| / 2a across the edge before it stops. */
static void brake_at_box(const NavLimits *n, double *r, double vx, double vy, int wide) {
    double two_a = 2.0 * n->a_max * 0.667;
    double speed = sqrt(vx * vx + vy * vy);
    double ax = fabs(vx) * speed, ay = fabs(vy) * speed;
    double hx = wide ? n->box_x : n->play_x, hy = wide ? n->box_y : n->play_y;
    const double still = 0.02; /* slower than this a robot is not heading anywhere (it may leave) */
    if ((vx > still && ax > two_a * (hx - r[0])) || (vx < -still && ax > two_a * (r[0] + hx)) ||
        (vy > still && ay > two_a * (hy - r[1])) || (vy < -still && ay > two_a * (r[1] + hy))) {
        r[3] = r[0];
        r[4] = r[1];
    }
}

static void plan_one(const NavLimits *n, int i, int count, double *motion, const double *nav,
                     const Obstacle *obs, double *via, int wide);

/* A robot that waits for a team-mate does so where it is, or, out in the run-off when its
 * target is not at the ball by it, at the nearest point inside the field (a scrum by the wall
 * does not keep the ones at its back out there). */
static void wait_in_field(const NavLimits *n, double *r, int wide) {
    r[3] = r[0];
    r[4] = r[1];
    keep_in_field(n, &r[3], &r[4], wide);
}

void navigate(const NavLimits *n, int count, double *motion, const double *nav, double ball_x, double ball_y,
              double ball_vx, double ball_vy, double *via) {
    const double ball[4] = {ball_x, ball_y, ball_vx, ball_vy};
    /* Every leg is tested against these: the robots where they were seen (plan_one moves only
     * targets), then the ball. */
    Obstacle obs[NAV_MAX_ROBOTS + 1];
    for (int j = 0; j <= count; j++) {
        Obstacle *o = obs + j;
        if (j < count) {
            o->px = motion[7 * j], o->py = motion[7 * j + 1], o->vx = nav[3 * j], o->vy = nav[3 * j + 1];
            o->reach = n->robot_reach;
        } else {
            o->px = ball[0], o->py = ball[1], o->vx = ball[2], o->vy = ball[3], o->reach = n->ball_reach;
        }
        o->spread = fabs(o->vx) + fabs(o->vy);
        o->axis_x = axis_of(o->px, o->vx, n->box_x, n->horizon, j < count);
        o->axis_y = axis_of(o->py, o->vy, n->box_y, n->horizon, j < count);
    }
    /* First every robot's target kept in the field (and out of the defense areas), in via[5 i
     * + 3, 4]: where each one wants to be, so that two of ours do not aim at one spot. */
    int wide[NAV_MAX_ROBOTS];
    for (int i = 0; i < count; i++) {
        if (!((int)nav[3 * i + 2] & NAV_PLAN)) continue;
        /* Into the run-off only for a target at the ball, and a robot near the ball or at the
         * field's edge where that target was kept to (a robot reaching a ball by the wall, or
         * one stopped at the edge nearest a ball deep in a corner; the others come through
         * the field and keep out of its way). */
        double *r = motion + 7 * i, *v = via + 5 * i;
        double bx = r[3] - ball[0], by = r[4] - ball[1];
        double rx = r[0] - ball[0], ry = r[1] - ball[1];
        double ex = r[3], ey = r[4];
        keep_in_field(n, &ex, &ey, 0);
        ex -= r[0], ey -= r[1];
        wide[i] = bx * bx + by * by <= n->ball_zone * n->ball_zone &&
                  (rx * rx + ry * ry <= n->robot_zone * n->robot_zone || ex * ex + ey * ey <= 0.05 * 0.05);
        v[3] = r[3], v[4] = r[4];
        if ((int)nav[3 * i + 2] & NAV_DEFENSE_AREAS) keep_out_of_defense(n, &v[3], &v[4]);
        keep_in_field(n, &v[3], &v[4], wide[i]);
    }
    for (int i = 0; i < count; i++) {
        if (!((int)nav[3 * i + 2] & NAV_PLAN)) continue;
        plan_one(n, i, count, motion, nav, obs, via, wide[i]);
        brake_at_box(n, motion + 7 * i, nav[3 * i], nav[3 * i + 1], wide[i]);
    }
}

/* (gx, gy) moved out to a robot's reach from (px, py) when it is closer, away from that point
 * (or, right on it, towards the robot r). */
static void move_off(const NavLimits *n, double *gx, double *gy, double px, double py, const double *r) {
    double ox = *gx - px, oy = *gy - py, o = sqrt(ox * ox + oy * oy);
    if (o >= n->robot_reach) return;
    if (o < 1e-9) {
        ox = r[0] - px, oy = r[1] - py, o = sqrt(ox * ox + oy * oy);
        if (o < 1e-9) return;
    }
    *gx = px + ox / o * n->robot_reach;
    *gy = py + oy / o * n->robot_reach;
}

/* One robot's path: the target kept in the field (and out of the defense areas), the straight
 * way tested, and, when it is blocked, the best intermediate point. */
static void plan_one(const NavLimits *n, int i, int count, double *motion, const double *nav,
                     const Obstacle *obs, double *via, int wide) {
    static const double angles[6] = {1.5707963267948966, -1.5707963267948966, 0.9599310885968813,
                                     -0.9599310885968813, 2.181661564992912, -2.181661564992912};
    {
        int flags = (int)nav[3 * i + 2];
        double *r = motion + 7 * i;
        double *v = via + 5 * i;
        double gx = v[3], gy = v[4]; /* kept in the field by navigate */
        if (flags & NAV_ROBOTS) {
            /* Two of ours wanting one spot (a crowd at the ball): the one further from it
             * takes the nearest place beside it, instead of both shoving for it. */
            double mine = (gx - r[0]) * (gx - r[0]) + (gy - r[1]) * (gy - r[1]);
            for (int j = 0; j < count; j++) {
                int fj = (int)nav[3 * j + 2];
                if (j == i || !(fj & NAV_PLAN) || !(fj & NAV_ROBOTS)) continue;
                const double *wj = via + 5 * j + 3, *rj = motion + 7 * j;
                double theirs = (wj[0] - rj[0]) * (wj[0] - rj[0]) + (wj[1] - rj[1]) * (wj[1] - rj[1]);
                if (theirs < mine || (theirs == mine && j < i)) move_off(n, &gx, &gy, wj[0], wj[1], r);
            }
            keep_in_field(n, &gx, &gy, wide);
            /* A target on a team-mate moves out to its reach: ours do not shove each other
             * (an opponent on the target is contact the skill asked for). */
            for (int j = 0; j < count; j++) {
                if (j != i && ((int)nav[3 * j + 2] & NAV_PLAN)) move_off(n, &gx, &gy, motion[7 * j], motion[7 * j + 1], r);
            }
            keep_in_field(n, &gx, &gy, wide);
        }
        r[3] = v[3] = gx;
        r[4] = v[4] = gy;
        int had_via = v[2] != 0.0;
        v[2] = 0.0;
        if (!wide && (fabs(r[0]) > n->play_x + 0.01 || fabs(r[1]) > n->play_y + 0.01)) {
            /* Out in the run-off with its target elsewhere (pressed out by a crowd, or left
             * there by a ball that went): first straight back in, past team-mates if it must
             * (a centimetre's leeway: one that has come back to the edge goes on normally). */
            wait_in_field(n, r, 0);
            return;
        }
        if (!(flags & (NAV_ROBOTS | NAV_BALL | NAV_DEFENSE_AREAS))) return;
        double v_max = r[6] > 0.0 && r[6] < n->v_max ? r[6] : n->v_max;
        double sx = r[0], sy = r[1];
        double dx = gx - sx, dy = gy - sy;
        double d = sqrt(dx * dx + dy * dy);
        if (d < 1e-6) return;
        double t_all = rest_to_rest_s(d, v_max, n->a_max);
        double hit_t;
        int blocker = first_obstacle(n, i, count, obs, flags, sx, sy, gx, gy, 0.0, t_all, 1, &hit_t);
        if (blocker == -1) return; /* the straight way is free */
        int hint = blocker >= 0 ? blocker : -1; /* the obstacle asked first by blocked() */
        if (d < 2.0 * n->robot_reach && blocker >= 0 && blocker < count) {
            /* A target a body or two away behind a robot (a scrum at the ball): no detour
             * helps; a team-mate is waited for, an opponent driven at (contact decides). */
            if ((int)nav[3 * blocker + 2] & NAV_PLAN) wait_in_field(n, r, wide);
            return;
        }
        /* Candidates: last frame's point; around the blocker (a robot or the ball, where it will
         * be when the robot gets there) at six angles from the way, two distances out; beside
         * the way, half and one metre off; a defense area's four grown corners. */
        double ux = dx / d, uy = dy / d;
        double cand[NAV_CANDIDATES][2];
        int k = 0;
        if (had_via) {
            cand[k][0] = v[0];
            cand[k][1] = v[1];
            k++;
        }
        if (blocker >= 0) {
            const Obstacle *o = obs + blocker;
            double px = o->px, py = o->py, vx = o->vx, vy = o->vy, reach = o->reach;
            double when = hit_t * t_all < n->horizon ? hit_t * t_all : n->horizon;
            px += vx * when;
            py += vy * when;
            for (int a = 0; a < 6; a++) {
                double c = cos(angles[a]), s = sin(angles[a]);
                double wx = ux * c - uy * s, wy = ux * s + uy * c;
                for (int m = 0; m < 2; m++) {
                    double out = m == 0 ? reach * 1.3 + 0.03 : reach * 2.0 + 0.15;
                    cand[k][0] = px + wx * out;
                    cand[k][1] = py + wy * out;
                    k++;
                }
            }
        } else {
            double fx = copysign(n->defense_x + 0.05, blocker == -2 ? 1.0 : -1.0);
            double bxx = copysign(n->box_x, fx);
            for (int m = 0; m < 2; m++) {
                double cx = m == 0 ? fx : bxx;
                cand[k][0] = cx, cand[k][1] = n->defense_y + 0.05, k++;
                cand[k][0] = cx, cand[k][1] = -n->defense_y - 0.05, k++;
            }
        }
        double along = hit_t * d;
        for (int m = 0; m < 4; m++) {
            double off = m < 2 ? 0.5 : 1.0;
            double side = m % 2 ? -1.0 : 1.0;
            cand[k][0] = sx + ux * along - uy * off * side;
            cand[k][1] = sy + uy * along + ux * off * side;
            k++;
        }
        if (had_via) { /* last frame's point while both its legs are still free: no sampling */
            double cx = v[0], cy = v[1];
            double l1 = sqrt((cx - sx) * (cx - sx) + (cy - sy) * (cy - sy));
            double l2 = sqrt((gx - cx) * (gx - cx) + (gy - cy) * (gy - cy));
            double t1 = l1 / v_max + v_max / (2.0 * n->a_max);
            double t2 = t1 + rest_to_rest_s(l2, v_max, n->a_max);
            if (l1 >= 0.02 && l1 + l2 < d + 2.0 &&
                !blocked(n, i, count, obs, flags, sx, sy, cx, cy, 0.0, t1, 0, &hint) &&
                !blocked(n, i, count, obs, flags, cx, cy, gx, gy, t1, t2, 1, &hint)) {
                v[2] = 1.0;
                r[3] = sx + (cx - sx) / l1 * (l1 + l2);
                r[4] = sy + (cy - sy) / l1 * (l1 + l2);
                return;
            }
        }
        /* Each candidate's length, then tried shortest first: the first one with both legs
         * free is the best (one with only its first leg free counts 5 m longer). */
        double cost[NAV_CANDIDATES], px_[NAV_CANDIDATES], py_[NAV_CANDIDATES];
        int order[NAV_CANDIDATES], m = 0;
        for (int c = 0; c < k; c++) {
            /* Intermediate points keep a robot radius inside the box: they are driven through
             * at speed, not stopped at. */
            double cx = clamp_to(cand[c][0], -n->play_x + 0.1, n->play_x - 0.1);
            double cy = clamp_to(cand[c][1], -n->play_y + 0.1, n->play_y - 0.1);
            keep_in_field(n, &cx, &cy, 0);
            if (flags & NAV_DEFENSE_AREAS) keep_out_of_defense(n, &cx, &cy);
            double l1 = sqrt((cx - sx) * (cx - sx) + (cy - sy) * (cy - sy));
            if (l1 < 0.02) continue; /* no way through a point the robot is on */
            double l2 = sqrt((gx - cx) * (gx - cx) + (gy - cy) * (gy - cy));
            cost[c] = l1 + l2 - (had_via && c == 0 ? n->via_bonus : 0.0);
            px_[c] = cx, py_[c] = cy;
            int at = m++;
            while (at > 0 && cost[order[at - 1]] > cost[c]) {
                order[at] = order[at - 1];
                at--;
            }
            order[at] = c;
        }
        double best_cost = INFINITY, best_x = gx, best_y = gy;
        int best_first_free = 0;
        for (int q = 0; q < m; q++) {
            int c = order[q];
            if (cost[c] >= best_cost) break;
            double cx = px_[c], cy = py_[c];
            double l1 = sqrt((cx - sx) * (cx - sx) + (cy - sy) * (cy - sy));
            double l2 = sqrt((gx - cx) * (gx - cx) + (gy - cy) * (gy - cy));
            double t1 = l1 / v_max + v_max / (2.0 * n->a_max);
            double t2 = t1 + rest_to_rest_s(l2, v_max, n->a_max);
            if (blocked(n, i, count, obs, flags, sx, sy, cx, cy, 0.0, t1, 0, &hint)) continue;
            int second_free = !blocked(n, i, count, obs, flags, cx, cy, gx, gy, t1, t2, 1, &hint);
            double c_cost = cost[c] + (second_free ? 0.0 : 5.0);
            if (c_cost < best_cost) {
                best_cost = c_cost;
                best_x = cx;
                best_y = cy;
                best_first_free = 1;
            }
            if (second_free) break;
        }
        if (!best_first_free) {
            /* No way round: a team-mate in the way is waited for (ours do not shove each
             * other), anything else is driven at (contact decides). */
            if (blocker >= 0 && blocker < count && ((int)nav[3 * blocker + 2] & NAV_PLAN)) wait_in_field(n, r, wide);
            return;
        }
        v[0] = best_x;
        v[1] = best_y;
        v[2] = 1.0;
        /* Drive at the intermediate point without braking for it: the point to drive at lies
         * along the first leg, as far as the whole path is long. */
        double lx = best_x - sx, ly = best_y - sy;
        double l1 = sqrt(lx * lx + ly * ly);
        double total = l1 + sqrt((gx - best_x) * (gx - best_x) + (gy - best_y) * (gy - best_y));
        r[3] = sx + lx / l1 * total;
        r[4] = sy + ly / l1 * total;
    }
}
