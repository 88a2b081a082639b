/* The speculative robot contact of workbench/speculative.py, in C.
 *
 * Chipmunk calls speculative_pre_solve for every hull contact in every substep; doing that in
 * Python cost 10-12 us a call and dominated crowded scenes. This is the same arithmetic, in
 * the same order, as the Python version (speculative.py: _python_pre_solve), so the two give
 * bit-identical results; compile without -ffast-math and with -ffp-contract=off.
 *
 * The file needs no Chipmunk header and links against nothing: the structs below mirror
 * Chipmunk's public ones (pymunk's cffi definitions, checked at load time by their sizes), and
 * the Chipmunk functions are called through pointers handed over in the handler's data.
 */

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
