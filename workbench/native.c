/* The simulator's hot paths in C (loaded by workbench/native.py, Python versions beside them).
 *
 * - speculative_pre_solve: the speculative robot contact of workbench/speculative.py. Chipmunk
 *   calls it for every hull contact in every substep; in Python that cost 10-12 us a call and
 *   dominated crowded scenes.
 * - robots_read / robots_drive: read every robot's state and set every robot's drive, once a
 *   frame (workbench/physics.py: Simulator.robots and Simulator.step).
 *
 * Each does the same arithmetic, in the same order, as its Python version, so the two give
 * bit-identical results: compile without -ffast-math and with -ffp-contract=off.
 *
 * The file needs no Chipmunk header and links against nothing: the structs below mirror
 * Chipmunk's public ones (pymunk's cffi definitions, checked at load time by their sizes), and
 * the Chipmunk functions are called through pointers handed over by Python.
 */

#include <math.h>

typedef struct { double x, y; } Vect;
typedef struct { Vect point_a, point_b; double distance; } ContactPoint;
typedef struct { int count; Vect normal; ContactPoint points[2]; } ContactPointSet;

typedef struct {
    double margin_a;  /* hull margin of shape A */
    double margin_b;  /* hull margin of shape B; 0 for a static wall */
    double dt;        /* substep */
    double slack;     /* the most the relative normal velocity can change within a substep */
    ContactPointSet (*get_points)(void *arbiter);
    void (*set_points)(void *arbiter, ContactPointSet *points);
    void (*get_bodies)(void *arbiter, void **a, void **b);
    Vect (*get_velocity)(void *body);
    double (*get_angular_velocity)(void *body);
    Vect (*get_position)(void *body);
    void (*set_process)(void *arbiter, unsigned char process);
    void (*set_restitution)(void *arbiter, double restitution);
} Speculation;

int speculative_sizes(int which) {
    return which == 0 ? (int)sizeof(ContactPointSet) : (int)sizeof(Speculation);
}

void speculative_pre_solve(void *arbiter, void *space, void *data) {
    (void)space;
    const Speculation *s = (const Speculation *)data;
    const double margin = s->margin_a + s->margin_b;
    const double inv_dt = 1.0 / s->dt;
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
        if (gap >= (closing + s->slack) * s->dt) continue;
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

typedef struct {
    Vect (*get_position)(void *body);
    Vect (*get_velocity)(void *body);
    double (*get_angle)(void *body);
    double (*get_angular_velocity)(void *body);
    void (*set_velocity)(void *body, Vect velocity);
    void (*set_angular_velocity)(void *body, double omega);
} BodyApi;

int body_api_size(void) { return (int)sizeof(BodyApi); }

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

/* Set the drives (control body velocities) of the robots with drive[i] != 0 from their
 * robot-frame commands[3 i ...] = forward, left, omega: speed and turn rate clipped, rotated into
 * the global frame with the heading expected halfway through the frame. idle[i] = 1 when the
 * clipped command is zero. Simulator.step's Python loop, the same operations in the same order. */
void robots_drive(const BodyApi *api, void *const *bodies, void *const *controls, int count,
                  const double *commands, const unsigned char *drive, unsigned char *idle,
                  double half_frame, double max_speed_sq, double max_w) {
    for (int i = 0; i < count; i++) {
        if (!drive[i]) continue;
        double forward = commands[3 * i];
        double left = commands[3 * i + 1];
        double omega = commands[3 * i + 2];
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
