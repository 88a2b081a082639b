/* The simulator's compiled hot paths: the one declaration of their structs and functions.
 *
 * Read by native.c (#include) and by the Python binding (workbench/native_build.py hands
 * this file, without its preprocessor lines, to cffi's cdef), so the C code and Python see
 * the same layouts. Chipmunk is reached through function pointers taken from pymunk's own
 * library (workbench/sim/pymunk_edge.py); the mirrors of Chipmunk's structs below are checked
 * field by field against pymunk's declarations (tests/sim/test_pymunk_edge.py and at import).
 *
 * Only declarations, no preprocessor logic beyond the include guard: cffi parses the rest.
 */
#ifndef WORKBENCH_SIM_NATIVE_H
#define WORKBENCH_SIM_NATIVE_H

/* Chipmunk's cpVect, cpContactPointSet (pymunk 7: Chipmunk 7.x). */
typedef struct { double x, y; } Vect;
typedef struct { Vect point_a, point_b; double distance; } ContactPoint;
typedef struct { int count; Vect normal; ContactPoint points[2]; } ContactPointSet;

/* The speculative pre-solve's data: one per collision handler. */
typedef struct {
    double margin_a;   /* hull margin of shape A */
    double margin_b;   /* hull margin of shape B; 0 for a static wall */
    double slack_rate; /* the most the relative normal velocity can change a second */
    ContactPointSet (*get_points)(void *arbiter);
    void (*set_points)(void *arbiter, ContactPointSet *points);
    void (*get_bodies)(void *arbiter, void **a, void **b);
    Vect (*get_velocity)(void *body);
    double (*get_angular_velocity)(void *body);
    Vect (*get_position)(void *body);
    void (*set_process)(void *arbiter, unsigned char process);
    void (*set_restitution)(void *arbiter, double restitution);
    double (*get_time_step)(void *space); /* this substep's length (it may change a frame) */
} Speculation;

/* The Chipmunk body functions robots_read and robots_drive call. */
typedef struct {
    Vect (*get_position)(void *body);
    Vect (*get_velocity)(void *body);
    double (*get_angle)(void *body);
    double (*get_angular_velocity)(void *body);
    void (*set_velocity)(void *body, Vect velocity);
    void (*set_angular_velocity)(void *body, double omega);
} BodyApi;

/* The motion limits' products with the frame time, the same for every robot of a session. */
typedef struct {
    double dt, v_max, a_max, two_a, a_dt, a_dt_dt, w_max, two_alpha, alpha_dt, neg_alpha_dt;
    double position_gain, angle_gain, arrived;
    int latency; /* frames of vision delay predicted across (0: none) */
} MotionLimits;

/* Chipmunk's pre-solve for robot hull contacts (data: a Speculation). */
void speculative_pre_solve(void *arbiter, void *space, void *data);

/* out[6 i ...] = x, y, heading in [-pi, pi), vx, vy, omega of bodies[i]. */
void robots_read(const BodyApi *api, void *const *bodies, int count, double *out);

/* Drive the control bodies from robot-frame commands[3 i ...] = forward, left, omega. */
void robots_drive(const BodyApi *api, void *const *bodies, void *const *controls, int count,
                  const double *commands, unsigned char *idle, double half_frame, double max_speed_sq,
                  double max_w);

/* CPython's math.hypot for two arguments. */
double python_hypot(double x, double y);

/* Every robot's motion control, one call a frame. */
void motion_control(const MotionLimits *m, int count, const double *in, double *velocity, double *sent,
                    int *sent_count, double *out);

/* Navigation's constants, the same for every robot of a session (workbench/runtime/navigation.py). */
typedef struct {
    double robot_reach;  /* centre to centre a robot keeps from another: two radii and a clearance */
    double ball_reach;   /* centre to ball centre a robot keeps from the ball when it avoids it */
    double v_max, a_max; /* the robot's limits, for the time along a path */
    double horizon;      /* seconds a moving obstacle is predicted ahead, at most */
    double box_x, box_y; /* a robot's centre keeps within |x| <= box_x, |y| <= box_y (to the wall) */
    double play_x, play_y; /* and within these, unless its target is at the ball */
    double ball_zone;    /* a target this close to the ball may be in the run-off, */
    double robot_zone;   /* for a robot this close to the ball */
    double goal_line_x, goal_mouth_y; /* within |y| < goal_mouth_y, within |x| <= goal_line_x */
    double defense_x, defense_y; /* defense areas grown by a robot's reach: |x| >= defense_x, |y| <= defense_y */
    double via_bonus;    /* metres of path the last frame's intermediate point is preferred by */
} NavLimits;

/* The bits of a robot's navigation flags: planned (one of ours), and what its path avoids. */
enum { NAV_PLAN = 1, NAV_ROBOTS = 2, NAV_BALL = 4, NAV_DEFENSE_AREAS = 8 };

/* The most robots one navigate call plans (a session has at most 2 x 11 and a few spare). */
enum { NAV_MAX_ROBOTS = 64 };

/* Every robot's path, one call a frame, before motion_control: motion[7 i ...] as motion_control
 * reads it (its destination x, y rewritten to the point to drive at), nav[3 i ...] = vx, vy,
 * flags (NAV_* bits), the ball's x, y, vx, vy; via[5 i ...] = the intermediate point, 1 when
 * the path goes through it (read as last frame's, written), and the target kept in the field. */
void navigate(const NavLimits *n, int count, double *motion, const double *nav, double ball_x, double ball_y,
              double ball_vx, double ball_vy, double *via);

#endif
